#pragma once

#include <chrono>
#include <cstddef>
#include <future>
#include <list>
#include <memory>
#include <thread>

#include "core/mesh.hpp"

namespace igstudio {

// The simplified stand-ins of big meshes, each built once on a worker thread of its own so
// that no frame waits for it. Keyed by the Mesh (its pointer, checked against its owner, as
// the renderer's GPU copies are) and the stand-in's target size: an array's copies each get a
// smaller stand-in than the mesh alone. A build keeps its mesh alive until it ends; its
// result is dropped once the mesh is gone. meshoptimizer cannot be interrupted, so the
// destructor waits for the builds under way (at most the ~2 s of one big build).
class StandIns {
  public:
    struct Built {
        std::shared_ptr<const Mesh> mesh;
        // The original is closed and faces outward, so its back faces are culled: the stand-in's
        // may be too. meshopt_simplify leaves a few edges unpaired, so the stand-in's own
        // topology would say no and have it drawn two-sided, twice the fill.
        bool cullsBackFaces = false;
    };

    StandIns() = default;
    ~StandIns();
    StandIns(const StandIns&) = delete;
    StandIns& operator=(const StandIns&) = delete;

    // Starts building the stand-in of `mesh` with about `targetTriangles` triangles, unless
    // it is built or being built.
    void request(const std::shared_ptr<const Mesh>& mesh, std::size_t targetTriangles);
    // The stand-in of `mesh` at that target if its build has ended, else a null mesh.
    [[nodiscard]] Built ready(const std::shared_ptr<const Mesh>& mesh,
                              std::size_t targetTriangles) const;
    // Waits for every build under way (render --moving draws the moving frame only then).
    void waitAll() const;
    // Seconds since the build of that stand-in started while it runs; 0 when it is not running.
    [[nodiscard]] double buildingSeconds(const std::shared_ptr<const Mesh>& mesh,
                                         std::size_t targetTriangles) const;
    // Drops the entries of meshes that are gone and whose builds have ended.
    void dropDead();

  private:
    struct Entry {
        std::weak_ptr<const Mesh> owner;
        const Mesh* key = nullptr;
        std::size_t target = 0;
        std::chrono::steady_clock::time_point started;
        std::future<Built> pending;
        // Filled from `pending` once it is ready (read by const lookups: a cache).
        Built result;
        bool done = false;
        std::jthread worker;
    };

    [[nodiscard]] Entry* find(const std::shared_ptr<const Mesh>& mesh,
                              std::size_t targetTriangles) const;
    // Moves a finished build's result into its entry.
    static void collect(Entry& entry);

    mutable std::list<Entry> entries_;
};

}  // namespace igstudio
