#pragma once

#include "render/image.hpp"

namespace igstudio {

// An off-screen framebuffer: RGBA8 colour (or RG32UI ids for picking) and a 24-bit depth buffer.
class Framebuffer {
  public:
    enum class Kind { Colour, PickIds };

    Framebuffer(Kind kind, int width, int height);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    [[nodiscard]] unsigned id() const { return framebuffer_; }
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }

    // Colour kind: the whole image, rows top-down.
    [[nodiscard]] RgbaImage readColour() const;
    // PickIds kind: the two ids at a pixel (origin top-left).
    void readIds(int x, int y, unsigned ids[2]) const;

  private:
    unsigned framebuffer_ = 0;
    unsigned colour_ = 0;
    unsigned depth_ = 0;
    int width_ = 0;
    int height_ = 0;
};

}  // namespace igstudio
