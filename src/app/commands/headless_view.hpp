#pragma once

#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands/state_options.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "scene/pixel_inspection.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// The viewer drawn off-screen as `render` and `record` draw it: the state the options
// describe, their --keys replayed (picks printed on stdout), frames drawn into an off-screen
// target of the options' size and read back. Throws LoadError for unusable files.
class HeadlessView {
  public:
    explicit HeadlessView(const StateOptions& options);

    [[nodiscard]] Viewer& viewer() { return *viewer_; }
    // Starts the viewer again in the state `state` describes (its model or profile, --up,
    // --keys...) on the same context, target and shaders: compare's battery draws every state
    // with the shader built once. The size, the API, the texture and the shaders stay the
    // constructor's.
    void showState(const StateOptions& state);
    // Draws `frame` (built from the viewer) with the help overlay and the inspect-a-pixel box
    // when they are on, anti-aliased unless it is a coarse frame.
    void draw(const Frame& frame);
    // The reference's lighting equation at pixel (x, y) of `frame` (origin top-left), as
    // `inspect:X,Y` gives it; none off the model.
    [[nodiscard]] std::optional<Inspection> inspect(const Frame& frame, int x, int y);
    // The user's shader's colour at pixel (x, y) of `frame`, drawn without anti-aliasing, so
    // at the pixel's centre where inspect() works the reference out; none where the frame does
    // not draw the user's shader.
    [[nodiscard]] std::optional<glm::vec3> userPixel(const Frame& frame, int x, int y);
    // The last frame drawn, rows top-down; straight (not premultiplied) alpha when the
    // background is transparent.
    [[nodiscard]] RgbaImage read() const;
    // Prints the GL errors the renderer met on stderr, one `igstudio:` line each.
    void reportGlErrors();
    // The options' shader files read and built again (render --watch). Throws LoadError or
    // UserShaderError, and the shader before stays. Returns UserPrograms::note().
    std::string reloadShader();
    // The last reloadShader()'s note: empty, or why some style does not draw the user's shader
    // as asked (F4 and F7 run it per pixel where it cannot run per vertex).
    [[nodiscard]] const std::string& userShaderNote() const { return shaderNote_; }
    // The options' model file loaded again as object 6, keeping the camera and the rest of
    // the state (render --watch). Throws LoadError, and the model before stays.
    void reloadModel();

  private:
    // Sets the viewer up as `state` says, `model` being its model file already loaded.
    void applyState(const StateOptions& state, std::optional<LoadedModel> model);
    void replay(const std::vector<InputEvent>& events);

    StateOptions options_;
    std::unique_ptr<Viewer> viewer_ = std::make_unique<Viewer>();
    // The model file read on a worker thread while the context below starts (the context and
    // the shaders take about as long as a 4M-triangle read and its normals).
    std::future<LoadedModel> model_;
    HeadlessContext context_;  // before the renderer and the target, which need it current
    Renderer renderer_;
    Framebuffer target_;
    bool overlayShown_ = false;
    std::optional<InspectedPixel> boxShown_;        // the inspection the renderer's box shows
    std::optional<ModelTextures> pendingTextures_;  // the model's, until a frame shows them
    std::string shaderNote_;
};

// Divides colour by alpha where alpha is partial: the renderer's transparent clear leaves
// anti-aliased edges premultiplied, which image files would show darkened.
void unpremultiplyAlpha(RgbaImage& image);

}  // namespace igstudio
