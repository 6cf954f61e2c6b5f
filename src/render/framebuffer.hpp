#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "render/image.hpp"

namespace igstudio {

// An off-screen framebuffer: RGBA8 colour (or RG32UI ids for picking) and a 24-bit depth buffer,
// single-sampled, or with `samples` samples per pixel (a multisampled one is drawn into and then
// resolved into a single-sampled one; it cannot be read).
class Framebuffer {
  public:
    enum class Kind { Colour, PickIds };

    Framebuffer(Kind kind, int width, int height, int samples = 0);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    [[nodiscard]] unsigned id() const { return framebuffer_; }
    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }
    [[nodiscard]] int samples() const { return samples_; }

    // Multisampled: averages the samples of each pixel into `target` (same size), which is left
    // bound as the draw framebuffer.
    void resolveInto(unsigned target) const;

    // Colour kind: the whole image, rows top-down.
    [[nodiscard]] RgbaImage readColour() const;
    // Colour kind: the RGBA bytes of one pixel (origin top-left).
    [[nodiscard]] std::array<std::uint8_t, 4> readColour(int x, int y) const;
    // PickIds kind: the two ids at a pixel (origin top-left).
    void readIds(int x, int y, unsigned ids[2]) const;

  private:
    unsigned framebuffer_ = 0;
    unsigned colour_ = 0;
    unsigned depth_ = 0;
    int width_ = 0;
    int height_ = 0;
    int samples_ = 0;
};

// `target`, made anew (single-sampled, of `kind`) when the view's size changes.
Framebuffer& sizedTarget(std::unique_ptr<Framebuffer>& target, Framebuffer::Kind kind, int width,
                         int height);

}  // namespace igstudio
