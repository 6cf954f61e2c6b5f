#include "scene/crane/crane_builder.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <string>
#include <utility>
#include <vector>

#include "scene/crane/crane_dimensions.hpp"

namespace igstudio {
namespace {

using namespace crane_dimensions;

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
        NodePtr crane = makeGroup("crane", {Transform::translate({0.0F, kGroundY, 0.0F})});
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

std::shared_ptr<const SceneNode> buildCraneGraph(const PrimitiveMeshes& meshes) {
    return CraneBuilder(meshes).build();
}

}  // namespace igstudio
