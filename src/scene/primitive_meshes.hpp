#pragma once

#include <memory>

#include "core/mesh.hpp"

namespace igstudio {

// The unit primitives a model instances, each fitting [-1, 1]^3 (cylinder and cone along y).
// The viewer owns one set and shares it, so each mesh has a single GPU copy however often it is
// drawn. A model given an empty pointer draws the cube in its place.
struct PrimitiveMeshes {
    std::shared_ptr<const Mesh> cube;
    std::shared_ptr<const Mesh> cylinder;
    std::shared_ptr<const Mesh> cone;
    std::shared_ptr<const Mesh> sphere;
};

// The standard set: core's cube and its solids of revolution with `sides` wedges (the sphere
// with half as many rings).
[[nodiscard]] PrimitiveMeshes makePrimitiveMeshes(int sides = 24);

}  // namespace igstudio
