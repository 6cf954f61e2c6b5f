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

// Whether one of `textures` can give an image: it is inside the model file, or its image file
// exists (the textured look is chosen before anything is decoded).
[[nodiscard]] bool hasUsableTexture(const std::vector<ModelTexture>& textures);

// A model for object 6 in any format core's loadModel reads (PLY, OBJ, STL, OFF, glTF), with
// the textures it carries or names, undecoded (see decodeModelTextures). Throws LoadError with
// a located message. A profile (core/revolution/profile_as_model.hpp) comes with its points
// joined in order and no triangles, for Action::RevolveProfile. A mesh whose file gives no normals
// gets them split at `creaseDegrees` (splitAtCreases; 0: the seed's mean everywhere); without it,
// at kStlCreaseDegrees for STL files and nowhere for the others.
[[nodiscard]] LoadedModel loadViewerModel(const std::string& file,
                                          std::optional<float> creaseDegrees = std::nullopt);
// loadViewerModel(file, creaseDegrees) started on a worker thread, so that it runs while the
// caller starts a window or a GL context; an invalid future where no thread can be started (the
// caller then loads the model itself). The future throws the load's LoadError.
[[nodiscard]] std::future<LoadedModel> loadViewerModelInBackground(
    const std::string& file, std::optional<float> creaseDegrees = std::nullopt);
// A profile PLY revolved about `axis` ("x", "y" or "z") with `sides` sides. Throws LoadError.
[[nodiscard]] LoadedModel loadProfile(const std::string& file, const std::string& axis, int sides);

}  // namespace igstudio
