#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// An image an exported OBJ's .mtl names, copied beside it: the image file's bytes as they are
// (PNG, JPEG, ...) and the suffix to give the copy. Empty bytes: no image to copy (a material
// whose image file is gone keeps its colour alone).
struct ExportedImage {
    std::string bytes;
    std::string suffix;
};

// Wavefront OBJ: v (with r g b when the mesh has colours), vt, vn, and f lines with 1-based
// indices; floats as shortest round-trip text. With `materialLibrary` (the .mtl's file name)
// it names it (mtllib) and each run of faces its material (usemtl, see writeMtl).
// std::invalid_argument for an invalid mesh.
void writeObj(const Mesh& mesh, std::ostream& out, const std::string& materialLibrary = {});

// The .mtl of writeObj: a material per texture of the mesh's materialRanges (one, texture 0,
// for a mesh without them) whose map_Kd is the file named in `imageNames` at its index, and
// one without an image for the ranges of texture -1.
void writeMtl(const Mesh& mesh, const std::vector<std::string>& imageNames, std::ostream& out);

// The names of an exported OBJ's .mtl and images beside it: "crane.mtl", and "crane-texture.png"
// (one image) or "crane-texture-0.png", "crane-texture-1.jpg", ...
[[nodiscard]] std::string materialLibraryName(const std::filesystem::path& obj);
[[nodiscard]] std::vector<std::string> exportedImageNames(const std::filesystem::path& obj,
                                                          const std::vector<ExportedImage>& images);

// Binary STL: an 80-byte header, the triangle count, and per triangle its unit normal, three
// corners and a zero attribute (little endian). std::invalid_argument for an invalid mesh.
void writeStl(const Mesh& mesh, std::ostream& out);

// Writes `mesh` in the format `file`'s suffix names in kOutputFormats (output_formats.hpp):
// .ply (binary little endian, or ascii when `asciiPly`), .obj or .stl, through the one writer
// (atomic_file.hpp). An OBJ of a mesh with texture coordinates and `images` (its textures, by
// the materialRanges' indices) also writes its .mtl and the images beside it, all of them
// replacing their targets only once every one is written. Throws LoadError for an STL of a
// mesh without triangles (before the file is touched), WriteError for any other suffix or a
// file that cannot be written.
void writeMeshFile(const Mesh& mesh, const std::filesystem::path& file, bool asciiPly,
                   const std::vector<ExportedImage>& images = {});

}  // namespace igstudio
