#include "render/texture.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "render/gl.hpp"

namespace igstudio {

int maxTextureSize() {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    return maxSize > 0 ? maxSize : 16384;
}

namespace {

GLint glWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::ClampToEdge:
            return GL_CLAMP_TO_EDGE;
        case TextureWrap::MirroredRepeat:
            return GL_MIRRORED_REPEAT;
        case TextureWrap::Repeat:
            break;
    }
    return GL_REPEAT;
}

GLint glMinFilter(const TextureSampler& sampler) {
    const bool nearest = sampler.minify == TextureFilter::Nearest;
    if (!sampler.mipmaps) {
        return nearest ? GL_NEAREST : GL_LINEAR;
    }
    if (sampler.betweenMipmaps == TextureFilter::Nearest) {
        return nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_NEAREST;
    }
    return nearest ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR;
}

}  // namespace

Texture::Texture(const RgbaImage& source, const TextureSampler& sampler) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    const RgbaImage image = fitImage(source, std::max(maxSize, 1));
    const std::size_t row = static_cast<std::size_t>(image.width) * 4U;
    std::vector<std::uint8_t> bottomUp(image.pixels.size());
    for (int y = 0; y < image.height; ++y) {
        std::memcpy(bottomUp.data() + static_cast<std::size_t>(image.height - 1 - y) * row,
                    image.pixels.data() + static_cast<std::size_t>(y) * row, row);
    }
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, bottomUp.data());
    if (sampler.mipmaps) {
        glGenerateMipmap(GL_TEXTURE_2D);
    } else {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glMinFilter(sampler));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    sampler.magnify == TextureFilter::Nearest ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(sampler.wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(sampler.wrapT));
}

Texture::~Texture() {
    if (texture_ != 0) {
        glDeleteTextures(1, &texture_);
    }
}

Texture::Texture(Texture&& other) noexcept : texture_(std::exchange(other.texture_, 0)) {}

Texture& Texture::operator=(Texture&& other) noexcept {
    if (this != &other) {
        if (texture_ != 0) {
            glDeleteTextures(1, &texture_);
        }
        texture_ = std::exchange(other.texture_, 0);
    }
    return *this;
}

void Texture::bind(int unit) const {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_2D, texture_);
}

RgbaImage checkerImage(int size, int squares) {
    RgbaImage image;
    image.width = size;
    image.height = size;
    image.pixels.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4U);
    const int square = std::max(size / std::max(squares, 1), 1);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const bool light = ((x / square) + (y / square)) % 2 == 0;
            std::uint8_t* p = image.pixels.data() +
                              (static_cast<std::size_t>(y) * static_cast<std::size_t>(size) +
                               static_cast<std::size_t>(x)) *
                                  4U;
            p[0] = light ? 236 : 70;
            p[1] = light ? 226 : 62;
            p[2] = light ? 205 : 58;
            p[3] = 255;
        }
    }
    return image;
}

RgbaImage fitImage(const RgbaImage& image, int maxSide) {
    if (image.width <= maxSide && image.height <= maxSide) {
        return image;
    }
    const double scale = static_cast<double>(maxSide) / std::max(image.width, image.height);
    RgbaImage fitted;
    fitted.width = std::max(1, static_cast<int>(image.width * scale));
    fitted.height = std::max(1, static_cast<int>(image.height * scale));
    fitted.pixels.resize(static_cast<std::size_t>(fitted.width) *
                         static_cast<std::size_t>(fitted.height) * 4U);
    for (int y = 0; y < fitted.height; ++y) {
        const int y0 = y * image.height / fitted.height;
        const int y1 = std::max(y0 + 1, (y + 1) * image.height / fitted.height);
        for (int x = 0; x < fitted.width; ++x) {
            const int x0 = x * image.width / fitted.width;
            const int x1 = std::max(x0 + 1, (x + 1) * image.width / fitted.width);
            unsigned sum[4] = {0, 0, 0, 0};
            for (int sy = y0; sy < y1; ++sy) {
                for (int sx = x0; sx < x1; ++sx) {
                    const std::uint8_t* p = image.at(sx, sy);
                    for (int c = 0; c < 4; ++c) {
                        sum[c] += p[c];
                    }
                }
            }
            const auto count = static_cast<unsigned>((y1 - y0) * (x1 - x0));
            std::uint8_t* out = fitted.pixels.data() + (static_cast<std::size_t>(y) *
                                                            static_cast<std::size_t>(fitted.width) +
                                                        static_cast<std::size_t>(x)) *
                                                           4U;
            for (int c = 0; c < 4; ++c) {
                out[c] = static_cast<std::uint8_t>(sum[c] / count);
            }
        }
    }
    return fitted;
}

}  // namespace igstudio
