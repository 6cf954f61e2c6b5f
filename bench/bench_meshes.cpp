#include "bench_meshes.hpp"

#include <cmath>

#include "core/solids.hpp"

namespace igstudio {

Mesh makeWavyGrid(unsigned side) {
    Mesh mesh;
    mesh.positions.reserve(std::size_t{side} * side);
    for (unsigned j = 0; j < side; ++j) {
        for (unsigned i = 0; i < side; ++i) {
            const float x = static_cast<float>(i) / 7.3F;
            const float y = static_cast<float>(j) / 7.3F;
            mesh.positions.emplace_back(x, y, std::sin(x) * std::cos(y) * 3.7F);
        }
    }
    mesh.triangles.reserve(2 * std::size_t{side - 1} * (side - 1));
    for (unsigned j = 0; j + 1 < side; ++j) {
        for (unsigned i = 0; i + 1 < side; ++i) {
            const unsigned a = j * side + i;
            mesh.triangles.emplace_back(a, a + 1, a + side + 1);
            mesh.triangles.emplace_back(a, a + side + 1, a + side);
        }
    }
    return mesh;
}

Mesh makeClosedSphere(unsigned triangles) {
    // 2 * sides * (rings - 1) triangles; twice as many sides as rings keeps them near-square.
    const auto rings = static_cast<int>(std::sqrt(static_cast<double>(triangles) / 4.0)) + 1;
    return makeSphere(2 * (rings - 1), rings);
}

}  // namespace igstudio
