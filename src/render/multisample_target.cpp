#include "render/multisample_target.hpp"

#include <algorithm>

#include "render/gl.hpp"

namespace igstudio {

namespace {

// llvmpipe offers 4 samples at most besides 8 and 16, and 4 is what a QOpenGLWidget asks for
// by convention.
constexpr int kSamples = 4;

}  // namespace

unsigned MultisampleTarget::forSize(int width, int height) {
    if (!target_ || target_->width() != width || target_->height() != height) {
        GLint maxSamples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        const int samples = std::min(kSamples, static_cast<int>(maxSamples));
        target_.reset();
        if (samples < 2) {
            return 0;
        }
        target_ = std::make_unique<Framebuffer>(Framebuffer::Kind::Colour, width, height, samples);
    }
    return target_->id();
}

void MultisampleTarget::resolveInto(unsigned framebuffer) const {
    target_->resolveInto(framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

}  // namespace igstudio
