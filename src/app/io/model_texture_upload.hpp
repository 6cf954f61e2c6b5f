#pragma once

#include <functional>
#include <optional>
#include <string>

#include "app/io/model_loading.hpp"
#include "scene/frame.hpp"

namespace igstudio {

class Renderer;

// The step the window and `render` share before a frame: a model's textures wait undecoded
// until a textured style first shows them, then are decoded at budgetSide (textureBudget),
// handed to `renderer` once and forgotten; each image that cannot be read is reported to
// `warn`. Nothing happens while `style` shows no texture or nothing is pending.
void uploadModelTexturesWhenShown(std::optional<ModelTextures>& pending, FillStyle style,
                                  Renderer& renderer, int maxTextureSide, int budgetSide,
                                  const std::function<void(const std::string&)>& warn);

}  // namespace igstudio
