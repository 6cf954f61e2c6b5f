#pragma once

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/shader_program.hpp"
#include "scene/draw_item.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The user's GLSL 330 core code for the lit styles: a fragment file and, optionally, a vertex
// file, each with the name the user gave it (for messages) and its text.
struct UserShaderSource {
    std::string fragmentFile;
    std::string fragment;
    std::optional<std::string> vertexFile;
    std::string vertex;
};

// A user shader that does not compile or link. The message names the user's files and lines
// (not counting the header igstudio puts before them), one `FILE:LINE:COLUMN: ...` line each.
class UserShaderError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The header igstudio puts before the user's code (src/render/shaders/user_header.glsl), and
// what a vertex shader gets besides (user_vertex_header.glsl).
[[nodiscard]] std::string_view userShaderHeader();
[[nodiscard]] std::string_view userVertexShaderHeader();

// What `igstudio shader-template` prints: both headers as comments, then a fragment main that
// compiles as it is, so that the output is a shader to start from.
[[nodiscard]] std::string userShaderTemplate();

// The driver's log with the user's file names and lines, `FILE.frag:12:5: error: ...`.
[[nodiscard]] std::string userShaderLog(const std::string& log, const UserShaderSource& source);

// The user's programs for the lit styles, all built at construction (throws UserShaderError):
// - flat (F3, F6): every input is the triangle's, as the built-in flat styles take them (its
//   provoking vertex, its face normal);
// - Phong (F8): the inputs interpolated, the user's code per pixel;
// - Gouraud (F4, F7): the user's fragment code runs per vertex, on both sides, and its colours
//   are interpolated (then the texture modulates them), as the built-in Gouraud styles do;
//   per pixel where the code uses what only a fragment shader has (see note()).
// Needs a current context for its whole life.
class UserPrograms {
  public:
    explicit UserPrograms(const UserShaderSource& source);

    // Why the shader is not drawn as asked everywhere, for the user to read; empty when it is.
    [[nodiscard]] const std::string& note() const { return note_; }

    // The program for `drawn` (a lit style, see isLit), after drawnStyle.
    [[nodiscard]] ShaderProgram& forStyle(FillStyle drawn);

    // What every item of `frame` shares, in eye space: the lights, the material's Ka, Ks and
    // n, the time, the frame's size, the texture unit. Leaves `program` in use.
    static void setFrameUniforms(ShaderProgram& program, const Frame& frame, int width, int height);
    // What is the item's own: its matrices, and Kd (`textured`: white, as GL_MODULATE).
    static void setItemUniforms(ShaderProgram& program, const Frame& frame, const DrawItem& item,
                                bool textured);

  private:
    enum Variant { kFlat, kGouraud, kPhong, kVariantCount };
    // The Gouraud variant is the Phong one where the user's code cannot run per vertex.
    std::array<std::shared_ptr<ShaderProgram>, kVariantCount> programs_;
    std::string note_;
};

}  // namespace igstudio
