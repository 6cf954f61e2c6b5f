#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/mesh.hpp"
#include "core/ply/ply_layout.hpp"

namespace igstudio {

// The mesh's preallocated vertex arrays, written by index so that several threads can fill
// disjoint ranges.
struct PlyMeshTarget {
    glm::vec3* positions = nullptr;
    glm::vec3* normals = nullptr;
    glm::vec4* colors = nullptr;
    glm::vec2* texcoords = nullptr;
    std::size_t vertexCapacity = 0;  // at most the declared count, less for a short file

    // Built once the arrays have their capacity: the pointers stay valid as they grow to it.
    PlyMeshTarget(Mesh& mesh, const PlyMeshLayout& layout, std::size_t vertexSlots)
        : positions(mesh.positions.data()),
          normals(layout.hasNormals ? mesh.normals.data() : nullptr),
          colors(layout.hasColors ? mesh.colors.data() : nullptr),
          texcoords(layout.hasTexcoords ? mesh.texcoords.data() : nullptr),
          vertexCapacity(vertexSlots) {}

    void store(VertexRole role, std::size_t vertex, float value) const {
        switch (role) {
            case VertexRole::Skip:
                break;
            case VertexRole::X:
                positions[vertex].x = value;
                break;
            case VertexRole::Y:
                positions[vertex].y = value;
                break;
            case VertexRole::Z:
                positions[vertex].z = value;
                break;
            case VertexRole::NormalX:
                normals[vertex].x = value;
                break;
            case VertexRole::NormalY:
                normals[vertex].y = value;
                break;
            case VertexRole::NormalZ:
                normals[vertex].z = value;
                break;
            case VertexRole::Red:
                colors[vertex].x = value;
                break;
            case VertexRole::Green:
                colors[vertex].y = value;
                break;
            case VertexRole::Blue:
                colors[vertex].z = value;
                break;
            case VertexRole::Alpha:
                colors[vertex].w = value;
                break;
            case VertexRole::U:
                texcoords[vertex].x = value;
                break;
            case VertexRole::V:
                texcoords[vertex].y = value;
                break;
        }
    }
};

}  // namespace igstudio
