#pragma once

#include <filesystem>
#include <string>

#include "core/mesh.hpp"
#include "core/ply/ply_header.hpp"

namespace igstudio {

// Writes vertex x y z, then nx ny nz, red green blue alpha (float) and u v when the mesh has
// them, and triangles as "list uchar uint vertex_indices". Every float is written exactly
// (shortest round-trip text in ascii), so reading the file back gives the same mesh bit for
// bit. Throws LoadError when the file cannot be written, std::invalid_argument for a mesh
// that breaks its invariants.
void writePly(const Mesh& mesh, const std::filesystem::path& file, PlyFormat format);
[[nodiscard]] std::string writePlyToString(const Mesh& mesh, PlyFormat format);

}  // namespace igstudio
