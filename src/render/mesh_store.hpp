#pragma once

#include <memory>
#include <optional>
#include <unordered_map>

#include "core/mesh.hpp"
#include "render/gpu_mesh.hpp"
#include "scene/frame.hpp"

namespace igstudio {

// The GPU copies of the meshes frames show, each uploaded the first time a pass asks for it and
// kept while its Mesh lives; every pass draws through the same copy.
class MeshStore {
  public:
    GpuMesh& gpuMesh(const std::shared_ptr<const Mesh>& mesh);
    // The copies of meshes that no longer live are deleted (once a frame).
    void dropDeadMeshes();
    [[nodiscard]] std::optional<GpuMeshUploads> uploadsOf(const Mesh& mesh) const;

  private:
    struct CachedMesh {
        std::weak_ptr<const Mesh> owner;
        std::unique_ptr<GpuMesh> gpu;
    };
    std::unordered_map<const Mesh*, CachedMesh> meshes_;
};

// The mesh a frame draws for `item`: its stand-in in a coarse frame, else its own.
[[nodiscard]] const std::shared_ptr<const Mesh>& drawnMesh(const Frame& frame,
                                                           const DrawItem& item);

}  // namespace igstudio
