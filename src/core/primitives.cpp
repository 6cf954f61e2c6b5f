#include "core/primitives.hpp"

namespace igstudio {

Mesh makeTetrahedron() {
    Mesh mesh;
    mesh.positions = {
        {1.0F, 1.0F, 1.0F}, {-1.0F, 1.0F, -1.0F}, {-1.0F, -1.0F, 1.0F}, {1.0F, -1.0F, -1.0F}};
    mesh.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    return mesh;
}

Mesh makeCube() {
    Mesh mesh;
    // Vertex i has coordinates (bit0 ? 1 : -1, bit1 ? 1 : -1, bit2 ? 1 : -1).
    for (unsigned i = 0; i < 8; ++i) {
        mesh.positions.emplace_back((i & 1U) != 0 ? 1.0F : -1.0F, (i & 2U) != 0 ? 1.0F : -1.0F,
                                    (i & 4U) != 0 ? 1.0F : -1.0F);
    }
    // Every face is split by the diagonal through corner 0 (-1,-1,-1) or corner 7 (1,1,1):
    // those two corners get three diagonals each, all others one, so every vertex degree is even.
    mesh.triangles = {
        {0, 3, 1}, {0, 2, 3},  // z = -1
        {4, 5, 7}, {4, 7, 6},  // z = +1
        {0, 5, 4}, {0, 1, 5},  // y = -1
        {2, 7, 3}, {2, 6, 7},  // y = +1
        {0, 6, 2}, {0, 4, 6},  // x = -1
        {1, 3, 7}, {1, 7, 5},  // x = +1
    };
    return mesh;
}

}  // namespace igstudio
