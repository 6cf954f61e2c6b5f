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

// The style a mesh is drawn in: the textured styles light a mesh without texture coordinates
// with the material instead (Gouraud for the unlit texture).
[[nodiscard]] constexpr FillStyle drawnStyle(FillStyle style, bool hasTexcoords) {
    if (hasTexcoords) {
        return style;
    }
    switch (style) {
        case FillStyle::TextureUnlit:
        case FillStyle::TextureGouraudLit:
            return FillStyle::GouraudLit;
        case FillStyle::TextureFlatLit:
            return FillStyle::FlatLit;
        default:
            return style;
    }
}

// The two colours of the chess style, by chessColouring's class (core/topology.hpp).
[[nodiscard]] inline std::array<glm::vec3, 2> chessColours() {
    return {glm::vec3(0.12F, 0.12F, 0.14F), glm::vec3(0.94F, 0.80F, 0.38F)};
}

struct Layers {
    bool points = false;
    bool lines = false;
    bool fill = true;
    friend bool operator==(const Layers&, const Layers&) = default;
};

// A picked triangle: the object's index in the n x n array (0 for a single object) and the
// triangle's index in that object's flattened triangle numbering.
struct Selection {
    std::uint32_t object = 0;
    std::uint32_t triangle = 0;
    friend bool operator==(const Selection&, const Selection&) = default;
};

// The normals view (key n): off, one line per triangle, one per vertex.
enum class NormalsView { Off, Face, Vertex };

// Small axes at the origin of one node of the model graph (the frames view, key g), along its
// frame's axes. A node driven by a degree of freedom is drawn in that degree's colour, longer
// and thicker; the others in red, green and blue.
struct NodeAxes {
    glm::mat4 world{1.0F};
    std::optional<glm::vec3> dofColour;
    friend bool operator==(const NodeAxes&, const NodeAxes&) = default;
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
    NormalsView normals = NormalsView::Off;
    float normalLength = 0.1F;  // world units, the same for every part
    // The pick buffer view (key b): the ID pass as colours, and nothing else (see
    // scene/pick_colour.hpp for the colours and docs/seeing-how-it-works.md for the ids).
    bool pickBuffer = false;
    std::vector<NodeAxes> nodeAxes;  // the frames view; empty when off
    float nodeAxesLength = 0.1F;     // world units, of an undriven node's axes
    // A coarse frame, drawn while the view moves and its full frame is slow: items are drawn
    // from their stand-ins, without anti-aliasing.
    bool coarse = false;
    // The help overlay is drawn over the view (the renderer is given its image separately).
    bool helpOverlay = false;
    // So is the inspect-a-pixel box (Viewer::inspectedPixel), where the renderer was given it.
    bool inspectionBox = false;
    // The lit styles drawn with the user's shader where the renderer has one (--shader); off:
    // with the built-in reference, to compare (key F9).
    bool userShader = true;
    float time = 0.0F;  // seconds on the viewer's clock, for the user's shader
    friend bool operator==(const Frame&, const Frame&) = default;
};

// Whether two frames draw the same picture under the overlays: every field but the help
// overlay and the inspect-a-pixel box drawn over it, and the stand-ins of a still frame (which
// draws its full meshes whether a stand-in is ready or not).
[[nodiscard]] bool samePicture(const Frame& a, const Frame& b);

}  // namespace igstudio
