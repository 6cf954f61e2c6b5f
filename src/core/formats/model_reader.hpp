#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/ply/ply_header.hpp"
#include "core/texture_sampler.hpp"

namespace igstudio {

enum class ModelFormat { Ply, Obj, Stl, Off, Gltf };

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
    // How many of those were dropped (a vertex out of range, fewer than 3 corners): every
    // face kept gives at least one triangle, and only those reach the mesh.
    std::uint64_t droppedFaces = 0;
    std::vector<std::string> warnings;
    std::optional<PlyHeader> plyHeader;  // PLY files only
    // The image for the textured modes the file names (an OBJ's map_Kd, relative to the .obj).
    std::optional<std::filesystem::path> textureFile;
    // The base colour texture a glTF file carries, decoded.
    std::optional<ModelImage> textureImage;
    // How the texture is sampled: the glTF sampler's, else repeat (formats without samplers).
    TextureSampler textureSampler;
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
