#pragma once

#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/formats/model_reader.hpp"
#include "core/mesh.hpp"
#include "render/image.hpp"

namespace igstudio {

// A loaded model's textures, undecoded, and its file (see decodeModelTextures).
struct ModelTextures {
    std::vector<ModelTexture> textures;
    std::string file;
};

struct LoadedModel {
    std::shared_ptr<const Mesh> mesh;
    std::shared_ptr<const Mesh> texturedMesh;  // for the textured modes; null: use `mesh`
    std::string name;                          // shown in the status line
    std::vector<std::string> warnings;         // e.g. dropped faces
    // The images of its materials, not decoded yet: they are when a frame first shows them
    // (decodeModelTextures).
    std::vector<ModelTexture> textures;
    std::string file;  // the model file, for messages about the images inside it
};

// A model for object 6 in any format core's loadModel reads (PLY, OBJ, STL, OFF, glTF), with
// the textures it carries or names, undecoded. Throws LoadError with a located
// message.
[[nodiscard]] LoadedModel loadViewerModel(const std::string& file);
// loadViewerModel(file) started on a worker thread, so that it runs while the caller starts a
// window or a GL context; an invalid future where no thread can be started (the caller then
// loads the model itself). The future throws the load's LoadError.
[[nodiscard]] std::future<LoadedModel> loadViewerModelInBackground(const std::string& file);
// A profile PLY revolved about `axis` ("x", "y" or "z") with `sides` sides. Throws LoadError.
[[nodiscard]] LoadedModel loadProfile(const std::string& file, const std::string& axis, int sides);

}  // namespace igstudio
