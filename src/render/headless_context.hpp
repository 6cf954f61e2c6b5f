#pragma once

#include <string>

#include "render/gl_api.hpp"

namespace igstudio {

// An OpenGL 3.3 core or OpenGL ES 3.0 context with no window and no display server: Mesa's
// surfaceless EGL platform. Current on the calling thread from construction to destruction; frames
// are drawn into a Framebuffer.
class HeadlessContext {
  public:
    // Throws std::runtime_error with a readable reason.
    explicit HeadlessContext(GlApi api = GlApi::DesktopCore33);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    [[nodiscard]] std::string description() const;  // GL version and renderer

  private:
    void* display_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace igstudio
