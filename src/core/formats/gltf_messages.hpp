#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace igstudio {

// Where a glTF's JSON is: the whole .gltf, or a GLB's JSON chunk from byte 20.
struct GltfJson {
    std::span<const char> text;
    bool inGlb = false;
};

// The message for a glTF that tinygltf could not load (`loaderError`, having read
// `buffersRead` buffers), in igstudio's words: the JSON's syntax error with its line and column
// (and a GLB's byte), or the buffer whose file is missing, empty or of the wrong size, with its
// name and the path it was looked for at; tinygltf's own first line (its checks of the glTF
// objects) only when neither is the cause. Starts with "SOURCE: ".
[[nodiscard]] std::string gltfFailure(const GltfJson& json, const std::filesystem::path& folder,
                                      const std::string& source, const std::string& loaderError,
                                      std::size_t buffersRead);

// tinygltf's warning (its first line) in igstudio's words: an image file that is not there
// named with the path it was looked for at. Starts with "SOURCE: ".
[[nodiscard]] std::string gltfWarning(const std::string& loaderWarning,
                                      const std::filesystem::path& folder,
                                      const std::string& source);

}  // namespace igstudio
