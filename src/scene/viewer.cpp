#include "scene/viewer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <glm/ext/matrix_transform.hpp>
#include <limits>
#include <numbers>

#include "core/mesh_cache.hpp"
#include "core/normal_lines.hpp"
#include "core/normals.hpp"
#include "core/primitives.hpp"
#include "core/solids.hpp"
#include "core/stand_in.hpp"
#include "scene/crane/crane.hpp"
#include "scene/default_model.hpp"
#include "scene/dof_colours.hpp"
#include "scene/framing.hpp"
#include "scene/key_table.hpp"
#include "scene/primitive_meshes.hpp"
#include "scene/stand_ins.hpp"

namespace igstudio {

namespace {

constexpr double kOrbitStepDegrees = 5.0;
constexpr double kDollyStep = 0.9;               // PgUp and one wheel notch: 10% closer
constexpr double kDragDegreesPerHeight = 180.0;  // a drag over the full view height turns 180
constexpr double kLightOrbitSpeed = 0.8;         // radians per second while animating
// Array neighbours are this many bounding radii apart: 2 would let their bounding spheres
// touch, and an oblique view foreshortens the gap, so 3 keeps them apart on screen.
constexpr float kArraySpacing = 3.0F;
constexpr double kTargetGlideSeconds = 0.5;  // the camera turning to a picked array object
constexpr double kCraneEnvelopeFill = 0.94;
constexpr double kCraneEnvelopeReach = 0.98;
constexpr double kCranePoseFill = 0.86;
// The normals and the frames' axes, as fractions of the diagonal of the box the camera frames:
// long enough to read, short enough not to cover the model.
constexpr float kNormalLengthFraction = 0.04F;
// The crane's members are thin (its lattice's chords are 0.028 wide, its framed box's diagonal
// about 5: the whole slewing envelope); a quarter of that length keeps its normals readable.
constexpr float kCraneNormalLengthFraction = 0.01F;
constexpr float kNodeAxesLengthFraction = 0.05F;

const glm::vec3 kObjectColour(0.55F, 0.62F, 0.78F);

// The crane's envelope of poses is a cylinder about the tower (slewing turns the jib all the
// way round) that `box` holds: polygons around its top and bottom circles that contain them. The
// framing is as tight as the cylinder and does not change as the crane moves.
std::vector<glm::vec3> craneEnvelopePoints(const Bounds& box) {
    constexpr int kSides = 64;
    const double radius =
        0.5 * static_cast<double>(box.max.x - box.min.x) / std::cos(std::numbers::pi / kSides);
    const glm::dvec3 axis = glm::dvec3(box.min) * 0.5 + glm::dvec3(box.max) * 0.5;
    std::vector<glm::vec3> points;
    for (int side = 0; side < kSides; ++side) {
        const double angle = 2.0 * std::numbers::pi * side / kSides;
        const auto x = static_cast<float>(axis.x + radius * std::cos(angle));
        const auto z = static_cast<float>(axis.z + radius * std::sin(angle));
        points.emplace_back(x, box.min.y, z);
        points.emplace_back(x, box.max.y, z);
    }
    return points;
}

}  // namespace

namespace {

constexpr int kSolidSides = 32;
constexpr int kMaxSphereVertices = 2'000'000;

std::shared_ptr<const Mesh> withNormals(Mesh mesh) {
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

}  // namespace

struct Viewer::Objects {
    // Object i's mesh; the textured modes draw texturedMeshes[i] instead (the same mesh where
    // no seam variant exists). Object 7 is the crane, drawn from its own parts.
    std::array<std::shared_ptr<const Mesh>, kObjectCount + 1> meshes{};
    std::array<std::shared_ptr<const Mesh>, kObjectCount + 1> texturedMeshes{};
    Crane crane{makePrimitiveMeshes()};
    int solidSides = 0;  // the wedges of objects 3 to 5
    // Last, so that it goes first: its destructor waits for builds that read the meshes.
    StandIns standIns;
};

Viewer::Viewer() : objects_(std::make_unique<Objects>()) {
    auto& meshes = objects_->meshes;
    meshes[1] = withNormals(makeTetrahedron());
    meshes[2] = withNormals(makeCube());
    meshes[6] = withNormals(makeTrefoilKnot());
    meshes[8] = withNormals(makeChessBoard());
    objects_->texturedMeshes = meshes;
    setSolidSides(kSolidSides);
    loadedName_ = "trefoil knot";
    refit();
}

void Viewer::setSolidSides(int sides) {
    if (sides == objects_->solidSides) {
        return;
    }
    objects_->solidSides = sides;
    // Half as many rings as sides, but not a sphere of billions of vertices for --sides 100000.
    const int rings =
        std::clamp(sides / 2, 2, std::max(2, kMaxSphereVertices / std::max(sides, 1)));
    auto& meshes = objects_->meshes;
    auto& textured = objects_->texturedMeshes;
    meshes[3] = textured[3] = withNormals(makeCone(sides));
    meshes[4] = withNormals(makeCylinder(sides));
    meshes[5] = withNormals(makeSphere(sides, rings));
    textured[4] = withNormals(makeTexturedCylinder(sides));
    textured[5] = withNormals(makeTexturedSphere(sides, rings));
    if (object_ >= 3 && object_ <= 5) {
        selection_.reset();
        reframe();
    }
}

Viewer::~Viewer() = default;

void Viewer::setLoadedModel(std::shared_ptr<const Mesh> mesh, std::string name,
                            std::shared_ptr<const Mesh> texturedMesh) {
    objects_->texturedMeshes[6] = texturedMesh ? std::move(texturedMesh) : mesh;
    objects_->meshes[6] = std::move(mesh);
    loadedName_ = std::move(name);
    if (object_ == 6) {
        selection_.reset();
        showPointsOfACloud();
        refit();
    }
}

void Viewer::reloadLoadedModel(std::shared_ptr<const Mesh> mesh,
                               std::shared_ptr<const Mesh> texturedMesh) {
    objects_->texturedMeshes[6] = texturedMesh ? std::move(texturedMesh) : mesh;
    objects_->meshes[6] = std::move(mesh);
    if (object_ == 6) {
        selection_.reset();
    }
}

void Viewer::useOpenedModelLook(bool hasTexture) {
    const Look opened = openedModelLook(hasTexture && objects_->texturedMeshes[6] &&
                                        objects_->texturedMeshes[6]->hasTexcoords());
    if (object_ == 6) {
        if (!openedModelLook_) {
            setAsideLook_ = look();  // the built-in objects'
        }
        setLook(opened);
    } else {
        setAsideLook_ = opened;
    }
    openedModelLook_ = true;
}

void Viewer::setLook(const Look& look) {
    style_ = look.style;
    lightOn_[0] = look.lights[0];
    lightOn_[1] = look.lights[1];
}

void Viewer::showObject(int object) {
    if (object_ != object) {
        selection_.reset();
    }
    const bool ownLookBefore = showsOpenedModel();
    object_ = object;
    if (showsOpenedModel() != ownLookBefore) {
        const Look shown = look();
        setLook(setAsideLook_);
        setAsideLook_ = shown;
    }
    showPointsOfACloud();
    refit();
}

void Viewer::showPointsOfACloud() {
    // A point cloud has nothing to fill: without its points the view would be empty.
    if (currentVertexCount() > 0 && currentTriangleCount() == 0) {
        layers_.points = true;
    }
}

Bounds Viewer::framingBounds() const {
    // The crane is framed by the box of all its poses, so animating it never moves the camera.
    if (object_ != 7) {
        return currentObjectBounds();
    }
    const Bounds envelope = objects_->crane.envelope();
    if (envelope.empty) {
        return envelope;
    }
    // The turn is a signed permutation of the axes, so the turned box's corners bound it exactly.
    const glm::mat4 turn = upAxisRotation(upAxis_);
    Bounds bounds;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) != 0 ? envelope.max.x : envelope.min.x,
                          (corner & 2) != 0 ? envelope.max.y : envelope.min.y,
                          (corner & 4) != 0 ? envelope.max.z : envelope.min.z);
        bounds.extend(glm::vec3(turn * glm::vec4(p, 1.0F)));
    }
    return bounds;
}

void Viewer::setUpAxis(UpAxis axis) {
    if (axis == upAxis_) {
        return;
    }
    upAxis_ = axis;
    selection_.reset();
    refit();
}

float Viewer::arrayStep() const {
    // From the framing bounds, so the crane's array keeps its spacing whatever its pose.
    const Bounds bounds = framingBounds();
    const float radius = bounds.radius();
    return kArraySpacing * (radius > 0.0F ? radius : 1.0F);
}

glm::vec3 Viewer::arrayOffset(std::uint32_t object) const {
    return arrayOffset(object, arrayStep());
}

glm::vec3 Viewer::arrayOffset(std::uint32_t object, float step) const {
    const int rows = arrayMode_ ? arraySize_ : 1;
    const auto row = static_cast<int>(object) / rows;
    const auto column = static_cast<int>(object) % rows;
    const float half = 0.5F * step * static_cast<float>(rows - 1);
    // Row 0 at the top, as the array is read; the array lies in the XY plane.
    return {static_cast<float>(column) * step - half, half - static_cast<float>(row) * step, 0.0F};
}

void Viewer::refit() {
    homeYaw_ = camera_.yawDegrees();
    homePitch_ = camera_.pitchDegrees();
    reframe();
}

void Viewer::reframe() {
    camera_.setAngles(homeYaw_, homePitch_);
    Bounds bounds = framingBounds();
    const bool array = arrayMode_ && arraySize_ > 1 && !bounds.empty;
    if (array) {
        const float span = arrayStep() * static_cast<float>(arraySize_ - 1);
        bounds.min -= glm::vec3(span * 0.5F, span * 0.5F, 0.0F);
        bounds.max += glm::vec3(span * 0.5F, span * 0.5F, 0.0F);
    }
    const glm::dvec3 centre = glm::dvec3(bounds.min) * 0.5 + glm::dvec3(bounds.max) * 0.5;
    // The envelope's cylinder stands along the crane's own tower; it is turned with the crane.
    const Bounds envelope = objects_->crane.envelope();
    const glm::dmat4 turn(upAxisRotation(upAxis_));
    // The copies at the array's corners: the outline of n x n translated copies is the outline
    // of those four, so their points frame the whole array.
    std::vector<glm::dvec3> offsets{glm::dvec3(0.0)};
    if (array) {
        const int last = arraySize_ - 1;
        offsets.clear();
        for (const int copy : {0, last, last * arraySize_, last * arraySize_ + last}) {
            offsets.emplace_back(arrayOffset(static_cast<std::uint32_t>(copy)));
        }
    }
    const std::vector<glm::vec3> envelopePoints = craneEnvelopePoints(envelope);
    // Every vertex of every copy: a sphere fills the view as a sphere, not as the box around it.
    const std::vector<DrawItem> items = currentObjectItems();
    const PointVisitor vertices = [&](const std::function<void(const PointBatch&)>& visit) {
        for (const glm::dvec3& offset : offsets) {
            for (const DrawItem& item : items) {
                if (item.mesh) {
                    visit(PointBatch{item.mesh->positions, glm::dmat4(item.model), offset});
                }
            }
        }
    };
    const PointVisitor envelopeCorners = [&](const std::function<void(const PointBatch&)>& visit) {
        for (const glm::dvec3& offset : offsets) {
            visit(PointBatch{envelopePoints, turn, offset});
        }
    };
    const PointVisitor& points = object_ == 7 ? envelopeCorners : vertices;
    const double aspect =
        static_cast<double>(viewportWidth_) / static_cast<double>(viewportHeight_);
    const ViewAxes axes = camera_.axes();
    // The crane's envelope is much wider than any one pose, so it is framed to reach nearly to
    // the border (it cannot be cut while it moves) and then moved back only as far as keeps the
    // pose itself within the usual fill.
    std::optional<Framed> framed = frameFor(
        points, centre, axes, aspect,
        object_ == 7 ? FramingGoal{kCraneEnvelopeFill, kCraneEnvelopeReach} : FramingGoal{});
    if (framed && object_ == 7) {
        for (int step = 0; step < 8; ++step) {
            const double fill = framedFill(vertices, *framed, axes, aspect);
            if (!(fill > kCranePoseFill)) {
                break;
            }
            framed->distance *= fill / kCranePoseFill;
        }
    }
    camera_.frame(bounds, framed ? framed->distance : 0.0,
                  framed ? std::optional<glm::dvec3>(framed->target) : std::nullopt);
    atHome_ = true;
}

std::vector<DrawItem> Viewer::currentObjectItems() const {
    const glm::mat4 turn = upAxisRotation(upAxis_);
    std::vector<DrawItem> items;
    if (object_ == 7) {
        objects_->crane.appendDrawItems(items);
        for (DrawItem& part : items) {
            part.litInOwnColour = true;
            part.model = turn * part.model;
        }
        return items;
    }
    DrawItem item;
    item.model = turn;
    const auto index = static_cast<std::size_t>(object_);
    item.mesh = isTextured(style_) ? objects_->texturedMeshes[index] : objects_->meshes[index];
    item.colour = kObjectColour;
    items.push_back(item);
    return items;
}

const Crane& Viewer::crane() const {
    return objects_->crane;
}

Bounds Viewer::currentObjectBounds() const {
    Bounds bounds;
    for (const DrawItem& item : currentObjectItems()) {
        if (!item.mesh) {
            continue;
        }
        // From the mesh's cache: a frame asks for these bounds once per copy of an array.
        const Bounds local = item.mesh->derived().bounds(*item.mesh);
        if (local.empty) {
            continue;
        }
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) != 0 ? local.max.x : local.min.x,
                              (corner & 2) != 0 ? local.max.y : local.min.y,
                              (corner & 4) != 0 ? local.max.z : local.min.z);
            bounds.extend(glm::vec3(item.model * glm::vec4(p, 1.0F)));
        }
    }
    return bounds;
}

std::size_t Viewer::currentVertexCount() const {
    std::size_t count = 0;
    for (const DrawItem& item : currentObjectItems()) {
        count += item.mesh ? item.mesh->vertexCount() : 0;
    }
    return count;
}

std::size_t Viewer::currentTriangleCount() const {
    std::size_t count = 0;
    for (const DrawItem& item : currentObjectItems()) {
        count += item.mesh ? item.mesh->triangleCount() : 0;
    }
    return count;
}

bool Viewer::currentObjectHasTexcoords() const {
    const std::vector<DrawItem> items = currentObjectItems();
    return std::all_of(items.begin(), items.end(), [](const DrawItem& item) {
        return !item.mesh || item.mesh->hasTexcoords();
    });
}

bool Viewer::currentObjectHasColours() const {
    const std::vector<DrawItem> items = currentObjectItems();
    return std::any_of(items.begin(), items.end(),
                       [](const DrawItem& item) { return item.mesh && item.mesh->hasColors(); });
}

std::string Viewer::objectName() const {
    static constexpr std::array<const char*, kObjectCount + 1> kNames = {
        "", "tetrahedron", "cube", "cone", "cylinder", "sphere", "", "crane", "chess board"};
    if (object_ == 6) {
        return loadedName_;
    }
    return kNames[static_cast<std::size_t>(object_)];
}

bool Viewer::pressKey(std::string_view keyName) {
    const KeyBinding* binding = findKeyBinding(keyName);
    if (binding == nullptr) {
        return false;
    }
    apply(binding->action);
    return true;
}

void Viewer::apply(Action action) {
    switch (action) {
        case Action::TogglePoints:
            layers_.points = !layers_.points;
            break;
        case Action::ToggleLines:
            layers_.lines = !layers_.lines;
            break;
        case Action::ToggleFill:
            layers_.fill = !layers_.fill;
            break;
        case Action::ShowTetrahedron:
            showObject(1);
            break;
        case Action::ShowCube:
            showObject(2);
            break;
        case Action::ShowCone:
            showObject(3);
            break;
        case Action::ShowCylinder:
            showObject(4);
            break;
        case Action::ShowSphere:
            showObject(5);
            break;
        case Action::ShowLoadedModel:
            showObject(6);
            break;
        case Action::ShowHierarchicalModel:
            showObject(7);
            break;
        case Action::ShowChessBoard:
            showObject(8);
            break;
        case Action::ToggleArray:
            arrayMode_ = !arrayMode_;
            selection_.reset();
            refit();
            break;
        case Action::GrowArray:
        case Action::ShrinkArray: {
            if (!arrayMode_) {
                break;
            }
            const int size =
                std::clamp(arraySize_ + (action == Action::GrowArray ? 1 : -1), 1, kMaxArraySize);
            if (size != arraySize_) {
                arraySize_ = size;
                selection_.reset();
                refit();
            }
            break;
        }
        case Action::ToggleAnimation:
            animating_ = !animating_;
            break;
        case Action::FillSolid:
            style_ = FillStyle::Solid;
            break;
        case Action::FillChess:
            style_ = FillStyle::Chess;
            break;
        case Action::FillFlatLit:
            style_ = FillStyle::FlatLit;
            break;
        case Action::FillGouraudLit:
            style_ = FillStyle::GouraudLit;
            break;
        case Action::TextureUnlit:
            style_ = FillStyle::TextureUnlit;
            break;
        case Action::TextureFlatLit:
            style_ = FillStyle::TextureFlatLit;
            break;
        case Action::TextureGouraudLit:
            style_ = FillStyle::TextureGouraudLit;
            break;
        case Action::FillPhongLit:
            style_ = FillStyle::PhongLit;
            break;
        case Action::ToggleUserShader:
            userShader_ = !userShader_;
            break;
        case Action::ToggleLight0:
            lightOn_[0] = !lightOn_[0];
            break;
        case Action::ToggleLight1:
            lightOn_[1] = !lightOn_[1];
            break;
        case Action::NextMaterial:
            material_ = (material_ + 1) % kMaterialCount;
            break;
        case Action::PerspectiveProjection:
            camera_.setProjection(Projection::Perspective);
            break;
        case Action::ParallelProjection:
            camera_.setProjection(Projection::Parallel);
            break;
        case Action::OrbitLeft:
            camera_.orbit(-kOrbitStepDegrees, 0.0);
            atHome_ = false;
            break;
        case Action::OrbitRight:
            camera_.orbit(kOrbitStepDegrees, 0.0);
            atHome_ = false;
            break;
        case Action::OrbitUp:
            camera_.orbit(0.0, kOrbitStepDegrees);
            atHome_ = false;
            break;
        case Action::OrbitDown:
            camera_.orbit(0.0, -kOrbitStepDegrees);
            atHome_ = false;
            break;
        case Action::MoveCloser:
            camera_.dolly(kDollyStep);
            atHome_ = false;
            break;
        case Action::MoveFarther:
            camera_.dolly(1.0 / kDollyStep);
            atHome_ = false;
            break;
        case Action::ResetView:
            reframe();
            break;
        case Action::ToggleHelp:
            help_ = !help_;
            break;
        case Action::CycleNormals:
            normals_ = normals_ == NormalsView::Off    ? NormalsView::Face
                       : normals_ == NormalsView::Face ? NormalsView::Vertex
                                                       : NormalsView::Off;
            break;
        case Action::TogglePickBuffer:
            pickBuffer_ = !pickBuffer_;
            break;
        case Action::ToggleFrames:
            frames_ = !frames_;
            break;
        case Action::Dof1Up:
            objects_->crane.dof(0).stepUp();
            break;
        case Action::Dof1Down:
            objects_->crane.dof(0).stepDown();
            break;
        case Action::Dof2Up:
            objects_->crane.dof(1).stepUp();
            break;
        case Action::Dof2Down:
            objects_->crane.dof(1).stepDown();
            break;
        case Action::Dof3Up:
            objects_->crane.dof(2).stepUp();
            break;
        case Action::Dof3Down:
            objects_->crane.dof(2).stepDown();
            break;
        case Action::Dof1Faster:
            objects_->crane.dof(0).speedUp();
            break;
        case Action::Dof1Slower:
            objects_->crane.dof(0).speedDown();
            break;
        case Action::Dof2Faster:
            objects_->crane.dof(1).speedUp();
            break;
        case Action::Dof2Slower:
            objects_->crane.dof(1).speedDown();
            break;
        case Action::Dof3Faster:
            objects_->crane.dof(2).speedUp();
            break;
        case Action::Dof3Slower:
            objects_->crane.dof(2).speedDown();
            break;
        case Action::HideInspection:
            inspected_.reset();
            break;
        case Action::SaveScreenshot:
        case Action::OpenModel:
            break;
    }
}

void Viewer::drag(double dx, double dy) {
    const double degreesPerPixel = kDragDegreesPerHeight / std::max(viewportHeight_, 1);
    // Dragging right turns the scene right (the camera left); dragging down tilts it towards us.
    camera_.orbit(-dx * degreesPerPixel, dy * degreesPerPixel);
    atHome_ = false;
}

void Viewer::pan(double dx, double dy) {
    camera_.pan(dx, dy, viewportHeight_);
    atHome_ = false;
}

void Viewer::wheel(double notches) {
    // pow underflows to 0 or overflows to infinity for huge turns: dolly takes those as the
    // closest and the farthest limit.
    camera_.dolly(std::pow(kDollyStep, notches));
    atHome_ = false;
}

void Viewer::advanceTime(double seconds) {
    if (!(seconds > 0.0) || !std::isfinite(seconds)) {
        return;
    }
    clock_ = std::min(clock_ + seconds, std::numeric_limits<double>::max());
    camera_.advance(seconds);
    if (animating_) {
        lightAngle_ = std::fmod(lightAngle_ + kLightOrbitSpeed * seconds, 2.0 * std::numbers::pi);
        objects_->crane.advance(seconds);
    }
}

void Viewer::applyPick(const std::optional<PickHit>& hit, const Frame& pickedFrame) {
    if (!hit || hit->item >= pickedFrame.items.size()) {
        // The camera keeps its target: deselecting should not move the view.
        selection_.reset();
        inspected_.reset();
        return;
    }
    const DrawItem& item = pickedFrame.items[hit->item];
    inspected_.reset();
    selection_ = Selection{item.pickObject, item.firstTriangle + hit->triangle};
    if (arrayMode_ && arraySize_ > 1) {
        // Orbit around the picked object from now on (P5.5).
        const Bounds bounds = framingBounds();
        const glm::vec3 centre = bounds.empty ? glm::vec3(0.0F) : bounds.center();
        camera_.glideTargetTo(centre + arrayOffset(item.pickObject), kTargetGlideSeconds);
        atHome_ = false;
    }
}

void Viewer::setInspectedPixel(InspectedPixel inspected) {
    inspected_ = std::move(inspected);
    inspectedFrame_ = buildFrame();
    inspectedWidth_ = viewportWidth_;
    inspectedHeight_ = viewportHeight_;
    inspectedTexture_ = textureVersion_;
}

std::optional<InspectedPixel> Viewer::inspectedPixel() const {
    return buildFrame().inspectionBox ? inspected_ : std::nullopt;
}

void Viewer::setDofValue(int index, double value) {
    objects_->crane.dof(index).setValue(value);
}

void Viewer::setDofSpeed(int index, double speed) {
    objects_->crane.dof(index).setSpeed(speed);
}

void Viewer::turnCamera(double yawDegrees) {
    if (std::isfinite(yawDegrees)) {
        camera_.orbit(std::fmod(yawDegrees, 360.0), 0.0);
    }
}

void Viewer::setCameraYaw(double yawDegrees) {
    camera_.setYaw(yawDegrees);
}

void Viewer::setViewportSize(int width, int height) {
    const int newWidth = std::max(width, 1);
    const int newHeight = std::max(height, 1);
    if (newWidth == viewportWidth_ && newHeight == viewportHeight_) {
        return;
    }
    viewportWidth_ = newWidth;
    viewportHeight_ = newHeight;
    // The framing depends on the view's shape: a camera the user has not moved is framed anew.
    if (atHome_) {
        reframe();
    }
}

std::size_t Viewer::normalLineStride() const {
    std::size_t stride = 1;
    if (normals_ == NormalsView::Off) {
        return stride;
    }
    for (const DrawItem& item : currentObjectItems()) {
        if (item.mesh) {
            stride = std::max(stride, igstudio::normalLineStride(normals_ == NormalsView::Face
                                                                     ? item.mesh->triangleCount()
                                                                     : item.mesh->vertexCount()));
        }
    }
    return stride;
}

void Viewer::appendNodeAxes(const glm::mat4& place, std::vector<NodeAxes>& out) const {
    if (object_ != 7) {
        // A single mesh is one node: its frame is the model's origin and axes.
        out.push_back(NodeAxes{place * upAxisRotation(upAxis_), std::nullopt});
        return;
    }
    std::vector<NodeFrame> frames;
    objects_->crane.appendNodeFrames(frames, place * upAxisRotation(upAxis_));
    for (const NodeFrame& frame : frames) {
        out.push_back(NodeAxes{frame.world, frame.dof
                                                ? std::optional<glm::vec3>(dofColour(*frame.dof))
                                                : std::nullopt});
    }
}

Frame Viewer::buildFrame() const {
    Frame frame;
    const float aspect =
        static_cast<float>(viewportWidth_) / static_cast<float>(std::max(viewportHeight_, 1));
    frame.view = camera_.viewMatrix();
    frame.projection = camera_.projectionMatrix(aspect);
    frame.eye = camera_.eye();
    frame.axes = axes_;
    frame.background = background_;
    frame.transparentBackground = transparentBackground_;
    frame.layers = layers_;
    frame.style = style_;
    frame.selection = selection_;
    frame.helpOverlay = help_;
    frame.normals = normals_;
    frame.pickBuffer = pickBuffer_;
    frame.userShader = userShader_;
    frame.time = static_cast<float>(clock_);

    std::vector<DrawItem> objectItems = currentObjectItems();
    const Bounds bounds = currentObjectBounds();
    const float radius = bounds.radius() > 0.0F ? bounds.radius() : 1.0F;
    // Long enough to stick out of the object wherever it sits.
    const glm::vec3 reach =
        bounds.empty ? glm::vec3(1.0F) : glm::max(glm::abs(bounds.min), glm::abs(bounds.max));
    frame.axesLength = 1.3F * std::max({reach.x, reach.y, reach.z});

    frame.lights[0] = whiteDirectionalLight();
    frame.lights[0].enabled = lightOn_[0];
    frame.lights[1] = magentaOrbitingLight(bounds.empty ? glm::vec3(0.0F) : bounds.center(), radius,
                                           static_cast<float>(lightAngle_));
    frame.lights[1].enabled = lightOn_[1];
    frame.material = materials()[static_cast<std::size_t>(material_)];
    // From the framed box, so that the crane's lines keep their length whatever its pose.
    const Bounds framed = framingBounds();
    const float diagonal = framed.empty ? 2.0F : 2.0F * std::max(framed.radius(), 1e-6F);
    frame.normalLength =
        (object_ == 7 ? kCraneNormalLengthFraction : kNormalLengthFraction) * diagonal;
    frame.nodeAxesLength = kNodeAxesLengthFraction * diagonal;

    const int rows = arrayMode_ ? arraySize_ : 1;
    const auto objectCount = static_cast<std::uint32_t>(rows * rows);
    const std::vector<std::size_t> targets = standInTargets(objectItems);
    for (std::size_t i = 0; i < objectItems.size(); ++i) {
        if (targets[i] != 0) {
            StandIns::Built built = StandIns::ready(objectItems[i].mesh, targets[i]);
            objectItems[i].standIn = std::move(built.mesh);
            objectItems[i].standInCullsBackFaces = built.cullsBackFaces;
        }
    }
    const float step = arrayStep();
    for (std::uint32_t objectIndex = 0; objectIndex < objectCount; ++objectIndex) {
        const glm::mat4 place = glm::translate(glm::mat4(1.0F), arrayOffset(objectIndex, step));
        if (frames_) {
            appendNodeAxes(place, frame.nodeAxes);
        }
        std::uint32_t firstTriangle = 0;
        for (DrawItem item : objectItems) {
            if (!item.mesh) {
                continue;
            }
            item.model = place * item.model;
            item.pickObject = objectIndex;
            item.firstTriangle = firstTriangle;
            firstTriangle += static_cast<std::uint32_t>(item.mesh->triangleCount());
            frame.items.push_back(std::move(item));
        }
    }
    frame.inspectionBox =
        inspected_ && samePicture(frame, inspectedFrame_) && inspectedWidth_ == viewportWidth_ &&
        inspectedHeight_ == viewportHeight_ && inspectedTexture_ == textureVersion_;
    return frame;
}

std::vector<std::size_t> Viewer::standInTargets(const std::vector<DrawItem>& items) const {
    const std::size_t copies = arrayMode_ ? static_cast<std::size_t>(arraySize_ * arraySize_) : 1;
    std::size_t total = 0;
    for (const DrawItem& item : items) {
        total += item.mesh ? item.mesh->triangleCount() : 0;
    }
    total *= copies;
    std::vector<std::size_t> targets;
    targets.reserve(items.size());
    for (const DrawItem& item : items) {
        targets.push_back(item.mesh ? standInTarget(item.mesh->triangleCount(), total) : 0);
    }
    return targets;
}

std::vector<StandIns::Wanted> Viewer::wantedStandIns() const {
    const std::vector<DrawItem> items = currentObjectItems();
    const std::vector<std::size_t> targets = standInTargets(items);
    std::vector<StandIns::Wanted> wanted;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (targets[i] != 0) {
            wanted.push_back(StandIns::Wanted{items[i].mesh, targets[i]});
        }
    }
    return wanted;
}

void Viewer::requestStandIns() {
    objects_->standIns.want(wantedStandIns());
}

void Viewer::waitForStandIns() const {
    objects_->standIns.waitAll();
}

double Viewer::standInBuildSeconds() const {
    double seconds = 0.0;
    for (const StandIns::Wanted& one : wantedStandIns()) {
        seconds = std::max(seconds, objects_->standIns.buildingSeconds(one.mesh, one.target));
    }
    return seconds;
}

}  // namespace igstudio
