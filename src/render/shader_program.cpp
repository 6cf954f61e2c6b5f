#include "render/shader_program.hpp"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <string>

#include "render/gl.hpp"
#include "render/gl_api.hpp"
#include "render/shader_sources.hpp"

namespace igstudio {

namespace {

std::string_view requireSource(std::string_view name) {
    const std::string_view text = shaderSource(name);
    if (text.empty()) {
        throw std::runtime_error("igstudio: no embedded shader named " + std::string(name));
    }
    return text;
}

// The parts of an embedded stage: the version line, the defines, the includes, its own file.
std::vector<std::string_view> embeddedStage(std::string_view name, const std::string& defineLines,
                                            const std::vector<std::string_view>& includes) {
    std::vector<std::string_view> parts{glslPreamble(currentGlApi()), defineLines};
    for (std::string_view include : includes) {
        parts.push_back(requireSource(include));
    }
    parts.push_back(requireSource(name));
    return parts;
}

std::string infoLog(GLuint object, bool program) {
    std::string log(8192, '\0');
    GLsizei length = 0;
    if (program) {
        glGetProgramInfoLog(object, static_cast<GLsizei>(log.size()), &length, log.data());
    } else {
        glGetShaderInfoLog(object, static_cast<GLsizei>(log.size()), &length, log.data());
    }
    log.resize(static_cast<std::size_t>(std::max<GLsizei>(length, 0)));
    return log;
}

GLuint compile(GLenum stage, const std::vector<std::string_view>& parts, const std::string& what) {
    std::vector<const GLchar*> texts;
    std::vector<GLint> lengths;
    for (std::string_view part : parts) {
        texts.push_back(part.data());
        lengths.push_back(static_cast<GLint>(part.size()));
    }
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, static_cast<GLsizei>(texts.size()), texts.data(), lengths.data());
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log = infoLog(shader, false);
        glDeleteShader(shader);
        const bool vertex = stage == GL_VERTEX_SHADER;
        const std::string message = "igstudio: shader " + what +
                                    (vertex ? " (vertex stage)" : " (fragment stage)") +
                                    " does not compile: " + log;
        throw ShaderBuildError(
            vertex ? ShaderBuildError::Step::VertexStage : ShaderBuildError::Step::FragmentStage,
            std::move(log), message);
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(std::string_view vertexName, std::string_view fragmentName,
                             const std::vector<std::string_view>& includes,
                             const std::vector<std::string_view>& defines) {
    std::string defineLines;
    for (std::string_view define : defines) {
        defineLines.append("#define ").append(define).append("\n");
    }
    build(embeddedStage(vertexName, defineLines, includes),
          embeddedStage(fragmentName, defineLines, includes),
          std::string(vertexName) + " + " + std::string(fragmentName));
}

ShaderProgram::ShaderProgram(const std::vector<std::string_view>& vertexParts,
                             const std::vector<std::string_view>& fragmentParts) {
    build(vertexParts, fragmentParts, "program");
}

void ShaderProgram::build(const std::vector<std::string_view>& vertexParts,
                          const std::vector<std::string_view>& fragmentParts,
                          const std::string& what) {
    const GLuint vertex = compile(GL_VERTEX_SHADER, vertexParts, what);
    GLuint fragment = 0;
    try {
        fragment = compile(GL_FRAGMENT_SHADER, fragmentParts, what);
    } catch (const ShaderBuildError&) {
        glDeleteShader(vertex);
        throw;
    }
    program_ = glCreateProgram();
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log = infoLog(program_, true);
        glDeleteProgram(program_);
        const std::string message = "igstudio: shaders " + what + " do not link: " + log;
        throw ShaderBuildError(ShaderBuildError::Step::Link, std::move(log), message);
    }
}

ShaderProgram::~ShaderProgram() {
    glDeleteProgram(program_);
}

void ShaderProgram::use() const {
    glUseProgram(program_);
}

int ShaderProgram::location(std::string_view name) {
    auto found = locations_.find(std::string(name));
    if (found == locations_.end()) {
        const std::string key(name);
        found = locations_.emplace(key, glGetUniformLocation(program_, key.c_str())).first;
    }
    return found->second;
}

void ShaderProgram::set(std::string_view name, int value) {
    glUniform1i(location(name), value);
}
void ShaderProgram::set(std::string_view name, unsigned value) {
    glUniform1ui(location(name), value);
}
void ShaderProgram::set(std::string_view name, bool value) {
    glUniform1i(location(name), value ? 1 : 0);
}
void ShaderProgram::set(std::string_view name, float value) {
    glUniform1f(location(name), value);
}
void ShaderProgram::set(std::string_view name, const glm::vec2& value) {
    glUniform2fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(std::string_view name, const glm::vec3& value) {
    glUniform3fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(std::string_view name, const glm::vec4& value) {
    glUniform4fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(std::string_view name, const glm::mat3& value) {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::set(std::string_view name, const glm::mat4& value) {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace igstudio
