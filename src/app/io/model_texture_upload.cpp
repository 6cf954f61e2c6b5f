#include "app/io/model_texture_upload.hpp"

#include <vector>

#include "app/io/image_io.hpp"
#include "render/renderer.hpp"

namespace igstudio {

void uploadModelTexturesWhenShown(std::optional<ModelTextures>& pending, FillStyle style,
                                  Renderer& renderer, int maxTextureSide, int budgetSide,
                                  const std::function<void(const std::string&)>& warn) {
    if (!pending || !isTextured(style)) {
        return;
    }
    std::vector<std::string> warnings;
    renderer.setModelTextures(decodeModelTextures(pending->textures, pending->file, maxTextureSide,
                                                  budgetSide, warnings));
    pending.reset();
    for (const std::string& warning : warnings) {
        warn(warning);
    }
}

}  // namespace igstudio
