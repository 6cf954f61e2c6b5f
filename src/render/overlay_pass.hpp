#pragma once

#include <optional>

#include "render/image.hpp"
#include "render/shader_program.hpp"
#include "render/texture.hpp"

namespace igstudio {

// Draws a 2D image (the help overlay) over the finished frame, one image pixel per framebuffer
// pixel from the top-left corner, alpha-blended. Needs a current context for its whole life.
class OverlayPass {
  public:
    OverlayPass();
    ~OverlayPass();
    OverlayPass(const OverlayPass&) = delete;
    OverlayPass& operator=(const OverlayPass&) = delete;

    void setImage(const RgbaImage& image);
    [[nodiscard]] bool hasImage() const { return texture_.has_value(); }
    // Draws over what is bound; `height` is the framebuffer's, to put the image at the top.
    void draw(int width, int height);

  private:
    ShaderProgram program_{"overlay.vert", "overlay.frag", {}};
    std::optional<Texture> texture_;
    int imageHeight_ = 0;
    unsigned vao_ = 0;
};

}  // namespace igstudio
