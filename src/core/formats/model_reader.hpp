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
#include "core/texture_sampler.hpp"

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

// A material's base colour image, not decoded: decoding waits until a frame shows it (and a
// model's other images, normal or occlusion maps, are never kept).
struct ModelTexture {
    std::string origin;  // for messages and `info`: the image file, or "images[2]" of a glTF
    std::optional<std::filesystem::path> file;  // an image file (an OBJ's map_Kd) ...
    std::vector<std::uint8_t> encoded;          // ... or the image's bytes (PNG, JPEG)
    TextureSampler sampler;  // the glTF sampler's; repeat where the format has none
};

// What any model file gives: the same Mesh as the PLY reader, and what came with it.
struct ModelReadResult {
    Mesh mesh;
    ModelFormat format = ModelFormat::Ply;
    bool binary = false;
    // Bytes read from other files the model file names (a .gltf's buffers and images).
    std::uint64_t externalBytes = 0;
    std::uint64_t faceCount =
        0;  // faces in the file, before triangulation and dropping (of strips: triangles)
    // How many of those were dropped (a vertex out of range, fewer than 3 corners): every
    // face kept gives at least one triangle, and only those reach the mesh.
    std::uint64_t droppedFaces = 0;
    std::vector<std::string> warnings;
    std::optional<PlyHeader> plyHeader;  // PLY files only
    // The image for the textured modes the file names (an OBJ's map_Kd, relative to the .obj).
    std::optional<std::filesystem::path> textureFile;
    // The base colour textures of the materials (glTF, OBJ), named by the mesh's
    // materialRanges; the first is the model's texture where the mesh has no ranges.
    std::vector<ModelTexture> textures;
    // The mesh's colours are only its materials' (glTF baseColorFactor, OBJ Kd) spread over
    // the vertices: the file has no vertex colours.
    bool materialColours = false;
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
