#pragma once

#include <memory>

#include "render/framebuffer.hpp"

namespace igstudio {

// The resolve: anti-aliased frames are drawn into this multisampled target (4 samples per pixel,
// fewer where the driver offers fewer) and then averaged into the caller's framebuffer, so the
// window and the off-screen commands anti-alias alike whatever their own framebuffer is.
class MultisampleTarget {
  public:
    // The target for a width x height frame, made anew when the size changes; 0 where the
    // driver has no MSAA.
    unsigned forSize(int width, int height);
    // Averages the samples into `framebuffer`, left bound.
    void resolveInto(unsigned framebuffer) const;

  private:
    std::unique_ptr<Framebuffer> target_;
};

}  // namespace igstudio
