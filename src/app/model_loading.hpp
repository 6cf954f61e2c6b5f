#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

struct LoadedModel {
    std::shared_ptr<const Mesh> mesh;
    std::shared_ptr<const Mesh> texturedMesh;  // for the textured modes; null: use `mesh`
    std::string name;                          // shown in the status line
    std::vector<std::string> warnings;         // e.g. dropped faces
};

// A PLY model for object 6. Throws LoadError with a located message.
[[nodiscard]] LoadedModel loadModel(const std::string& file);
// A profile PLY revolved about `axis` ("x", "y" or "z") with `sides` sides. Throws LoadError.
[[nodiscard]] LoadedModel loadProfile(const std::string& file, const std::string& axis, int sides);

}  // namespace igstudio
