#include "scene/status_text.hpp"

#include <iomanip>
#include <sstream>

#include "scene/crane/crane.hpp"
#include "scene/key_table.hpp"

namespace igstudio {

std::string fillStyleName(FillStyle style) {
    switch (style) {
        case FillStyle::Solid:
            return "solid";
        case FillStyle::Chess:
            return "chess";
        case FillStyle::FlatLit:
            return "flat lit";
        case FillStyle::GouraudLit:
            return "Gouraud lit";
        case FillStyle::TextureUnlit:
            return "texture unlit";
        case FillStyle::TextureFlatLit:
            return "texture flat lit";
        case FillStyle::TextureGouraudLit:
            return "texture Gouraud lit";
        case FillStyle::PhongLit:
            return "Phong lit";
    }
    return "?";
}

std::string dofText(const Dof& dof) {
    const bool degrees = dof.kind() == DofKind::rotation;
    std::ostringstream text;
    text << std::fixed << std::setprecision(degrees ? 0 : 2) << dof.name() << " " << dof.value()
         << (degrees ? "\u00b0" : "") << " (" << dof.speed() << (degrees ? "\u00b0" : "") << "/s)";
    return text.str();
}

std::string seedLookKeys(const Viewer& viewer) {
    std::string keys;
    const auto add = [&keys](const char* key) {
        if (!keys.empty()) {
            keys += ' ';
        }
        keys += key;
    };
    if (viewer.fillStyle() != kSeedLook.style) {
        add("F1");
    }
    if (viewer.lightEnabled(0) != kSeedLook.lights[0]) {
        add("j");
    }
    if (viewer.lightEnabled(1) != kSeedLook.lights[1]) {
        add("k");
    }
    return keys;
}

std::string statusText(const Viewer& viewer) {
    std::ostringstream text;
    text << viewer.object() << " " << viewer.objectName() << " (" << viewer.currentVertexCount()
         << " vertices, " << viewer.currentTriangleCount() << " triangles)";
    if (viewer.arrayMode()) {
        text << " x " << viewer.arraySize() << "x" << viewer.arraySize();
    }
    const Layers& layers = viewer.layers();
    text << " | layers " << (layers.points ? "p" : "-") << (layers.lines ? "l" : "-")
         << (layers.fill ? "f" : "-") << " | " << fillStyleName(viewer.fillStyle());
    if (isTextured(viewer.fillStyle()) && !viewer.currentObjectHasTexcoords()) {
        text << " (no texture coordinates: lit with the material)";
    }
    // Every style but chess shows them: unlit as they are, lit as the diffuse colour.
    if (viewer.currentObjectHasColours() && viewer.fillStyle() != FillStyle::Chess) {
        text << ", vertex colours";
    }
    text << " | lights " << (viewer.lightEnabled(0) ? "0" : "-")
         << (viewer.lightEnabled(1) ? "1" : "-") << " | material "
         << materials()[static_cast<std::size_t>(viewer.materialIndex())].name;
    // A model opened from a file has a look of its own; the way back to the seed's is a key or two.
    if (const std::string keys = seedLookKeys(viewer); viewer.showsOpenedModel() && !keys.empty()) {
        text << " | " << keys << ": the seed's look";
    }
    text << " | "
         << (viewer.camera().projection() == Projection::Perspective ? "perspective" : "parallel");
    if (viewer.normalsView() != NormalsView::Off) {
        const bool faces = viewer.normalsView() == NormalsView::Face;
        text << " | " << (faces ? "face" : "vertex") << " normals";
        // A big mesh shows a uniform subset, and the student must know it is one.
        if (const std::size_t stride = viewer.normalLineStride(); stride > 1) {
            text << " (one " << (faces ? "triangle" : "vertex") << " in " << stride << " shown)";
        }
    }
    if (viewer.pickBufferVisible()) {
        text << " | pick buffer";
    }
    if (viewer.framesVisible()) {
        text << " | frames";
    }
    text << " | animation " << (viewer.animating() ? "on" : "off");
    text << " |";
    for (const Dof& dof : viewer.crane().dofs()) {
        text << " " << dofText(dof);
    }
    if (const auto& selection = viewer.selection()) {
        text << " | selected object " << selection->object << " triangle " << selection->triangle;
    }
    // A build that ends within half a second is not worth a word.
    if (const double seconds = viewer.standInBuildSeconds(); seconds > kStandInNoticeSeconds) {
        text << " | building stand-in... " << std::fixed << std::setprecision(1) << seconds << " s";
    }
    return text.str();
}

std::string helpText() {
    std::ostringstream text;
    std::string_view group;
    for (const KeyBinding& binding : keyTable()) {
        if (binding.group != group) {
            group = binding.group;
            text << (text.tellp() > 0 ? "\n" : "") << group << "\n";
        }
        text << "  " << binding.key
             << std::string(binding.key.size() < 8 ? 8 - binding.key.size() : 1, ' ')
             << binding.help << "\n";
    }
    text << "\n  drag    turn the camera\n  Shift+drag, middle drag  pan\n  wheel   closer / "
            "farther\n  right click  pick a triangle\n  Ctrl+right click  inspect the pixel "
            "(the lighting equation)\n  F1 k    back to the seed's look (solid, both lights)\n";
    return text.str();
}

}  // namespace igstudio
