#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "render/image.hpp"

namespace igstudio {

struct LoadedModel {
    std::shared_ptr<const Mesh> mesh;
    std::shared_ptr<const Mesh> texturedMesh;  // for the textured modes; null: use `mesh`
    std::string name;                          // shown in the status line
    std::vector<std::string> warnings;         // e.g. dropped faces
    std::optional<RgbaImage> texture;          // the texture the file brings (OBJ map_Kd, glTF)
};

// A model for object 6 in any format core's loadModel reads (PLY, OBJ, STL, OFF, glTF), with
// the texture it names. Throws LoadError with a located message; a texture that cannot be
// read is a warning.
[[nodiscard]] LoadedModel loadViewerModel(const std::string& file);
// A profile PLY revolved about `axis` ("x", "y" or "z") with `sides` sides. Throws LoadError.
[[nodiscard]] LoadedModel loadProfile(const std::string& file, const std::string& axis, int sides);

}  // namespace igstudio
