#include "render/user_shader.hpp"

#include <algorithm>
#include <cctype>
#include <glm/matrix.hpp>
#include <sstream>
#include <string_view>
#include <vector>

#include "render/gl_api.hpp"
#include "render/mesh_programs.hpp"
#include "render/shader_sources.hpp"

namespace igstudio {

namespace {

// The parts of a stage are numbered apart with `#line` (Mesa ignores the directive's source
// number in its log, so the line alone must tell): the fragment file from line 1, the vertex
// file from kVertexFirstLine, igstudio's own code after them from kIgstudioFirstLine. A shader
// file has at most 1 MiB, so fewer lines than the gap.
constexpr int kFragmentFirstLine = 1;
constexpr int kVertexFirstLine = 10'000'001;
constexpr int kIgstudioFirstLine = 20'000'001;

// Where a line of the log is: the user's file and line, or igstudio's code after them.
std::string placeOfLine(int line, int column, const UserShaderSource& source) {
    if (line >= kIgstudioFirstLine) {
        return source.fragmentFile + ": after its last line (is a brace or a comment left open?)";
    }
    const bool vertex = line >= kVertexFirstLine;
    const std::string& file =
        vertex && source.vertexFile ? *source.vertexFile : source.fragmentFile;
    const int first = vertex ? kVertexFirstLine : kFragmentFirstLine;
    return file + ":" + std::to_string(line - first + 1) + ":" + std::to_string(column);
}

// The user's text ready to follow the header: a `#version` line of its own (a habit, and
// harmless) is blanked, keeping the line count, since the version line must come first.
std::string userCode(const std::string& text) {
    std::string code;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        const std::size_t first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 8, "#version") == 0) {
            line.clear();
        }
        code.append(line).append("\n");
    }
    return code;
}

std::string lineDirective(int line) {
    return "#line " + std::to_string(line) + "\n";
}

// The user's code in a stage, its main renamed to `userMain`, numbered from `firstLine`.
void appendUserCode(std::string& stage, std::string_view userMain, int firstLine,
                    const std::string& code) {
    stage.append("#define main ").append(userMain).append("\n");
    stage.append(lineDirective(firstLine)).append(code);
    stage.append("#undef main\n");
}

// The start of every stage: the version, the variant's define, the header.
std::string stageStart(std::string_view define) {
    std::string text(glslPreamble(currentGlApi()));
    text.append("#define ").append(define).append("\n");
    text.append(shaderSource("user_header"));
    return text;
}

// The error lines of a driver's log: compiled per vertex, the header's inputs (written only in
// the fragment stage's main) also draw "used uninitialized" warnings, which would hide the
// reason before it.
std::string errorLinesOf(std::string_view log) {
    std::string errors;
    std::size_t from = 0;
    while (from < log.size()) {
        const std::size_t end = std::min(log.find('\n', from), log.size());
        const std::string_view line = log.substr(from, end - from);
        if (line.find(": error: ") != std::string_view::npos) {
            errors.append(line).append("\n");
        }
        from = end + 1;
    }
    return errors;
}

}  // namespace

std::string_view userShaderHeader() {
    return shaderSource("user_header");
}

std::string_view userVertexShaderHeader() {
    return shaderSource("user_vertex_header");
}

std::string userShaderTemplate() {
    std::string text =
        "// A shader for igstudio's lit styles: igstudio --shader FILE.frag, or igstudio render\n"
        "// --shader FILE.frag, or igstudio compare --shader FILE.frag. igstudio puts this header\n"
        "// before your code (shown here as comments; do not declare these names again):\n//\n";
    const auto commented = [&](std::string_view header) {
        std::istringstream lines{std::string(header)};
        std::string line;
        while (std::getline(lines, line)) {
            text.append(line.empty() ? "//" : "//   ").append(line).append("\n");
        }
    };
    commented(userShaderHeader());
    commented(userVertexShaderHeader());
    text.append(
        "\n"
        "// Your code starts here. This one shows the normal as a colour.\n"
        "void main() {\n"
        "    fragColour = vec4(normalize(normal) * 0.5 + 0.5, 1.0);\n"
        "}\n");
    return text;
}

std::string userShaderLog(const std::string& log, const UserShaderSource& source) {
    std::string out;
    std::istringstream lines(log);
    std::string line;
    while (std::getline(lines, line)) {
        // Mesa writes `SOURCE:LINE(COLUMN): message`.
        std::size_t at = 0;
        const auto number = [&](char end) -> std::optional<int> {
            std::size_t digits = at;
            while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits]))) {
                ++digits;
            }
            if (digits == at || digits >= line.size() || line[digits] != end || digits - at > 9) {
                return std::nullopt;
            }
            const int value = std::stoi(line.substr(at, digits - at));
            at = digits + 1;
            return value;
        };
        const std::optional<int> sourceNumber = number(':');
        const std::optional<int> row = sourceNumber ? number('(') : std::nullopt;
        const std::optional<int> column = row ? number(')') : std::nullopt;
        if (column && at < line.size() && line[at] == ':') {
            out.append(placeOfLine(*row, *column, source)).append(line.substr(at));
        } else {
            out.append(line);
        }
        out.append("\n");
    }
    return out;
}

UserPrograms::UserPrograms(const UserShaderSource& source) {
    const std::string fragmentCode = userCode(source.fragment);
    const std::string vertexCode =
        source.vertexFile ? userCode(source.vertex) : std::string("void main() {}\n");
    const auto build = [&](std::string_view define, bool perVertex, std::string_view styles) {
        std::string vertex = stageStart(define);
        vertex.append(shaderSource("user_vertex_header"));
        appendUserCode(vertex, "igUserVertexMain", kVertexFirstLine, vertexCode);
        std::string fragment = stageStart(define);
        appendUserCode(perVertex ? vertex : fragment, "igUserFragmentMain", kFragmentFirstLine,
                       fragmentCode);
        vertex.append(lineDirective(kIgstudioFirstLine)).append(shaderSource("user_stage.vert"));
        fragment.append(lineDirective(kIgstudioFirstLine)).append(shaderSource("user_stage.frag"));
        try {
            return std::make_shared<ShaderProgram>(std::vector<std::string_view>{vertex},
                                                   std::vector<std::string_view>{fragment});
        } catch (const ShaderBuildError& error) {
            std::string message = "shader " + source.fragmentFile;
            if (source.vertexFile) {
                message.append(" + ").append(*source.vertexFile);
            }
            message.append(error.step() == ShaderBuildError::Step::Link ? " does not link"
                                                                        : " does not compile");
            message.append(" (").append(styles).append("):\n");
            throw UserShaderError(message + userShaderLog(error.log(), source));
        }
    };
    programs_[kPhong] = build("USER_SMOOTH", false, "Phong style, F8");
    programs_[kFlat] = build("USER_FLAT", false, "flat styles, F3 and F6");
    // Code that only a fragment shader can run (gl_FragCoord, dFdx, discard) cannot run per
    // vertex: the Gouraud styles then run it per pixel, as F8 does, and say so.
    try {
        programs_[kGouraud] = build("USER_GOURAUD", true, "Gouraud styles, F4 and F7");
    } catch (const UserShaderError& error) {
        programs_[kGouraud] = programs_[kPhong];
        const std::string_view message = error.what();
        note_ = "F4 and F7 draw " + source.fragmentFile +
                " per pixel, as F8 does: Gouraud shading runs it per vertex, where it does not "
                "compile:\n" +
                errorLinesOf(message.substr(message.find('\n') + 1));
    }
}

void UserPrograms::setFrameUniforms(ShaderProgram& program, const Frame& frame, int width,
                                    int height) {
    program.use();
    program.set("igViewProjection", frame.projection * frame.view);
    program.set("textureMap", kTextureUnit);
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        const Light& light = frame.lights[i];
        glm::vec4 position = light.position;
        if (position.w == 0.0F) {
            position = glm::vec4(glm::normalize(glm::vec3(position)), 0.0F);
        }
        const std::string prefix = "light[" + std::to_string(i) + "].";
        program.set(prefix + "on", light.enabled);
        program.set(prefix + "position", frame.view * position);
        program.set(prefix + "ambient", light.ambient);
        program.set(prefix + "diffuse", light.diffuse);
        program.set(prefix + "specular", light.specular);
    }
    program.set("Ka", frame.material.ambient);
    program.set("Ks", frame.material.specular);
    program.set("shininess", frame.material.shininess);
    program.set("time", frame.time);
    program.set("frameSize", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
}

void UserPrograms::setItemUniforms(ShaderProgram& program, const Frame& frame, const DrawItem& item,
                                   bool textured) {
    const glm::mat4 modelView = frame.view * item.model;
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
    program.set("igModel", item.model);
    program.set("modelView", modelView);
    program.set("projection", frame.projection);
    program.set("normalMatrix", normalMatrix);
    program.set("igNormalMatrix", normalMatrix);
    program.set("igHasTexture", textured);
    const glm::vec3 diffuse = item.litInOwnColour ? item.colour : frame.material.diffuse;
    program.set("igKd", textured ? glm::vec3(1.0F) : diffuse);
}

ShaderProgram& UserPrograms::forStyle(FillStyle drawn) {
    switch (drawn) {
        case FillStyle::FlatLit:
        case FillStyle::TextureFlatLit:
            return *programs_[kFlat];
        case FillStyle::GouraudLit:
        case FillStyle::TextureGouraudLit:
        case FillStyle::TextureUnlit:
            return *programs_[kGouraud];
        default:
            return *programs_[kPhong];
    }
}

}  // namespace igstudio
