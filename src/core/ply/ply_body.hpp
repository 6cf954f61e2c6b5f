#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/ply/ply_faces.hpp"
#include "core/ply/ply_header.hpp"
#include "core/ply/ply_layout.hpp"
#include "core/ply/ply_mesh_target.hpp"

namespace igstudio {

struct PlyThreading {
    unsigned threads = 0;  // 0: as many as the machine has
    std::size_t minBytesPerThread = std::size_t{4} << 20;
};

// Where the bytes after the last element start: the file's byte, and for ascii its line
// (1-based, in the file); 0 for binary bodies, which have no lines.
struct PlyTrailingBytes {
    std::size_t offset = 0;
    std::uint64_t line = 0;
};

// What a body reader needs: the whole file, what the header said, where values go. The mesh
// arrays have their capacity from the header (after checkDeclaredCounts) but no elements
// yet: the reader sizes them, from the threads that fill them. The triangles are appended
// (binary) or written at one slot per declared face and trimmed (ascii).
struct PlyBodyContext {
    std::span<const char> bytes;
    const PlyHeader& header;
    const PlyMeshLayout& layout;
    const std::string& source;
    Mesh& mesh;
    PlyMeshTarget target;
    std::size_t vertexSlots = 0;
    std::size_t triangleSlots = 0;
    bool verticesOnly = false;
    // The open file of which `bytes` is a private read-only mapping, or -1 when the bytes are
    // all there is. With a file, readers copy blocks out of it (BlockFetcher) and may discard
    // the mapping's pages they have read (ConsumedPages).
    int fileDescriptor = -1;
    // The number the faces give the first vertex: 0, or 1 when a first read found the file
    // counting from 1 (numbersVerticesFromOne).
    std::uint32_t indexBase = 0;
    // Set by the body reader when bytes follow the last element the header declares (ascii:
    // not only blank lines): they are not read, and readBytes warns about them once.
    std::optional<PlyTrailingBytes>* trailing = nullptr;
};

// First touch of the vertex arrays, within the capacity already reserved.
inline void sizeVertexArrays(const PlyBodyContext& context) {
    Mesh& mesh = context.mesh;
    mesh.positions.resize(context.vertexSlots);
    if (context.target.normals != nullptr) {
        mesh.normals.resize(context.vertexSlots);
    }
    if (context.target.colors != nullptr) {
        mesh.colors.resize(context.vertexSlots, glm::vec4(0.0F, 0.0F, 0.0F, 1.0F));
    }
    if (context.target.texcoords != nullptr) {
        mesh.texcoords.resize(context.vertexSlots);
    }
}

inline void sizeTriangles(const PlyBodyContext& context) {
    context.mesh.triangles.resize(context.triangleSlots);
}

}  // namespace igstudio
