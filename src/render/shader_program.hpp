#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace igstudio {

// A stage that did not compile, or a program that did not link, with the driver's log.
class ShaderBuildError : public std::runtime_error {
  public:
    enum class Step { VertexStage, FragmentStage, Link };
    ShaderBuildError(Step step, std::string log, const std::string& message)
        : std::runtime_error(message), step_(step), log_(std::move(log)) {}
    [[nodiscard]] Step step() const { return step_; }
    [[nodiscard]] const std::string& log() const { return log_; }

  private:
    Step step_;
    std::string log_;
};

// A linked GLSL program made from embedded shader files, for the current context's kind (GLSL 330
// core or 300 es, render/gl_api.hpp). Each stage is the context's preamble (version line and
// precisions), then `defines` (one `#define NAME` line each, so one file can make several
// programs), then the shared parts (`includes`), then the stage's own file. Uniform locations are
// looked up once and cached.
class ShaderProgram {
  public:
    ShaderProgram(std::string_view vertexName, std::string_view fragmentName,
                  const std::vector<std::string_view>& includes,
                  const std::vector<std::string_view>& defines = {});
    // A program from whole stage texts, each the concatenation of its parts (the first one
    // starting with the preamble, glslPreamble). Throws ShaderBuildError.
    ShaderProgram(const std::vector<std::string_view>& vertexParts,
                  const std::vector<std::string_view>& fragmentParts);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const;
    void set(std::string_view name, int value);
    void set(std::string_view name, unsigned value);
    void set(std::string_view name, bool value);
    void set(std::string_view name, float value);
    void set(std::string_view name, const glm::vec2& value);
    void set(std::string_view name, const glm::vec3& value);
    void set(std::string_view name, const glm::vec4& value);
    void set(std::string_view name, const glm::mat3& value);
    void set(std::string_view name, const glm::mat4& value);

  private:
    void build(const std::vector<std::string_view>& vertexParts,
               const std::vector<std::string_view>& fragmentParts, const std::string& what);
    int location(std::string_view name);

    unsigned program_ = 0;
    std::unordered_map<std::string, int> locations_;
};

}  // namespace igstudio
