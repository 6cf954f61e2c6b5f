#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh.hpp"
#include "core/ply/ply_header.hpp"

namespace igstudio {

enum class ModelFormat { Ply, Obj, Stl, Off, Gltf };

// The suffixes of the model files igstudio reads, lower case with the dot: the one list the
// file dialogs, drops, messages and the content detection below use.
struct ModelSuffix {
    std::string_view suffix;
    ModelFormat format;
};
inline constexpr std::array<ModelSuffix, 6> kModelSuffixes = {{{".ply", ModelFormat::Ply},
                                                               {".obj", ModelFormat::Obj},
                                                               {".stl", ModelFormat::Stl},
                                                               {".off", ModelFormat::Off},
                                                               {".gltf", ModelFormat::Gltf},
                                                               {".glb", ModelFormat::Gltf}}};

// The format a suffix (".OBJ", ".glb", in either case) names; nullopt for any other.
[[nodiscard]] std::optional<ModelFormat> modelFormatOfSuffix(std::string_view suffix);

// 8-bit RGBA pixels, rows from the top of the image down (a texture a glTF file carries).
struct ModelImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

// What any model file gives: the same Mesh as the PLY reader, and what came with it.
struct ModelReadResult {
    Mesh mesh;
    ModelFormat format = ModelFormat::Ply;
    bool binary = false;
    std::uint64_t faceCount = 0;  // faces in the file, before triangulation and dropping
    std::vector<std::string> warnings;
    std::optional<PlyHeader> plyHeader;  // PLY files only
    // The image for the textured modes the file names (an OBJ's map_Kd, relative to the .obj).
    std::optional<std::filesystem::path> textureFile;
    // The base colour texture a glTF file carries, decoded.
    std::optional<ModelImage> textureImage;
};

[[nodiscard]] const char* modelFormatName(ModelFormat format);

// Which reader `bytes` need, by content; `suffixHint` (".obj", ".STL", ...) decides only what
// the content leaves open (a text file that could be OBJ, a .stl that is neither kind). Throws
// LoadError "SOURCE: not a model file igstudio reads ..." for anything else.
[[nodiscard]] ModelFormat detectModelFormat(std::span<const char> bytes,
                                            const std::string& suffixHint,
                                            const std::string& sourceName);

// Reads a PLY, OBJ (+ .mtl), STL, OFF or glTF (.gltf/.glb) file. Throws LoadError with a
// message naming the file and where: "FILE: line N: ..." (text), "FILE: byte N: ..." (binary),
// "FILE: JSON ...: ..." (glTF). Faces referencing a vertex out of range are dropped with one
// warning.
[[nodiscard]] ModelReadResult loadModel(const std::filesystem::path& file);
// The same from memory; `sourceName`'s suffix is the hint. Files an OBJ or glTF names are
// looked for beside `sourceName`.
[[nodiscard]] ModelReadResult loadModelFromMemory(std::span<const char> bytes,
                                                  const std::string& sourceName);

}  // namespace igstudio
