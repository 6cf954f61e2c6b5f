#include "render/render_sync.hpp"

#include "render/gl.hpp"

namespace igstudio {

void waitForGpu() {
    glFinish();
}

}  // namespace igstudio
