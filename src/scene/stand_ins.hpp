#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio {

// The one queue on which the simplified stand-ins of big meshes are built: one worker thread,
// started with the first build, so that no frame waits for a stand-in and no number of requests
// starts more threads. A stand-in is kept in its mesh's cache (core/mesh_cache.hpp), so it is
// found by the mesh itself and goes with it. The queue holds only what was wanted last: a build
// no longer wanted is dropped from the queue, or asked to stop if it is running, and once a
// wanted stand-in is built, its mesh's stand-ins of other sizes are dropped. A smaller stand-in
// is made from the smallest bigger one kept (the usual chain of levels of detail: a bigger
// array's from the smaller array's) rather than from the full mesh.
class StandIns {
  public:
    struct Built {
        std::shared_ptr<const Mesh> mesh;
        // See StandInLevel::cullsBackFaces.
        bool cullsBackFaces = false;
    };
    struct Wanted {
        std::shared_ptr<const Mesh> mesh;
        std::size_t target = 0;  // about this many triangles (core/stand_in.hpp)
    };

    StandIns() = default;
    ~StandIns();
    StandIns(const StandIns&) = delete;
    StandIns& operator=(const StandIns&) = delete;

    // Makes `wanted` all that is wanted: each stand-in not built yet is queued (once), and the
    // builds of anything else are given up.
    void want(const std::vector<Wanted>& wanted);
    // The stand-in of `mesh` at that target if it has been built, else a null mesh. Never waits.
    [[nodiscard]] static Built ready(const std::shared_ptr<const Mesh>& mesh,
                                     std::size_t targetTriangles);
    // Waits until nothing is queued or building (render --moving draws its frame only then).
    void waitAll();
    // Seconds since that stand-in was wanted while it is queued or building; 0 otherwise.
    [[nodiscard]] double buildingSeconds(const std::shared_ptr<const Mesh>& mesh,
                                         std::size_t targetTriangles) const;

  private:
    struct Job {
        std::shared_ptr<const Mesh> mesh;
        std::size_t target = 0;
        std::chrono::steady_clock::time_point wanted;
        std::stop_source cancel;
    };
    // What is known of the job being built; not its mesh, which the build lets go of first.
    struct Running {
        std::weak_ptr<const Mesh> mesh;
        std::size_t target = 0;
        std::chrono::steady_clock::time_point wanted;
        std::stop_source cancel;
    };

    void work(const std::stop_token& stop);
    static void build(const Job& job);

    mutable std::mutex mutex_;
    std::condition_variable_any changed_;
    std::deque<Job> queue_;
    std::optional<Running> running_;
    std::jthread worker_;  // last: stopped and joined before the rest is destroyed
};

}  // namespace igstudio
