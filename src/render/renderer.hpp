#pragma once

#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/gpu_mesh.hpp"
#include "render/image.hpp"
#include "render/user_shader.hpp"
#include "scene/frame.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// Draws Frames with OpenGL 3.3 core. Needs a current context for its whole life (construction,
// every call, destruction). Meshes are uploaded the first time a frame shows them and kept while
// their Mesh lives; the texture is uploaded once per setTexture.
class Renderer {
  public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws into `framebuffer` (0 or a widget's default framebuffer object), width x height.
    // Anti-aliased (on by default): drawn with 4 samples per pixel into the renderer's own
    // multisampled target and resolved into `framebuffer`, which can be single-sampled.
    void render(const Frame& frame, int width, int height, unsigned framebuffer);
    // Fills `framebuffer` with `colour` and nothing else: a placeholder until the next frame.
    static void clear(const glm::vec3& colour, int width, int height, unsigned framebuffer);
    void setAntialiasing(bool on);

    // The user's shader for the lit styles of frames whose userShader is on. Replaces the one
    // before only when it builds: otherwise throws UserShaderError, and the one before stays.
    // Returns UserPrograms::note(): empty, or why some style does not draw it as asked.
    std::string setUserShader(const UserShaderSource& source);
    void clearUserShader();
    [[nodiscard]] bool hasUserShader() const;
    [[nodiscard]] bool antialiasing() const;

    // The pick pass: the draw item and triangle visible at pixel (x, y), origin top-left, of a
    // width x height view of `frame`; none over the background. Leaves `restoreFramebuffer` bound.
    [[nodiscard]] std::optional<PickHit> pick(const Frame& frame, int width, int height, int x,
                                              int y, unsigned restoreFramebuffer);

    // The colour the user's shader draws at pixel (x, y), origin top-left, of a width x height
    // view of `frame`, 0..1: drawn without anti-aliasing, so it is the shader's value at the
    // pixel's centre, where inspectPixel works the reference out. Only that pixel is drawn.
    // None where `frame` does not draw the user's shader (none set, frame.userShader off, a
    // style not lit, the pick buffer view) or outside the view. Leaves `restoreFramebuffer`
    // bound.
    [[nodiscard]] std::optional<glm::vec3> userShaderPixel(const Frame& frame, int width,
                                                           int height, int x, int y,
                                                           unsigned restoreFramebuffer);

    // The texture of the textured styles, sampled as `sampler` says.
    void setTexture(const RgbaImage& image, const TextureSampler& sampler = {});
    // The textures that meshes' material ranges name (Mesh::materialRanges), uploaded once.
    // The textured styles draw each range with its own, one draw per range; a range without
    // texture, or whose image is none, in white, so that its colours alone show. Empty (the
    // default): every mesh is drawn with setTexture's.
    void setMaterialTextures(const std::vector<std::optional<SampledImage>>& textures);
    // A loaded model's textures: the first one (when it could be read) becomes the texture,
    // as setTexture, and all of them the material textures.
    void setModelTextures(const std::vector<std::optional<SampledImage>>& textures);
    // The image drawn over frames whose helpOverlay is on (top-left aligned, alpha-blended,
    // one image pixel per framebuffer pixel). Uploaded once per call.
    void setOverlay(const RgbaImage& image);
    [[nodiscard]] bool hasOverlay() const;
    // The inspect-a-pixel box drawn over frames whose inspectionBox is on, its top-left corner
    // `left`, `top` pixels from the frame's top-left corner (over the help overlay).
    void setInspectionBox(const RgbaImage& image, int left, int top);
    // A message drawn over every frame, over the other panels, until cleared (the window's
    // panel for the user's shader that does not build), its top-left corner `left`, `top`
    // pixels from the frame's top-left corner.
    void setMessagePanel(const RgbaImage& image, int left, int top);
    void clearMessagePanel();

    // Uploads `mesh` now, ahead of the first frame that shows it, so that what starts with an
    // upload (the closedness test, on a worker thread) runs while the caller frames the view.
    void upload(const std::shared_ptr<const Mesh>& mesh);

    // What has been derived so far from a mesh the renderer holds; none for a mesh it has not
    // uploaded. Derived data arrives when first needed (see GpuMesh).
    [[nodiscard]] std::optional<GpuMeshUploads> uploadsOf(const Mesh& mesh) const;

    // GL errors seen since the last call, each naming the pass it followed.
    [[nodiscard]] std::vector<std::string> takeErrors();

  private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace igstudio
