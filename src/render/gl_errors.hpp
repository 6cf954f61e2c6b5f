#pragma once

#include <string>
#include <vector>

namespace igstudio {

// The renderer's passes, as GL errors name them.
enum class RenderPass {
    Setup,
    Fill,
    Lines,
    Points,
    Axes,
    Pick,
    HelpOverlay,
    InspectionBox,
    MessagePanel,
    UserPixel,
    Resolve,
    Normals,
    NodeFrames,
    PickBuffer
};

// The GL errors met so far, each with the pass it followed: read after each pass, handed to the
// caller by Renderer::takeErrors.
class GlErrors {
  public:
    // Takes every error GL holds, naming `pass`.
    void check(RenderPass pass);
    [[nodiscard]] std::vector<std::string> take();

  private:
    std::vector<std::string> errors_;
};

}  // namespace igstudio
