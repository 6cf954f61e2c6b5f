#include "render/shader_program.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <string>

#include "render/gl.hpp"
#include "render/shader_sources.hpp"

namespace igstudio {

namespace {

constexpr std::string_view kVersionLine = "#version 330 core\n";

std::string_view requireSource(std::string_view name) {
    const std::string_view text = shaderSource(name);
    if (text.empty()) {
        throw std::runtime_error("igstudio: no embedded shader named " + std::string(name));
    }
    return text;
}

GLuint compile(GLenum stage, std::string_view name, const std::string& defineLines,
               const std::vector<std::string_view>& includes) {
    std::vector<const GLchar*> texts{kVersionLine.data(), defineLines.data()};
    std::vector<GLint> lengths{static_cast<GLint>(kVersionLine.size()),
                               static_cast<GLint>(defineLines.size())};
    for (std::string_view include : includes) {
        const std::string_view text = requireSource(include);
        texts.push_back(text.data());
        lengths.push_back(static_cast<GLint>(text.size()));
    }
    const std::string_view own = requireSource(name);
    texts.push_back(own.data());
    lengths.push_back(static_cast<GLint>(own.size()));

    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, static_cast<GLsizei>(texts.size()), texts.data(), lengths.data());
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log(4096, '\0');
        GLsizei length = 0;
        glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &length, log.data());
        log.resize(static_cast<std::size_t>(length));
        glDeleteShader(shader);
        throw std::runtime_error("igstudio: shader " + std::string(name) +
                                 " does not compile: " + log);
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
    const GLuint vertex = compile(GL_VERTEX_SHADER, vertexName, defineLines, includes);
    const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragmentName, defineLines, includes);
    program_ = glCreateProgram();
    glAttachShader(program_, vertex);
    glAttachShader(program_, fragment);
    glLinkProgram(program_);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        std::string log(4096, '\0');
        GLsizei length = 0;
        glGetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), &length, log.data());
        log.resize(static_cast<std::size_t>(length));
        glDeleteProgram(program_);
        throw std::runtime_error("igstudio: shaders " + std::string(vertexName) + " + " +
                                 std::string(fragmentName) + " do not link: " + log);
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
