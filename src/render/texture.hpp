#pragma once

#include "core/texture_sampler.hpp"
#include "render/image.hpp"

namespace igstudio {

// A 2D texture, uploaded once, sampled as `sampler` says (mipmaps only where it uses them).
// Image rows come top-down; they are flipped on upload so that v = 0 is the image's bottom row,
// as OpenGL and modelling tools expect. Images larger than GL_MAX_TEXTURE_SIZE are scaled down
// first.
class Texture {
  public:
    explicit Texture(const RgbaImage& image, const TextureSampler& sampler = {});
    ~Texture();
    Texture(Texture&& other) noexcept;
    Texture& operator=(Texture&& other) noexcept;
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;

    void bind(int unit) const;

  private:
    unsigned texture_ = 0;
};

// GL_MAX_TEXTURE_SIZE of the current context; 16384 (what OpenGL 4.1 and later guarantee)
// when there is none yet.
[[nodiscard]] int maxTextureSize();

// The texture shown until the user gives one: an 8 x 8 checker of two warm greys.
[[nodiscard]] RgbaImage checkerImage(int size = 256, int squares = 8);

// `image` scaled (box filter) so neither side exceeds `maxSide`.
[[nodiscard]] RgbaImage fitImage(const RgbaImage& image, int maxSide);

}  // namespace igstudio
