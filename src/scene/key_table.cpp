#include "scene/key_table.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace igstudio {

namespace {

constexpr std::string_view kP1 = "P1 objects and draw modes";
constexpr std::string_view kP2 = "P2 PLY models and solids of revolution";
constexpr std::string_view kP3 = "P3 hierarchical model";
constexpr std::string_view kP4 = "P4 lighting and textures";
constexpr std::string_view kP5 = "P5 camera and picking";
constexpr std::string_view kViewer = "viewer";

constexpr std::array kBindings = {
    KeyBinding{"p", Action::TogglePoints, "points layer on/off", kP1},
    KeyBinding{"l", Action::ToggleLines, "lines (edges) layer on/off", kP1},
    KeyBinding{"f", Action::ToggleFill, "fill layer on/off", kP1},
    KeyBinding{"1", Action::ShowTetrahedron, "tetrahedron", kP1},
    KeyBinding{"2", Action::ShowCube, "cube", kP1},
    KeyBinding{"F1", Action::FillSolid, "fill style: solid", kP1},
    KeyBinding{"F2", Action::FillChess, "fill style: chess", kP1},
    KeyBinding{"Left", Action::OrbitLeft, "turn the camera left", kP1},
    KeyBinding{"Right", Action::OrbitRight, "turn the camera right", kP1},
    KeyBinding{"Up", Action::OrbitUp, "turn the camera up", kP1},
    KeyBinding{"Down", Action::OrbitDown, "turn the camera down", kP1},
    KeyBinding{"PgUp", Action::MoveCloser, "move the camera closer", kP1},
    KeyBinding{"PgDown", Action::MoveFarther, "move the camera farther", kP1},
    KeyBinding{"3", Action::ShowCone, "cone", kP2},
    KeyBinding{"4", Action::ShowCylinder, "cylinder", kP2},
    KeyBinding{"5", Action::ShowSphere, "sphere", kP2},
    KeyBinding{"6", Action::ShowLoadedModel, "loaded PLY model or revolved profile", kP2},
    KeyBinding{"o", Action::RevolveProfile, "revolve a profile opened as a model (--revolve)", kP2},
    KeyBinding{"7", Action::ShowHierarchicalModel, "hierarchical model (crane)", kP3},
    KeyBinding{"a", Action::ToggleAnimation, "animation on/off", kP3},
    KeyBinding{"q", Action::Dof1Up, "first degree of freedom up", kP3},
    KeyBinding{"w", Action::Dof1Down, "first degree of freedom down", kP3},
    KeyBinding{"s", Action::Dof2Up, "second degree of freedom up", kP3},
    KeyBinding{"d", Action::Dof2Down, "second degree of freedom down", kP3},
    KeyBinding{"z", Action::Dof3Up, "third degree of freedom up", kP3},
    KeyBinding{"x", Action::Dof3Down, "third degree of freedom down", kP3},
    KeyBinding{"e", Action::Dof1Faster, "first degree of freedom faster", kP3},
    KeyBinding{"r", Action::Dof1Slower, "first degree of freedom slower", kP3},
    KeyBinding{"t", Action::Dof2Faster, "second degree of freedom faster", kP3},
    KeyBinding{"y", Action::Dof2Slower, "second degree of freedom slower", kP3},
    KeyBinding{"u", Action::Dof3Faster, "third degree of freedom faster", kP3},
    KeyBinding{"i", Action::Dof3Slower, "third degree of freedom slower", kP3},
    KeyBinding{"g", Action::ToggleFrames, "frames view: axes at every transform node on/off", kP3},
    KeyBinding{"8", Action::ShowChessBoard, "chess board", kP4},
    KeyBinding{"F3", Action::FillFlatLit, "fill style: flat shading, lit", kP4},
    KeyBinding{"F4", Action::FillGouraudLit, "fill style: Gouraud shading, lit", kP4},
    KeyBinding{"F5", Action::TextureUnlit, "textured, unlit", kP4},
    KeyBinding{"F6", Action::TextureFlatLit, "textured, flat shading, lit", kP4},
    KeyBinding{"F7", Action::TextureGouraudLit, "textured, Gouraud shading, lit", kP4},
    KeyBinding{"j", Action::ToggleLight0, "light 0 (white, at infinity) on/off", kP4},
    KeyBinding{"k", Action::ToggleLight1, "light 1 (magenta, orbiting) on/off", kP4},
    KeyBinding{"m", Action::NextMaterial, "next material", kP4},
    KeyBinding{"n", Action::CycleNormals, "normals view: off, face, vertex normals", kP4},
    KeyBinding{"c", Action::PerspectiveProjection, "perspective projection", kP5},
    KeyBinding{"v", Action::ParallelProjection, "parallel (orthographic) projection", kP5},
    KeyBinding{"9", Action::ToggleArray, "n x n array of the current object on/off", kP5},
    KeyBinding{"+", Action::GrowArray, "array: one more row and column (up to 10)", kP5},
    KeyBinding{"-", Action::ShrinkArray, "array: one row and column fewer (down to 1)", kP5},
    KeyBinding{"b", Action::TogglePickBuffer, "pick buffer view: the ID pass as colours on/off",
               kP5},
    KeyBinding{"F8", Action::FillPhongLit, "fill style: per-pixel (Phong) lighting", kViewer},
    KeyBinding{"F9", Action::ToggleUserShader, "your shader (--shader) or the built-in lighting",
               kViewer},
    KeyBinding{"Home", Action::ResetView, "reset the view (as the object was shown)", kViewer},
    KeyBinding{"h", Action::ToggleHelp, "help overlay on/off", kViewer},
    KeyBinding{"F12", Action::SaveScreenshot, "save a screenshot (PNG)", kViewer},
    KeyBinding{"Ctrl+O", Action::OpenModel, "open a PLY model", kViewer},
    KeyBinding{"Escape", Action::HideInspection,
               "hide the inspect-a-pixel box (Ctrl + right click)", kViewer},
};

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

}  // namespace

std::span<const KeyBinding> keyTable() {
    return kBindings;
}

const KeyBinding* findKeyBinding(std::string_view keyName) {
    for (const KeyBinding& binding : kBindings) {
        if (equalsIgnoringCase(binding.key, keyName)) {
            return &binding;
        }
    }
    return nullptr;
}

std::optional<std::string> canonicalKeyName(std::string_view keyName) {
    if (const KeyBinding* binding = findKeyBinding(keyName)) {
        return std::string(binding->key);
    }
    return std::nullopt;
}

}  // namespace igstudio
