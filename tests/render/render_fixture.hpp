#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "../common/tested_gl_api.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "scene/input_event.hpp"
#include "scene/replay.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// One EGL context and renderer for a whole test suite: frames are drawn off-screen and read back.
class RenderTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        context_ = std::make_unique<HeadlessContext>(testedGlApi());
        renderer_ = std::make_unique<Renderer>();
    }
    static void TearDownTestSuite() {
        renderer_.reset();
        context_.reset();
    }
    void TearDown() override {
        for (const std::string& error : renderer_->takeErrors()) {
            ADD_FAILURE() << error;
        }
    }

    static RgbaImage draw(const Viewer& viewer) {
        Framebuffer target(Framebuffer::Kind::Colour, viewer.viewportWidth(),
                           viewer.viewportHeight());
        renderer_->render(viewer.buildFrame(), viewer.viewportWidth(), viewer.viewportHeight(),
                          target.id());
        return target.readColour();
    }

    // Replays `keys` (the --keys syntax) on `viewer`, picks included; returns the pick lines.
    static std::string replay(Viewer& viewer, const std::string& keys) {
        Framebuffer target(Framebuffer::Kind::Colour, viewer.viewportWidth(),
                           viewer.viewportHeight());
        std::ostringstream log;
        replayEvents(
            viewer, parseInputEvents(keys),
            [&](const Frame& frame, int x, int y) {
                return renderer_->pick(frame, viewer.viewportWidth(), viewer.viewportHeight(), x, y,
                                       target.id());
            },
            log);
        return log.str();
    }

    static inline std::unique_ptr<HeadlessContext> context_;
    static inline std::unique_ptr<Renderer> renderer_;
};

inline bool samePixel(const std::uint8_t* a, const std::uint8_t* b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// How many pixels of two images of the same size differ at all.
inline int differingPixels(const RgbaImage& a, const RgbaImage& b) {
    int count = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            count += samePixel(a.at(x, y), b.at(x, y)) ? 0 : 1;
        }
    }
    return count;
}

// Pixels that differ from the background colour (taken from the top-left corner).
inline int coverage(const RgbaImage& image) {
    const std::uint8_t* background = image.at(0, 0);
    int count = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            count += samePixel(image.at(x, y), background) ? 0 : 1;
        }
    }
    return count;
}

}  // namespace igstudio
