# Writes OUTPUT: a C++ file that holds every GLSL file of SHADER_DIR as a string, found by name
# with igstudio::shaderSource("mesh.frag").
file(GLOB shader_files "${SHADER_DIR}/*.glsl")
list(SORT shader_files)
set(entries "")
foreach(shader_file IN LISTS shader_files)
  get_filename_component(name "${shader_file}" NAME_WE)
  get_filename_component(ext "${shader_file}" EXT)
  string(REPLACE ".glsl" "" stage "${ext}")
  file(READ "${shader_file}" text)
  string(APPEND entries "    {\"${name}${stage}\", R\"igstudio_glsl(${text})igstudio_glsl\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from src/render/shaders by cmake/EmbedShaders.cmake. Do not edit.
#include \"render/shader_sources.hpp\"

#include <array>
#include <utility>

namespace igstudio {

namespace {
const std::pair<std::string_view, std::string_view> kShaders[] = {
${entries}};
}  // namespace

std::string_view shaderSource(std::string_view name) {
    for (const auto& [shaderName, text] : kShaders) {
        if (shaderName == name) {
            return text;
        }
    }
    return {};
}

}  // namespace igstudio
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
