#pragma once

#include <optional>

#include "render/image.hpp"
#include "render/shader_program.hpp"
#include "render/texture.hpp"

namespace igstudio {

// Draws a 2D image (the help overlay, the inspect-a-pixel box, a message panel) over the finished
// frame, one image pixel per framebuffer pixel, its top-left corner at a pixel (the frame's
// top-left corner unless moved), alpha-blended. Needs a current context for its whole life.
class OverlayPass {
  public:
    OverlayPass();
    ~OverlayPass();
    OverlayPass(const OverlayPass&) = delete;
    OverlayPass& operator=(const OverlayPass&) = delete;

    void setImage(const RgbaImage& image);
    // No image: draw() draws nothing.
    void clearImage() { texture_.reset(); }
    [[nodiscard]] bool hasImage() const { return texture_.has_value(); }
    // Where the image's top-left corner goes: pixels from the frame's left and top edges.
    void setPosition(int left, int top);
    // Draws over what is bound; `height` is the framebuffer's, to put the image at the top.
    void draw(int width, int height);

  private:
    ShaderProgram program_{"overlay.vert", "overlay.frag", {}};
    std::optional<Texture> texture_;
    int imageHeight_ = 0;
    int left_ = 0;
    int top_ = 0;
    unsigned vao_ = 0;
};

}  // namespace igstudio
