#pragma once

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "scene/draw_item.hpp"
#include "scene/lighting.hpp"

namespace igstudio {

enum class FillStyle {
    Solid,
    Chess,
    FlatLit,
    GouraudLit,
    TextureUnlit,
    TextureFlatLit,
    TextureGouraudLit,
    PhongLit,
};

[[nodiscard]] constexpr bool isTextured(FillStyle style) {
    return style == FillStyle::TextureUnlit || style == FillStyle::TextureFlatLit ||
           style == FillStyle::TextureGouraudLit;
}

// Whether `style` lights the surface (with the seed's model).
[[nodiscard]] constexpr bool isLit(FillStyle style) {
    return style == FillStyle::FlatLit || style == FillStyle::GouraudLit ||
           style == FillStyle::TextureFlatLit || style == FillStyle::TextureGouraudLit ||
           style == FillStyle::PhongLit;
}

struct Layers {
    bool points = false;
    bool lines = false;
    bool fill = true;
};

// A picked triangle: the object's index in the n x n array (0 for a single object) and the
// triangle's index in that object's flattened triangle numbering.
struct Selection {
    std::uint32_t object = 0;
    std::uint32_t triangle = 0;
    friend bool operator==(const Selection&, const Selection&) = default;
};

// Everything the renderer needs to draw one frame; the scene builds it, the renderer only reads.
struct Frame {
    glm::mat4 view{1.0F};
    glm::mat4 projection{1.0F};
    glm::vec3 eye{0.0F};
    glm::vec3 background{0.93F, 0.93F, 0.91F};
    // Cleared to alpha 0 instead of `background`, for images with a transparent background.
    bool transparentBackground = false;
    bool axes = true;
    float axesLength = 1.0F;
    Layers layers;
    FillStyle style = FillStyle::Solid;
    std::array<Light, 2> lights;
    Material material{};
    std::vector<DrawItem> items;
    std::optional<Selection> selection;
    // The view is moving and its full frame is slow: items are drawn from their stand-ins.
    bool moving = false;
    // The help overlay is drawn over the view (the renderer is given its image separately).
    bool helpOverlay = false;
};

}  // namespace igstudio
