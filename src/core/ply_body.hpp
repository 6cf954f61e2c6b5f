#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/ply_faces.hpp"
#include "core/ply_header.hpp"
#include "core/ply_layout.hpp"
#include "core/ply_mesh_target.hpp"

namespace igstudio {

struct PlyThreading {
    unsigned threads = 0;  // 0: as many as the machine has
    std::size_t minBytesPerThread = std::size_t{4} << 20;
};

// What a body reader needs: the whole file, what the header said, where values go. The mesh
// arrays are already sized from the header (after checkDeclaredCounts); `triangles` holds one
// slot per declared face and is trimmed to the triangles actually made.
struct PlyBodyContext {
    std::span<const char> bytes;
    const PlyHeader& header;
    const PlyMeshLayout& layout;
    const std::string& source;
    PlyMeshTarget target;
    std::vector<glm::uvec3>& triangles;
    bool verticesOnly = false;
};

}  // namespace igstudio
