#include "scene/crane.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <stdexcept>
#include <utility>

#include "scene/graph_export.hpp"

namespace igstudio {
namespace {

// Dimensions in model units, heights measured from the ground. Derived values are computed so
// that the parts meet exactly (the cable spans trolley to hook, the jib ends at its tip).
constexpr float kFoundationHalfWidth = 0.34F;
constexpr float kFoundationHeight = 0.12F;

constexpr float kMastHalfWidth = 0.07F;  // chord axes at (+-w, +-w)
constexpr float kChordRadius = 0.014F;
constexpr float kBraceRadius = 0.008F;
constexpr float kSectionHeight = 0.25F;
constexpr int kMastSections = 8;
constexpr float kMastTop = kFoundationHeight + kSectionHeight * kMastSections;

constexpr float kTurntableHeight = 0.06F;
constexpr float kTurntableRadius = 0.13F;
constexpr float kJibBottom = kMastTop + kTurntableHeight;  // ground height of the jib frame

constexpr float kJibScale = 0.8F;  // jib sections are mast sections laid down and shrunk
constexpr int kJibSections = 7;
constexpr float kJibStart = kMastHalfWidth;
constexpr float kJibSectionLength = kSectionHeight * kJibScale;
constexpr float kJibTip = kJibStart + kJibSectionLength * kJibSections;
constexpr float kJibHeight = 2.0F * kMastHalfWidth * kJibScale;

constexpr float kApexHeight = 0.58F;  // above the jib frame
constexpr float kCounterJibEnd = -0.64F;

constexpr float kTrolleyHalfLength = 0.06F;
constexpr float kTrolleyHeight = 0.05F;
constexpr float kCableRadius = 0.006F;
constexpr float kHookTop = 0.12F;  // top of the hook block above the hook's lowest point
constexpr float kMinCable = 0.05F;

constexpr glm::vec3 kX{1.0F, 0.0F, 0.0F};
constexpr glm::vec3 kY{0.0F, 1.0F, 0.0F};
constexpr glm::vec3 kZ{0.0F, 0.0F, 1.0F};

constexpr glm::vec3 kSteel{0.96F, 0.76F, 0.08F};
constexpr glm::vec3 kConcrete{0.62F, 0.62F, 0.60F};
constexpr glm::vec3 kCable{0.12F, 0.12F, 0.13F};
constexpr glm::vec3 kHookRed{0.85F, 0.12F, 0.10F};
constexpr glm::vec3 kCabWhite{0.92F, 0.92F, 0.88F};
constexpr glm::vec3 kGlass{0.18F, 0.28F, 0.38F};
constexpr glm::vec3 kMachinery{0.32F, 0.32F, 0.35F};

constexpr std::size_t kSlewing = 0;
constexpr std::size_t kTrolleyTravel = 1;
constexpr std::size_t kHookHeight = 2;

std::array<Dof, Crane::kDofCount> makeDofs() {
    return {
        Dof({.name = "slewing",
             .kind = DofKind::rotation,
             .atLimit = DofLimit::wrap,
             .min = 0.0,
             .max = 360.0,
             .initial = 30.0,
             .step = 5.0,
             .speed = 15.0,
             .speedStep = 5.0,
             .maxSpeed = 120.0}),
        Dof({.name = "trolley travel",
             .kind = DofKind::translation,
             .atLimit = DofLimit::pingPong,
             .min = 0.25,
             .max = kJibTip - kTrolleyHalfLength - 0.01,
             .initial = 0.9,
             .step = 0.05,
             .speed = 0.15,
             .speedStep = 0.05,
             .maxSpeed = 1.0}),
        Dof({.name = "hook height",
             .kind = DofKind::translation,
             .atLimit = DofLimit::pingPong,
             .min = kFoundationHeight + 0.03,
             .max = kJibBottom - kTrolleyHeight - kMinCable - kHookTop,
             .initial = 1.0,
             .step = 0.05,
             .speed = 0.2,
             .speedStep = 0.05,
             .maxSpeed = 1.5}),
    };
}

using NodePtr = std::shared_ptr<SceneNode>;

NodePtr makeGroup(std::string name, std::vector<Transform> transforms = {}) {
    auto node = std::make_shared<SceneNode>();
    node->name = std::move(name);
    node->transforms = std::move(transforms);
    return node;
}

NodePtr makePart(std::string name, std::vector<Transform> transforms, Geometry geometry) {
    NodePtr node = makeGroup(std::move(name), std::move(transforms));
    node->geometry = std::move(geometry);
    return node;
}

NodePtr addGroup(SceneNode& parent, std::string name, std::vector<Transform> transforms = {}) {
    NodePtr node = makeGroup(std::move(name), std::move(transforms));
    parent.children.push_back(node);
    return node;
}

void addPart(SceneNode& parent, std::string name, std::vector<Transform> transforms,
             Geometry geometry) {
    parent.children.push_back(
        makePart(std::move(name), std::move(transforms), std::move(geometry)));
}

// The transforms that stretch the unit cylinder (axis y, [-1, 1]) from a to b.
std::vector<Transform> cylinderBetween(glm::vec3 a, glm::vec3 b, float radius) {
    const glm::vec3 along = b - a;
    const float length = glm::length(along);
    const glm::vec3 direction = along / length;
    const float angle = glm::degrees(std::acos(glm::clamp(glm::dot(kY, direction), -1.0F, 1.0F)));
    return {Transform::translate((a + b) * 0.5F),
            Transform::rotate(angle, glm::cross(kY, direction)),
            Transform::scale({radius, length * 0.5F, radius})};
}

class CraneBuilder {
  public:
    explicit CraneBuilder(const PrimitiveMeshes& meshes)
        : cube_(meshes.cube),
          cylinder_(meshes.cylinder ? meshes.cylinder : meshes.cube),
          cone_(meshes.cone ? meshes.cone : meshes.cube),
          sphere_(meshes.sphere ? meshes.sphere : meshes.cube),
          cylinderName_(meshes.cylinder ? "cylinder" : "cube"),
          coneName_(meshes.cone ? "cone" : "cube"),
          sphereName_(meshes.sphere ? "sphere" : "cube") {}

    std::shared_ptr<const SceneNode> build() const {
        NodePtr crane = makeGroup("crane", {Transform::translate({0.0F, Crane::kGroundY, 0.0F})});
        addPart(*crane, "foundation",
                {Transform::translate({0.0F, kFoundationHeight * 0.5F, 0.0F}),
                 Transform::scale(
                     {kFoundationHalfWidth, kFoundationHeight * 0.5F, kFoundationHalfWidth})},
                cube(kConcrete));

        const std::shared_ptr<const SceneNode> section = latticeSection();
        NodePtr mast =
            addGroup(*crane, "mast", {Transform::translate({0.0F, kFoundationHeight, 0.0F})});
        for (int k = 0; k < kMastSections; ++k) {
            NodePtr placement = addGroup(*mast, "mast section " + std::to_string(k + 1),
                                         {Transform::translate({0.0F, kSectionHeight * k, 0.0F})});
            placement->children.push_back(section);
        }

        NodePtr slewing =
            addGroup(*mast, "slewing unit",
                     {Transform::translate({0.0F, kMastTop - kFoundationHeight, 0.0F}),
                      Transform::rotateBy(kSlewing, kY)});
        addPart(*slewing, "turntable",
                {Transform::translate({0.0F, kTurntableHeight * 0.5F, 0.0F}),
                 Transform::scale({kTurntableRadius, kTurntableHeight * 0.5F, kTurntableRadius})},
                cylinder(kMachinery));
        addCab(*slewing);
        addTowerHead(*slewing);
        addJib(*slewing, section);
        addCounterJib(*slewing);
        return crane;
    }

  private:
    // One storey of the square lattice mast: four identical faces turned a quarter apart. Its
    // frame: bottom centre at the origin, y up, height kSectionHeight.
    std::shared_ptr<const SceneNode> latticeSection() const {
        const float w = kMastHalfWidth;
        const float h = kSectionHeight;
        NodePtr face = makeGroup("lattice face");
        addPart(*face, "chord",
                {Transform::translate({w, h * 0.5F, w}),
                 Transform::scale({kChordRadius, h * 0.5F, kChordRadius})},
                cylinder(kSteel));
        addPart(*face, "brace", cylinderBetween({-w, 0.0F, w}, {w, 0.0F, w}, kBraceRadius),
                cylinder(kSteel));
        addPart(*face, "diagonal", cylinderBetween({-w, 0.0F, w}, {w, h, w}, kBraceRadius),
                cylinder(kSteel));

        NodePtr section = makeGroup("lattice section");
        for (int k = 0; k < 4; ++k) {
            NodePtr turned = addGroup(*section, "face " + std::to_string(k + 1),
                                      {Transform::rotate(90.0F * static_cast<float>(k), kY)});
            turned->children.push_back(face);
        }
        return section;
    }

    void addCab(SceneNode& slewing) const {
        NodePtr cab =
            addGroup(slewing, "cab", {Transform::translate({0.1F, kTurntableHeight, 0.14F})});
        addPart(
            *cab, "cab body",
            {Transform::translate({0.0F, 0.06F, 0.0F}), Transform::scale({0.065F, 0.06F, 0.05F})},
            cube(kCabWhite));
        addPart(*cab, "cab window",
                {Transform::translate({0.066F, 0.075F, 0.0F}),
                 Transform::scale({0.004F, 0.03F, 0.04F})},
                cube(kGlass));
    }

    // Four legs leaning from the mast corners to the apex, where the pendants meet.
    void addTowerHead(SceneNode& slewing) const {
        const glm::vec3 apex(0.0F, kApexHeight, 0.0F);
        NodePtr head =
            addGroup(slewing, "tower head", {Transform::translate({0.0F, kTurntableHeight, 0.0F})});
        const float w = kMastHalfWidth;
        const glm::vec3 corners[] = {{w, 0.0F, w}, {-w, 0.0F, w}, {-w, 0.0F, -w}, {w, 0.0F, -w}};
        for (int k = 0; k < 4; ++k) {
            addPart(*head, "head leg " + std::to_string(k + 1),
                    cylinderBetween(corners[k], apex, kChordRadius), cylinder(kSteel));
        }
        addPart(*head, "apex sheave",
                {Transform::translate(apex), Transform::scale(glm::vec3(0.025F))},
                sphere(kMachinery));
        addPart(*head, "jib pendant",
                cylinderBetween(apex, {kJibTip * 0.7F, kJibHeight, 0.0F}, kCableRadius),
                cylinder(kCable));
        addPart(*head, "counter-jib pendant",
                cylinderBetween(apex, {kCounterJibEnd + 0.04F, 0.06F, 0.0F}, kCableRadius),
                cylinder(kCable));
    }

    void addJib(SceneNode& slewing, const std::shared_ptr<const SceneNode>& section) const {
        NodePtr jib =
            addGroup(slewing, "jib", {Transform::translate({0.0F, kTurntableHeight, 0.0F})});
        // A mast section turned -90 degrees about z lies along +x, its chords at y = 0 and
        // y = kJibHeight.
        for (int k = 0; k < kJibSections; ++k) {
            const float start = kJibStart + kJibSectionLength * static_cast<float>(k);
            NodePtr placement =
                addGroup(*jib, "jib section " + std::to_string(k + 1),
                         {Transform::translate({start, kJibHeight * 0.5F, 0.0F}),
                          Transform::rotate(-90.0F, kZ), Transform::scale(glm::vec3(kJibScale))});
            placement->children.push_back(section);
        }
        addPart(*jib, "jib tip",
                {Transform::translate({kJibTip, kJibHeight * 0.5F, 0.0F}),
                 Transform::scale({0.006F, kJibHeight * 0.5F, kJibHeight * 0.5F})},
                cube(kSteel));
        addTrolley(*jib);
    }

    // The trolley rides under the jib's bottom chords; the hook hangs from it on a cable whose
    // two ends follow DOF 3, so its length is always the hook's drop.
    void addTrolley(SceneNode& jib) const {
        NodePtr trolley = addGroup(jib, "trolley", {Transform::translateBy(kTrolleyTravel, kX)});
        addPart(*trolley, "trolley body",
                {Transform::translate({0.0F, -kTrolleyHeight * 0.5F, 0.0F}),
                 Transform::scale({kTrolleyHalfLength, kTrolleyHeight * 0.5F, 0.07F})},
                cube(kMachinery));

        // In the trolley frame the cable runs from y = top down to y = hook + kHookTop, where
        // hook = value - kJibBottom is the hook's lowest point.
        const float top = -kTrolleyHeight;
        const float bottomAtZero = kHookTop - kJibBottom;
        addPart(*trolley, "cable",
                {Transform::translateBy(kHookHeight, {0.0F, 0.5F, 0.0F},
                                        {0.0F, (top + bottomAtZero) * 0.5F, 0.0F}),
                 Transform::scaleBy(kHookHeight, {0.0F, -0.5F, 0.0F},
                                    {kCableRadius, (top - bottomAtZero) * 0.5F, kCableRadius})},
                cylinder(kCable));

        NodePtr hook =
            addGroup(*trolley, "hook block",
                     {Transform::translateBy(kHookHeight, kY, {0.0F, -kJibBottom, 0.0F})});
        addPart(*hook, "sheave block",
                {Transform::translate({0.0F, kHookTop - 0.03F, 0.0F}),
                 Transform::scale({0.04F, 0.03F, 0.025F})},
                cube(kHookRed));
        addPart(*hook, "hook",
                {Transform::translate({0.0F, 0.03F, 0.0F}), Transform::rotate(180.0F, kX),
                 Transform::scale({0.03F, 0.03F, 0.03F})},
                cone(kHookRed));
    }

    void addCounterJib(SceneNode& slewing) const {
        const float start = -kMastHalfWidth;
        const float halfLength = (start - kCounterJibEnd) * 0.5F;
        NodePtr counterJib = addGroup(slewing, "counter-jib",
                                      {Transform::translate({0.0F, kTurntableHeight, 0.0F})});
        addPart(*counterJib, "counter-jib beam",
                {Transform::translate({start - halfLength, 0.03F, 0.0F}),
                 Transform::scale({halfLength, 0.03F, 0.05F})},
                cube(kSteel));
        addPart(*counterJib, "winch",
                {Transform::translate({-0.25F, 0.09F, 0.0F}), Transform::rotate(90.0F, kX),
                 Transform::scale({0.03F, 0.04F, 0.03F})},
                cylinder(kMachinery));
        addPart(*counterJib, "counterweight",
                {Transform::translate({kCounterJibEnd + 0.1F, -0.04F, 0.0F}),
                 Transform::scale({0.09F, 0.1F, 0.06F})},
                cube(kConcrete));
    }

    Geometry cube(glm::vec3 colour) const { return {cube_, "cube", colour}; }
    Geometry cylinder(glm::vec3 colour) const { return {cylinder_, cylinderName_, colour}; }
    Geometry cone(glm::vec3 colour) const { return {cone_, coneName_, colour}; }
    Geometry sphere(glm::vec3 colour) const { return {sphere_, sphereName_, colour}; }

    std::shared_ptr<const Mesh> cube_;
    std::shared_ptr<const Mesh> cylinder_;
    std::shared_ptr<const Mesh> cone_;
    std::shared_ptr<const Mesh> sphere_;
    std::string cylinderName_;
    std::string coneName_;
    std::string sphereName_;
};

}  // namespace

Crane::Crane(const PrimitiveMeshes& meshes)
    : root_(CraneBuilder(meshes).build()), dofs_(makeDofs()) {}

Dof& Crane::dof(int index) {
    if (index < 0 || index >= kDofCount) {
        throw std::out_of_range("crane DOF index " + std::to_string(index));
    }
    return dofs_[static_cast<std::size_t>(index)];
}

const Dof& Crane::dof(int index) const {
    if (index < 0 || index >= kDofCount) {
        throw std::out_of_range("crane DOF index " + std::to_string(index));
    }
    return dofs_[static_cast<std::size_t>(index)];
}

void Crane::advance(double seconds) {
    for (Dof& dof : dofs_) {
        dof.advance(seconds);
    }
}

void Crane::reset() {
    for (Dof& dof : dofs_) {
        dof.reset();
    }
}

void Crane::appendDrawItems(std::vector<DrawItem>& out, const glm::mat4& parent) const {
    igstudio::appendDrawItems(*root_, dofs_, parent, out);
}

Bounds Crane::bounds() const {
    std::vector<DrawItem> items;
    appendDrawItems(items);
    return computeBounds(items);
}

Bounds Crane::envelope() const {
    // Slewing turns about the y axis, so the horizontal distance from it and the height of a
    // vertex do not depend on DOF 1; they are linear in DOF 2 and DOF 3, so their extremes
    // are at the ends of those ranges.
    Crane pose = *this;
    pose.dofs_[kSlewing].setValue(0.0);
    float radius = 0.0F;
    Bounds heights;
    for (const double travel : {dof(kTrolleyTravel).min(), dof(kTrolleyTravel).max()}) {
        for (const double hook : {dof(kHookHeight).min(), dof(kHookHeight).max()}) {
            pose.dofs_[kTrolleyTravel].setValue(travel);
            pose.dofs_[kHookHeight].setValue(hook);
            std::vector<DrawItem> items;
            pose.appendDrawItems(items);
            for (const DrawItem& item : items) {
                for (const glm::vec3& position : item.mesh->positions) {
                    const glm::vec3 world(item.model * glm::vec4(position, 1.0F));
                    radius = std::max(radius, std::hypot(world.x, world.z));
                    heights.extend(world);
                }
            }
        }
    }
    Bounds box;
    if (!heights.empty) {
        box.extend(glm::vec3(-radius, heights.min.y, -radius));
        box.extend(glm::vec3(radius, heights.max.y, radius));
    }
    return box;
}

std::optional<glm::mat4> Crane::worldMatrix(std::string_view nodeName) const {
    return findWorldMatrix(*root_, dofs_, nodeName);
}

std::string Crane::toDot() const {
    return graphToDot(*root_, dofs_, "crane", "Tower crane: the model graph of object 7");
}

}  // namespace igstudio
