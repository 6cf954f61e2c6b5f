#pragma once

#include <string>

namespace igstudio {

// An OpenGL 3.3 core context with no window and no display server: Mesa's surfaceless EGL
// platform. Current on the calling thread from construction to destruction; frames are drawn
// into a Framebuffer.
class HeadlessContext {
  public:
    HeadlessContext();  // throws std::runtime_error with a readable reason
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    [[nodiscard]] std::string description() const;  // GL version and renderer

  private:
    void* display_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace igstudio
