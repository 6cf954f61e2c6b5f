#include "render/framebuffer.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gl.hpp"

namespace igstudio {

Framebuffer::Framebuffer(Kind kind, int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
        throw std::runtime_error(
            "igstudio: a " + std::to_string(width) + "x" + std::to_string(height) +
            " frame is not possible here (largest side: " + std::to_string(maxSize) + ")");
    }
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glGenRenderbuffers(1, &colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples,
                                     kind == Kind::Colour ? GL_RGBA8 : GL_RG32UI, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("igstudio: off-screen framebuffer incomplete (status " +
                                 std::to_string(status) + ")");
    }
}

Framebuffer::~Framebuffer() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &colour_);
    glDeleteRenderbuffers(1, &depth_);
}

void Framebuffer::resolveInto(unsigned target) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
}

RgbaImage Framebuffer::readColour() const {
    RgbaImage image;
    image.width = width_;
    image.height = height_;
    const std::size_t row = static_cast<std::size_t>(width_) * 4U;
    std::vector<std::uint8_t> bottomUp(row * static_cast<std::size_t>(height_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    image.pixels.resize(bottomUp.size());
    for (int y = 0; y < height_; ++y) {
        std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * row,
                    bottomUp.data() + static_cast<std::size_t>(height_ - 1 - y) * row, row);
    }
    return image;
}

std::array<std::uint8_t, 4> Framebuffer::readColour(int x, int y) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::array<std::uint8_t, 4> pixel{};
    glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    return pixel;
}

void Framebuffer::readIds(int x, int y, unsigned ids[2]) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // RGBA_INTEGER: the one integer format OpenGL ES 3.0 always reads back.
    GLuint pixel[4] = {0, 0, 0, 0};
    glReadPixels(x, height_ - 1 - y, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_INT, pixel);
    ids[0] = pixel[0];
    ids[1] = pixel[1];
}

Framebuffer& sizedTarget(std::unique_ptr<Framebuffer>& target, Framebuffer::Kind kind, int width,
                         int height) {
    if (!target || target->width() != width || target->height() != height) {
        target.reset();
        target = std::make_unique<Framebuffer>(kind, width, height);
    }
    return *target;
}

}  // namespace igstudio
