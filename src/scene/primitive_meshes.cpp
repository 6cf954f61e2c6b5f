#include "scene/primitive_meshes.hpp"

#include <algorithm>

#include "core/primitives.hpp"
#include "core/solids.hpp"

namespace igstudio {

PrimitiveMeshes makePrimitiveMeshes(int sides) {
    const int wedges = std::max(3, sides);
    return {std::make_shared<const Mesh>(makeCube()),
            std::make_shared<const Mesh>(makeCylinder(wedges)),
            std::make_shared<const Mesh>(makeCone(wedges)),
            std::make_shared<const Mesh>(makeSphere(wedges, std::max(2, wedges / 2)))};
}

}  // namespace igstudio
