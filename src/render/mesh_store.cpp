#include "render/mesh_store.hpp"

namespace igstudio {

GpuMesh& MeshStore::gpuMesh(const std::shared_ptr<const Mesh>& mesh) {
    CachedMesh& entry = meshes_[mesh.get()];
    // A pointer can be reused by a new Mesh after the old one died: the owner tells.
    if (!entry.gpu || entry.owner.expired() || entry.owner.lock() != mesh) {
        entry.gpu = std::make_unique<GpuMesh>(mesh);
        entry.owner = mesh;
    }
    return *entry.gpu;
}

void MeshStore::dropDeadMeshes() {
    std::erase_if(meshes_, [](const auto& entry) { return entry.second.owner.expired(); });
}

std::optional<GpuMeshUploads> MeshStore::uploadsOf(const Mesh& mesh) const {
    const auto found = meshes_.find(&mesh);
    if (found == meshes_.end() || found->second.owner.expired()) {
        return std::nullopt;
    }
    return found->second.gpu->uploads();
}

const std::shared_ptr<const Mesh>& drawnMesh(const Frame& frame, const DrawItem& item) {
    return drawnMesh(frame.coarse, item);
}

}  // namespace igstudio
