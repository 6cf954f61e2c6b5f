#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>

#include "core/mesh.hpp"

namespace igstudio {

// One mesh instance to draw: the renderer keeps one GPU copy per Mesh (keyed by the pointer)
// and draws it once per DrawItem with its model matrix.
struct DrawItem {
    std::shared_ptr<const Mesh> mesh;
    // A simplified copy of `mesh` drawn instead of it while the view moves (frame.moving); null
    // when the mesh is small or its stand-in is not built yet. Picking always uses `mesh`.
    std::shared_ptr<const Mesh> standIn;
    // The stand-in is drawn with its back faces culled, as `mesh` is (see StandIns::Built).
    bool standInCullsBackFaces = false;
    glm::mat4 model{1.0F};
    glm::vec3 colour{0.55F, 0.62F, 0.78F};  // base colour of the solid fill style
    std::uint32_t pickObject = 0;           // index in the n x n array; 0 for a single object
    // Where this item's triangles start in its object's flattened triangle numbering (an object
    // made of several items, like the crane, numbers its triangles item after item).
    std::uint32_t firstTriangle = 0;
    // Parts of a model coloured by design (the crane) keep their colour under lighting: it
    // replaces the material's diffuse colour, while ambient, specular and shininess stay the
    // material's.
    bool litInOwnColour = false;
    friend bool operator==(const DrawItem&, const DrawItem&) = default;
};

}  // namespace igstudio
