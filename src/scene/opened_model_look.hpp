#pragma once

#include <array>

#include "scene/frame.hpp"

namespace igstudio {

// What the style and light keys set: the fill style and which of the two lights are on.
struct Look {
    FillStyle style = FillStyle::Solid;
    std::array<bool, 2> lights{true, true};
    friend bool operator==(const Look&, const Look&) = default;
};

// The seed's look (P1's solid fill, P4's two lights): the viewer starts in it, and the built-in
// objects 1-8 share it.
inline constexpr Look kSeedLook{FillStyle::Solid, {true, true}};

// The state a model opened from a file starts in: the command line's --model, --ply, --profile
// or FILE, File > Open, File > Open profile and a drop. It is shown as object 6, lit and smooth,
// in light 0's white light alone, so that its own colours read true (light 1 is magenta).
// Gouraud rather than per-pixel, because Gouraud has a textured twin (F7): a model that brings
// its texture opens in the same shading as one that does not. The window, `render`, `record`
// and `export` all read this one table (Viewer::useOpenedModelLook).
struct OpenedModelLook {
    FillStyle style;          // a model without a texture
    FillStyle texturedStyle;  // a model with texture coordinates and a texture image
    std::array<bool, 2> lights;
};
inline constexpr OpenedModelLook kOpenedModelLook{
    FillStyle::GouraudLit, FillStyle::TextureGouraudLit, {true, false}};

// The look kOpenedModelLook gives a model with or without a texture to show.
[[nodiscard]] constexpr Look openedModelLook(bool textured) {
    return {textured ? kOpenedModelLook.texturedStyle : kOpenedModelLook.style,
            kOpenedModelLook.lights};
}

}  // namespace igstudio
