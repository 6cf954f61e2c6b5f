#include "core/mesh_cache.hpp"

#include <algorithm>
#include <utility>

#include "core/normals.hpp"
#include "core/topology.hpp"

namespace igstudio {

MeshCacheSlot::~MeshCacheSlot() {
    clear();
}

MeshCacheSlot& MeshCacheSlot::operator=(const MeshCacheSlot& other) noexcept {
    if (this != &other) {
        clear();
    }
    return *this;
}

MeshCacheSlot& MeshCacheSlot::operator=(MeshCacheSlot&& other) noexcept {
    if (this != &other) {
        clear();
        other.clear();
    }
    return *this;
}

MeshCache& MeshCacheSlot::get() const {
    MeshCache* cache = cache_.load(std::memory_order_acquire);
    if (cache != nullptr) {
        return *cache;
    }
    auto made = std::make_unique<MeshCache>();
    // Two threads asking first both make one; the one that comes second uses the first's.
    if (cache_.compare_exchange_strong(cache, made.get(), std::memory_order_acq_rel)) {
        return *made.release();
    }
    return *cache;
}

void MeshCacheSlot::clear() noexcept {
    delete cache_.exchange(nullptr, std::memory_order_acq_rel);
}

Bounds MeshCache::bounds(const Mesh& mesh) {
    return *bounds_.get(std::stop_token(),
                        counted([&mesh] { return std::optional<Bounds>(computeBounds(mesh)); }));
}

std::optional<bool> MeshCache::closedAndFacingOutward(const Mesh& mesh,
                                                      const std::stop_token& stop) {
    return closed_.get(stop, counted([&] { return isClosedAndFacingOutward(mesh, stop); }));
}

std::optional<bool> MeshCache::knownClosedAndFacingOutward() const {
    return closed_.peek();
}

std::shared_ptr<const std::vector<std::uint8_t>> MeshCache::chessColouring(const Mesh& mesh) {
    return *chess_.get(std::stop_token(), counted([&mesh] {
                           return std::optional(std::make_shared<const std::vector<std::uint8_t>>(
                               igstudio::chessColouring(mesh)));
                       }));
}

std::shared_ptr<const std::vector<TriangleChunk>> MeshCache::pickChunks(const Mesh& mesh) {
    return *chunks_.get(std::stop_token(), counted([&mesh] {
                            return std::optional(std::make_shared<const std::vector<TriangleChunk>>(
                                triangleChunks(mesh, kTrianglesPerPickChunk)));
                        }));
}

std::shared_ptr<const PerTriangleLayout> MeshCache::perTriangleLayout(const Mesh& mesh) {
    return *perTriangleLayout_.get(
        std::stop_token(), counted([&mesh] {
            return std::optional(
                std::make_shared<const PerTriangleLayout>(igstudio::perTriangleLayout(mesh)));
        }));
}

std::shared_ptr<const std::vector<glm::vec3>> MeshCache::computedVertexNormals(const Mesh& mesh) {
    return *computedVertexNormals_.get(
        std::stop_token(), counted([&mesh] {
            return std::optional(
                std::make_shared<const std::vector<glm::vec3>>(igstudio::vertexNormals(mesh)));
        }));
}

std::shared_ptr<const std::vector<glm::vec3>> vertexNormalsOf(const Mesh& mesh) {
    if (mesh.normals.size() == mesh.positions.size() && mesh.hasNormals()) {
        return {std::shared_ptr<const void>(), &mesh.normals};
    }
    return mesh.derived().computedVertexNormals(mesh);
}

std::vector<StandInLevel> MeshCache::standIns() const {
    const std::lock_guard lock(standInsMutex_);
    return standIns_;
}

std::optional<StandInLevel> MeshCache::standIn(std::size_t target) const {
    const std::lock_guard lock(standInsMutex_);
    const auto found =
        std::find_if(standIns_.begin(), standIns_.end(),
                     [target](const StandInLevel& level) { return level.target == target; });
    return found == standIns_.end() ? std::nullopt : std::optional(*found);
}

void MeshCache::keepStandIn(StandInLevel level) {
    const std::lock_guard lock(standInsMutex_);
    std::erase_if(standIns_,
                  [&level](const StandInLevel& kept) { return kept.target == level.target; });
    const auto place =
        std::find_if(standIns_.begin(), standIns_.end(),
                     [&level](const StandInLevel& kept) { return kept.target > level.target; });
    standIns_.insert(place, std::move(level));
}

void MeshCache::dropStandInsExcept(std::size_t target) {
    std::vector<StandInLevel> dropped;
    {
        const std::lock_guard lock(standInsMutex_);
        std::vector<StandInLevel> kept;
        for (StandInLevel& level : standIns_) {
            (level.target == target ? kept : dropped).push_back(std::move(level));
        }
        standIns_ = std::move(kept);
    }
    // The dropped meshes are freed here, outside the lock.
}

}  // namespace igstudio
