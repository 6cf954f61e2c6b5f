#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

#include "core/mesh.hpp"

namespace igstudio {

// Wavefront OBJ: v (with r g b when the mesh has colours), vt, vn, and f lines with 1-based
// indices; floats as shortest round-trip text. std::invalid_argument for an invalid mesh.
void writeObj(const Mesh& mesh, std::ostream& out);

// Binary STL: an 80-byte header, the triangle count, and per triangle its unit normal, three
// corners and a zero attribute (little endian). std::invalid_argument for an invalid mesh.
void writeStl(const Mesh& mesh, std::ostream& out);

// Opens `file`, lets `write` fill it and closes it; the one place the non-PLY writers reach
// the file system. Throws LoadError "FILE: cannot create|write: reason".
void writeFileThrough(const std::filesystem::path& file,
                      const std::function<void(std::ostream&)>& write);

// Writes `mesh` in the format `file`'s suffix names: .ply (binary little endian, or ascii when
// `asciiPly`), .obj or .stl. Throws LoadError for any other suffix, an STL of a mesh without
// triangles (before the file is touched) or a file that cannot be written.
void writeMeshFile(const Mesh& mesh, const std::filesystem::path& file, bool asciiPly);

}  // namespace igstudio
