#include "scene/viewer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/normal_lines.hpp"
#include "core/normals.hpp"
#include "core/primitives.hpp"
#include "core/revolution/profile_as_model.hpp"
#include "core/solids.hpp"
#include "core/stand_in.hpp"
#include "scene/crane/shown_crane.hpp"
#include "scene/default_model.hpp"
#include "scene/key_table.hpp"
#include "scene/shown_array.hpp"
#include "scene/shown_mesh.hpp"
#include "scene/stand_ins.hpp"

namespace igstudio {

namespace {

constexpr double kOrbitStepDegrees = 5.0;
constexpr double kDollyStep = 0.9;               // PgUp and one wheel notch: 10% closer
constexpr double kDragDegreesPerHeight = 180.0;  // a drag over the full view height turns 180
constexpr double kLightOrbitSpeed = 0.8;         // radians per second while animating
constexpr double kTargetGlideSeconds = 0.5;      // the camera turning to a picked array object

constexpr int kSolidSides = 32;
constexpr int kMaxSphereVertices = 2'000'000;

std::shared_ptr<const Mesh> withNormals(Mesh mesh) {
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

}  // namespace

struct Viewer::Objects {
    ShownMesh tetrahedron{"tetrahedron", withNormals(makeTetrahedron())};
    ShownMesh cube{"cube", withNormals(makeCube())};
    // Made with their sides by setSolidSides.
    ShownMesh cone{"cone", nullptr};
    ShownMesh cylinder{"cylinder", nullptr};
    ShownMesh sphere{"sphere", nullptr};
    // A loaded model or a revolved profile (setLoadedModel); the trefoil knot until one is given.
    ShownMesh loaded{"trefoil knot", withNormals(makeTrefoilKnot())};
    ShownCrane crane;
    ShownMesh board{"chess board", withNormals(makeChessBoard())};
    // The object each key 1 to kObjectCount shows.
    std::array<const ShownObject*, kObjectCount + 1> byKey{
        nullptr, &tetrahedron, &cube, &cone, &cylinder, &sphere, &loaded, &crane, &board};
    int solidSides = 0;  // the wedges of the cone, the cylinder and the sphere
    // Last, so that it goes first: its destructor waits for builds that read the meshes.
    StandIns standIns;
};

Viewer::Viewer() : objects_(std::make_unique<Objects>()) {
    setSolidSides(kSolidSides);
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
    objects_->cone.setMeshes(withNormals(makeCone(sides)));
    objects_->cylinder.setMeshes(withNormals(makeCylinder(sides)),
                                 withNormals(makeTexturedCylinder(sides)));
    objects_->sphere.setMeshes(withNormals(makeSphere(sides, rings)),
                               withNormals(makeTexturedSphere(sides, rings)));
    const ShownObject* shown = &selected();
    if (shown == &objects_->cone || shown == &objects_->cylinder || shown == &objects_->sphere) {
        selection_.reset();
        reframe();
    }
}

Viewer::~Viewer() = default;

const ShownObject& Viewer::selected() const {
    return *objects_->byKey[static_cast<std::size_t>(object_)];
}

ShownArray Viewer::shown() const {
    return ShownArray(selected(), arrayMode_ ? arraySize_ : 1);
}

Showing Viewer::showing() const {
    return Showing{upAxisRotation(upAxis_), style_};
}

bool Viewer::showsLoadedModel() const {
    return &selected() == &objects_->loaded;
}

bool Viewer::showsOpenedModel() const {
    return showsLoadedModel() && openedModelLook_;
}

const std::string& Viewer::loadedModelName() const {
    return objects_->loaded.name();
}

void Viewer::setLoadedModel(std::shared_ptr<const Mesh> mesh, std::string name,
                            std::shared_ptr<const Mesh> texturedMesh) {
    objects_->loaded.setMeshes(std::move(mesh), std::move(texturedMesh));
    objects_->loaded.setName(std::move(name));
    if (showsLoadedModel()) {
        selection_.reset();
        showPointsOfACloud();
        refit();
    }
}

void Viewer::reloadLoadedModel(std::shared_ptr<const Mesh> mesh,
                               std::shared_ptr<const Mesh> texturedMesh) {
    objects_->loaded.setMeshes(std::move(mesh), std::move(texturedMesh));
    if (showsLoadedModel()) {
        selection_.reset();
    }
}

void Viewer::useOpenedModelLook(bool hasTexture) {
    const std::shared_ptr<const Mesh>& textured = objects_->loaded.texturedMesh();
    const Look opened = openedModelLook(hasTexture && textured && textured->hasTexcoords());
    if (showsLoadedModel()) {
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

bool Viewer::loadedModelIsProfile() const {
    const std::shared_ptr<const Mesh>& mesh = objects_->loaded.mesh();
    return mesh && profileAxisOf(*mesh).has_value();
}

void Viewer::revolveShownProfile() {
    const std::shared_ptr<const Mesh>& mesh = objects_->loaded.mesh();
    const std::optional<Axis> axis = mesh ? profileAxisOf(*mesh) : std::nullopt;
    if (!showsLoadedModel() || !axis) {
        return;
    }
    const RevolutionOptions options{*axis, objects_->solidSides};
    const std::string name =
        objects_->loaded.name() + " revolved about " + std::string(1, axisName(*axis));
    std::shared_ptr<const Mesh> textured = withNormals(revolveTextured(mesh->positions, options));
    // The points a cloud turned on: a solid shows its fill, as a profile opened as one does.
    layers_.points = false;
    setLoadedModel(withNormals(revolve(mesh->positions, options)), name, std::move(textured));
    useOpenedModelLook(false);
}

void Viewer::showPointsOfACloud() {
    // A point cloud has nothing to fill: without its points the view would be empty. A model of
    // lines alone (a glTF lines primitive) is drawn as its lines, with no dots at their ends,
    // but for a profile shown as a model, whose points are what its file gives.
    if (currentVertexCount() == 0 || currentTriangleCount() != 0) {
        return;
    }
    const std::vector<DrawItem> items = currentObjectItems();
    const bool lines = std::any_of(items.begin(), items.end(), [](const DrawItem& item) {
        return item.mesh && !item.mesh->lines.empty();
    });
    if (!lines || (showsLoadedModel() && loadedModelIsProfile())) {
        layers_.points = true;
    }
}

void Viewer::setUpAxis(UpAxis axis) {
    if (axis == upAxis_) {
        return;
    }
    upAxis_ = axis;
    selection_.reset();
    refit();
}

void Viewer::refit() {
    homeYaw_ = camera_.yawDegrees();
    homePitch_ = camera_.pitchDegrees();
    reframe();
}

void Viewer::reframe() {
    camera_.setAngles(homeYaw_, homePitch_);
    const ShownArray shown = this->shown();
    const Showing showing = this->showing();
    const Bounds bounds = shown.framingBounds(showing);
    const glm::dvec3 centre = glm::dvec3(bounds.min) * 0.5 + glm::dvec3(bounds.max) * 0.5;
    const std::array<glm::dvec3, 1> atOrigin{glm::dvec3(0.0)};
    const double aspect =
        static_cast<double>(viewportWidth_) / static_cast<double>(viewportHeight_);
    const std::optional<Framed> framed =
        shown.frame(showing, FramingRequest{atOrigin, centre, camera_.axes(), aspect});
    camera_.frame(bounds, framed ? framed->distance : 0.0,
                  framed ? std::optional<glm::dvec3>(framed->target) : std::nullopt);
    atHome_ = true;
}

std::vector<DrawItem> Viewer::currentObjectItems() const {
    return selected().items(showing());
}

const Crane& Viewer::crane() const {
    return objects_->crane.crane();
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
    return selected().name();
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
            objects_->crane.crane().dof(0).stepUp();
            break;
        case Action::Dof1Down:
            objects_->crane.crane().dof(0).stepDown();
            break;
        case Action::Dof2Up:
            objects_->crane.crane().dof(1).stepUp();
            break;
        case Action::Dof2Down:
            objects_->crane.crane().dof(1).stepDown();
            break;
        case Action::Dof3Up:
            objects_->crane.crane().dof(2).stepUp();
            break;
        case Action::Dof3Down:
            objects_->crane.crane().dof(2).stepDown();
            break;
        case Action::Dof1Faster:
            objects_->crane.crane().dof(0).speedUp();
            break;
        case Action::Dof1Slower:
            objects_->crane.crane().dof(0).speedDown();
            break;
        case Action::Dof2Faster:
            objects_->crane.crane().dof(1).speedUp();
            break;
        case Action::Dof2Slower:
            objects_->crane.crane().dof(1).speedDown();
            break;
        case Action::Dof3Faster:
            objects_->crane.crane().dof(2).speedUp();
            break;
        case Action::Dof3Slower:
            objects_->crane.crane().dof(2).speedDown();
            break;
        case Action::HideInspection:
            inspected_.reset();
            break;
        case Action::RevolveProfile:
            revolveShownProfile();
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
        objects_->crane.crane().advance(seconds);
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
    // In an array, orbit around the picked object from now on (P5.5).
    if (const std::optional<glm::vec3> centre = shown().pickedCentre(showing(), item.pickObject)) {
        camera_.glideTargetTo(*centre, kTargetGlideSeconds);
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
    objects_->crane.crane().dof(index).setValue(value);
}

void Viewer::setDofSpeed(int index, double speed) {
    objects_->crane.crane().dof(index).setSpeed(speed);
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

    const Showing showing = this->showing();
    // The current pose of one copy, which the lights and the axes are sized to.
    const Bounds bounds = boundsOfItems(currentObjectItems());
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

    const ShownArray shown = this->shown();
    frame.normalLength = shown.normalLength(showing);
    frame.nodeAxesLength = shown.nodeAxesLength(showing);
    frame.items = shown.items(showing);
    const std::vector<StandIns::Wanted> wanted = wantedStandIns(frame.items);
    for (const StandIns::Wanted& one : wanted) {
        const StandIns::Built built = StandIns::ready(one.mesh, one.target);
        for (DrawItem& item : frame.items) {
            if (item.mesh == one.mesh) {
                item.standIn = built.mesh;
                item.standInCullsBackFaces = built.cullsBackFaces;
            }
        }
    }
    if (frames_) {
        shown.appendNodeAxes(showing, glm::mat4(1.0F), frame.nodeAxes);
    }
    frame.inspectionBox =
        inspected_ && samePicture(frame, inspectedFrame_) && inspectedWidth_ == viewportWidth_ &&
        inspectedHeight_ == viewportHeight_ && inspectedTexture_ == textureVersion_;
    return frame;
}

std::vector<StandIns::Wanted> Viewer::wantedStandIns(const std::vector<DrawItem>& frameItems) {
    // The whole frame's triangles decide (core/stand_in.hpp): an array wants smaller stand-ins.
    std::size_t total = 0;
    for (const DrawItem& item : frameItems) {
        total += item.mesh ? item.mesh->triangleCount() : 0;
    }
    std::vector<StandIns::Wanted> wanted;
    for (const DrawItem& item : frameItems) {
        if (!item.mesh || std::any_of(wanted.begin(), wanted.end(),
                                      [&item](const auto& one) { return one.mesh == item.mesh; })) {
            continue;
        }
        if (const std::size_t target = standInTarget(item.mesh->triangleCount(), total);
            target != 0) {
            wanted.push_back(StandIns::Wanted{item.mesh, target});
        }
    }
    return wanted;
}

void Viewer::requestStandIns() {
    objects_->standIns.want(wantedStandIns(shown().items(showing())));
}

void Viewer::waitForStandIns() const {
    objects_->standIns.waitAll();
}

double Viewer::standInBuildSeconds() const {
    double seconds = 0.0;
    for (const StandIns::Wanted& one : wantedStandIns(shown().items(showing()))) {
        seconds = std::max(seconds, objects_->standIns.buildingSeconds(one.mesh, one.target));
    }
    return seconds;
}

}  // namespace igstudio
