#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/ply/ply_header.hpp"

namespace igstudio {

// What a vertex property becomes in the Mesh.
enum class VertexRole : std::uint8_t {
    Skip,
    X,
    Y,
    Z,
    NormalX,
    NormalY,
    NormalZ,
    Red,
    Green,
    Blue,
    Alpha,
    U,
    V,
};

// How a file's elements map onto a Mesh: decided once from the header, used by every body
// reader so ascii and binary agree on what is kept.
struct PlyMeshLayout {
    std::size_t vertexElement = kNoIndex;
    std::size_t faceElement = kNoIndex;        // kNoIndex: a point set
    std::size_t faceIndexProperty = kNoIndex;  // the vertex_indices list inside the face element
    // The face element is "tristrips" (with no "face" element): each list is triangle strips,
    // a new one after each index that equals stripRestart (-1, or -1's bits for unsigned
    // items).
    bool faceStrips = false;
    std::int64_t stripRestart = -1;
    std::vector<VertexRole> vertexRoles;  // one per vertex property
    std::vector<float> vertexDivisors;    // integer colours are divided by their maximum, else 1
    bool hasNormals = false;
    bool hasColors = false;
    bool hasTexcoords = false;
    std::uint32_t vertexCount = 0;
};

// Throws LoadError naming the header line when the header cannot describe a mesh (no vertex
// element, no x/y/z, more vertices than 32-bit indices can address, non-integer face indices).
[[nodiscard]] PlyMeshLayout planMeshLayout(const PlyHeader& header, const std::string& sourceName,
                                           bool verticesOnly);

[[nodiscard]] std::string vertexRoleName(VertexRole role);

}  // namespace igstudio
