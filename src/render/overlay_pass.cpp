#include "render/overlay_pass.hpp"

#include "render/gl.hpp"

namespace igstudio {

namespace {

constexpr int kOverlayUnit = 4;

}  // namespace

OverlayPass::OverlayPass() {
    // A core profile draws nothing without a bound vertex array, even with no attributes.
    glGenVertexArrays(1, &vao_);
}

OverlayPass::~OverlayPass() {
    glDeleteVertexArrays(1, &vao_);
}

void OverlayPass::setImage(const RgbaImage& image) {
    texture_.emplace(image);
    imageHeight_ = image.height;
}

void OverlayPass::setPosition(int left, int top) {
    left_ = left;
    top_ = top;
}

void OverlayPass::draw(int width, int height) {
    if (!texture_) {
        return;
    }
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    // Alpha composites "over" as the colour does: an opaque frame stays opaque (a compositor
    // never shows the desktop through), and over a transparent background the panel keeps its
    // own opacity, its colour premultiplied like the frame's anti-aliased edges.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    program_.use();
    program_.set("uOverlay", kOverlayUnit);
    program_.set("uBottom", height - top_ - imageHeight_);
    program_.set("uLeft", left_);
    texture_->bind(kOverlayUnit);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

}  // namespace igstudio
