#pragma once

#include <filesystem>
#include <ostream>

#include "core/mesh.hpp"

namespace igstudio {

// Wavefront OBJ: v (with r g b when the mesh has colours), vt, vn, and f lines with 1-based
// indices; floats as shortest round-trip text. std::invalid_argument for an invalid mesh.
void writeObj(const Mesh& mesh, std::ostream& out);

// Binary STL: an 80-byte header, the triangle count, and per triangle its unit normal, three
// corners and a zero attribute (little endian). std::invalid_argument for an invalid mesh.
void writeStl(const Mesh& mesh, std::ostream& out);

// Writes `mesh` in the format `file`'s suffix names in kOutputFormats (output_formats.hpp):
// .ply (binary little endian, or ascii when `asciiPly`), .obj or .stl, through the one writer
// (atomic_file.hpp). Throws LoadError for an STL of a mesh without triangles (before the file
// is touched), WriteError for any other suffix or a file that cannot be written.
void writeMeshFile(const Mesh& mesh, const std::filesystem::path& file, bool asciiPly);

}  // namespace igstudio
