#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh.hpp"
#include "scene/actions.hpp"
#include "scene/camera.hpp"
#include "scene/frame.hpp"
#include "scene/input_event.hpp"
#include "scene/opened_model_look.hpp"
#include "scene/stand_ins.hpp"
#include "scene/up_axis.hpp"

namespace igstudio {

class Crane;
class ShownArray;
class ShownObject;
struct Showing;

// What the pick pass found under a pixel: which draw item of the frame and which of its triangles.
struct PickHit {
    std::uint32_t item = 0;
    std::uint32_t triangle = 0;
};

// Inspect a pixel (Ctrl + right click, `inspect:X,Y`): the line an inspection printed and the
// pixel it was asked for (origin top-left).
struct InspectedPixel {
    int x = 0;
    int y = 0;
    std::string line;
    friend bool operator==(const InspectedPixel&, const InspectedPixel&) = default;
};

// The whole interactive state of the viewer and the rules that change it. The window and the
// headless `--keys` replay both drive this one class, so they cannot disagree.
class Viewer {
  public:
    static constexpr int kObjectCount = 8;
    static constexpr int kMaxArraySize = 10;

    Viewer();
    ~Viewer();
    Viewer(const Viewer&) = delete;
    Viewer& operator=(const Viewer&) = delete;

    // Object 6: a loaded model (or a revolved profile), shown from now on when 6 is pressed.
    // `texturedMesh`, if given, is drawn in the textured modes (a revolved profile's seam variant).
    void setLoadedModel(std::shared_ptr<const Mesh> mesh, std::string name,
                        std::shared_ptr<const Mesh> texturedMesh = nullptr);

    // Object 6's file was rewritten on disk (--watch): its new mesh, shown as the old one was,
    // the camera and the look kept; only the picked triangle goes (its numbers changed).
    void reloadLoadedModel(std::shared_ptr<const Mesh> mesh,
                           std::shared_ptr<const Mesh> texturedMesh = nullptr);

    // Object 6 now holds a model opened from a file: it takes kOpenedModelLook, textured when
    // `hasTexture` (the file brought an image, or --texture gave one) and the model has texture
    // coordinates. From then on object 6 keeps a look of its own, apart from the one the
    // built-in objects share: showing 6 or another object switches to that side's look as the
    // keys last left it. Does not show object 6 (ShowLoadedModel does).
    void useOpenedModelLook(bool hasTexture);
    // Whether the current object is a model opened from a file, in its own look.
    [[nodiscard]] bool showsOpenedModel() const;
    // Whether the current object is object 6, the loaded model (in any look).
    [[nodiscard]] bool showsLoadedModel() const;
    // Whether object 6 is a profile opened as a model (profileAxisOf), which `o` revolves.
    [[nodiscard]] bool loadedModelIsProfile() const;

    // Objects 3, 4 and 5 (cone, cylinder, sphere) with `sides` wedges, the sphere with half as
    // many rings: they are solids of revolution like a revolved profile, so --sides applies.
    void setSolidSides(int sides);

    void apply(Action action);
    // A key by name; keys that are not in the key table are ignored. Returns whether it was bound.
    bool pressKey(std::string_view keyName);
    void drag(double dx, double dy);
    // Moves the camera's target in the view plane with the cursor (Shift + left or middle drag).
    void pan(double dx, double dy);
    void wheel(double notches);
    void advanceTime(double seconds);
    void applyPick(const std::optional<PickHit>& hit, const Frame& pickedFrame);
    // The last inspection, made on the picture the view shows now. It is shown in a box over the
    // view while the view shows that picture (samePicture, at the same view size and texture):
    // whatever changes what is drawn, by a key, the mouse, the panel, time or a file opened,
    // hides it, without a list of the changes to forget one from. The next inspection replaces
    // it; a pick and Escape (HideInspection) drop it.
    void setInspectedPixel(InspectedPixel inspected);
    // The inspection while the view shows what it described; none otherwise.
    [[nodiscard]] std::optional<InspectedPixel> inspectedPixel() const;
    // The texture the renderer draws (it holds the image) is another from now on.
    void textureChanged() { ++textureVersion_; }
    void setViewportSize(int width, int height);
    // Sets the hierarchical model's DOF `index` (0-based) to a value or speed, kept within its
    // limits as the keys keep it (see Dof). An index out of range throws std::out_of_range.
    void setDofValue(int index, double value);
    void setDofSpeed(int index, double speed);

    // Each item of the frame carries its mesh's stand-in when one has been built (see
    // requestStandIns); the frame is full detail unless the caller sets frame.coarse.
    [[nodiscard]] Frame buildFrame() const;

    // Starts building the stand-ins the current object wants (its triangles, times the copies
    // of the array, over kStandInThreshold) on the viewer's one stand-in queue, and gives up
    // the builds of anything else (another array size, a model no longer shown). Only the
    // window and `render --moving` ask: a still frame never needs one.
    void requestStandIns();
    // Waits until the builds requestStandIns started have ended.
    void waitForStandIns() const;
    // How long the current object's stand-in has been building, in seconds; 0 when none is
    // building (ready, or not wanted).
    [[nodiscard]] double standInBuildSeconds() const;

    [[nodiscard]] int object() const { return object_; }
    [[nodiscard]] const Layers& layers() const { return layers_; }
    [[nodiscard]] FillStyle fillStyle() const { return style_; }
    [[nodiscard]] bool axesVisible() const { return axes_; }
    void setAxesVisible(bool visible) { axes_ = visible; }
    [[nodiscard]] glm::vec3 background() const { return background_; }
    void setBackground(const glm::vec3& colour) { background_ = colour; }
    [[nodiscard]] bool transparentBackground() const { return transparentBackground_; }
    void setTransparentBackground(bool transparent) { transparentBackground_ = transparent; }
    // Which axis of the models points up: every object is shown turned so that it points along
    // +Y, and framed anew. It stays when another model is loaded.
    [[nodiscard]] UpAxis upAxis() const { return upAxis_; }
    void setUpAxis(UpAxis axis);
    // Turns the camera about the up axis (a turntable's step), keeping its target and distance.
    void turnCamera(double yawDegrees);
    // Sets the camera's yaw, keeping the rest: a turntable's frame k is at its first frame's
    // yaw + 360 k / frames, so frames at the same angle are the same frame.
    void setCameraYaw(double yawDegrees);
    [[nodiscard]] bool animating() const { return animating_; }
    // Whether time changes what is shown (animation on, or the camera gliding to a new target):
    // the window keeps its clock and redraws running while this holds.
    [[nodiscard]] bool moving() const { return animating_ || camera_.gliding(); }
    [[nodiscard]] bool helpVisible() const { return help_; }
    // The views that show how it works (docs/seeing-how-it-works.md): n, b and g.
    [[nodiscard]] NormalsView normalsView() const { return normals_; }
    [[nodiscard]] bool pickBufferVisible() const { return pickBuffer_; }
    [[nodiscard]] bool framesVisible() const { return frames_; }
    // Every how-many-th triangle (face normals) or vertex (vertex normals) of the current object
    // has its normal drawn: 1 but on meshes of over kMaxNormalLines; 1 when the view is off.
    [[nodiscard]] std::size_t normalLineStride() const;
    [[nodiscard]] bool arrayMode() const { return arrayMode_; }
    [[nodiscard]] int arraySize() const { return arraySize_; }
    [[nodiscard]] bool lightEnabled(int index) const { return lightOn_[index]; }
    // Whether the lit styles show the user's shader (F9 toggles; see Frame::userShader).
    [[nodiscard]] bool userShaderShown() const { return userShader_; }
    [[nodiscard]] int materialIndex() const { return material_; }
    [[nodiscard]] const Camera& camera() const { return camera_; }
    [[nodiscard]] const std::optional<Selection>& selection() const { return selection_; }
    [[nodiscard]] double clock() const { return clock_; }
    [[nodiscard]] int viewportWidth() const { return viewportWidth_; }
    [[nodiscard]] int viewportHeight() const { return viewportHeight_; }
    [[nodiscard]] const std::string& loadedModelName() const;
    // Vertex and triangle counts of the current object (all its parts, one copy).
    [[nodiscard]] std::size_t currentVertexCount() const;
    [[nodiscard]] std::size_t currentTriangleCount() const;
    // Whether every part of the current object, as drawn in the current style, has texture
    // coordinates; the textured modes light the parts without them with the material instead.
    [[nodiscard]] bool currentObjectHasTexcoords() const;
    // Whether some part of the current object has vertex colours (they are its Kd when lit).
    [[nodiscard]] bool currentObjectHasColours() const;
    [[nodiscard]] std::string objectName() const;
    // The hierarchical model (object 7) with its degrees of freedom.
    [[nodiscard]] const Crane& crane() const;

    // The current object's items turned to the up axis (one copy, no array), for export and counts.
    [[nodiscard]] std::vector<DrawItem> currentObjectItems() const;

  private:
    struct Objects;

    void showObject(int object);
    [[nodiscard]] Look look() const { return {style_, {lightOn_[0], lightOn_[1]}}; }
    void setLook(const Look& look);
    // Turns the points layer on if the current object is a point cloud (vertices, no triangles,
    // no lines) or a profile shown as a model.
    void showPointsOfACloud();
    // `o`: object 6, a profile opened as a model, becomes its solid of revolution about the
    // axis it lies around, with the sides of the solids, as `--profile` makes it, in the look a
    // revolved profile opens in. Anything else stays as it is.
    void revolveShownProfile();
    // Frames the current object from the camera's present angles, which Home then returns to.
    void refit();
    // Frames the current object from the angles it was shown at (Home, a new view size).
    void reframe();
    // The object the last number key chose, and what the view shows of it: the n x n array of
    // it, of one copy when the array is off.
    [[nodiscard]] const ShownObject& selected() const;
    [[nodiscard]] ShownArray shown() const;
    [[nodiscard]] Showing showing() const;
    // The meshes of `frameItems` that want a stand-in, each once, with its size.
    [[nodiscard]] static std::vector<StandIns::Wanted> wantedStandIns(
        const std::vector<DrawItem>& frameItems);

    std::unique_ptr<Objects> objects_;
    int object_ = 1;  // the number key that chose the object shown, 1 to kObjectCount
    Layers layers_;
    FillStyle style_ = kSeedLook.style;
    bool axes_ = true;
    glm::vec3 background_{0.93F, 0.93F, 0.91F};
    bool transparentBackground_ = false;
    UpAxis upAxis_ = UpAxis::PlusY;
    bool animating_ = false;
    bool help_ = false;
    NormalsView normals_ = NormalsView::Off;
    bool pickBuffer_ = false;
    bool userShader_ = true;  // Frame::userShader
    bool frames_ = false;
    bool arrayMode_ = false;
    int arraySize_ = 3;
    bool lightOn_[2] = {kSeedLook.lights[0], kSeedLook.lights[1]};
    // Whether object 6 has a look of its own (useOpenedModelLook), and the look of the side not
    // shown: object 6's own while a built-in object is shown, the built-in objects' while 6 is.
    bool openedModelLook_ = false;
    Look setAsideLook_ = kSeedLook;
    int material_ = 0;
    // The angles the current object was framed from, and whether the camera is still as framed.
    double homeYaw_ = 35.0;
    double homePitch_ = 25.0;
    bool atHome_ = true;
    double clock_ = 0.0;
    double lightAngle_ = 0.0;
    Camera camera_;
    std::optional<Selection> selection_;
    std::optional<InspectedPixel> inspected_;
    // The picture the inspection described: the frame, the view's size and the texture.
    Frame inspectedFrame_;
    int inspectedWidth_ = 0;
    int inspectedHeight_ = 0;
    std::uint64_t inspectedTexture_ = 0;
    std::uint64_t textureVersion_ = 0;
    int viewportWidth_ = 800;
    int viewportHeight_ = 600;
};

}  // namespace igstudio
