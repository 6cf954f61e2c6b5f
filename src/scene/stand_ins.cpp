#include "scene/stand_ins.hpp"

#include <algorithm>
#include <future>
#include <system_error>
#include <utility>

#include "core/mesh_cache.hpp"
#include "core/stand_in.hpp"

namespace igstudio {

namespace {

bool isWanted(const std::vector<StandIns::Wanted>& wanted, const Mesh* mesh, std::size_t target) {
    return std::any_of(wanted.begin(), wanted.end(), [&](const StandIns::Wanted& one) {
        return one.mesh.get() == mesh && one.target == target;
    });
}

}  // namespace

StandIns::~StandIns() {
    const std::lock_guard lock(mutex_);
    queue_.clear();
    // meshoptimizer cannot be interrupted: the build under way stops at its next check, and the
    // worker's join below waits for it (at most the ~2 s of one big build).
    if (running_) {
        running_->cancel.request_stop();
    }
}

void StandIns::want(const std::vector<Wanted>& wanted) {
    std::vector<Job> dropped;  // freed outside the lock: a job may hold the last reference
    bool queued = false;
    {
        const std::lock_guard lock(mutex_);
        for (Job& job : queue_) {
            if (!isWanted(wanted, job.mesh.get(), job.target)) {
                dropped.push_back(std::move(job));
            }
        }
        std::erase_if(queue_, [](const Job& job) { return job.mesh == nullptr; });
        const std::shared_ptr<const Mesh> building = running_ ? running_->mesh.lock() : nullptr;
        if (running_ && !isWanted(wanted, building.get(), running_->target)) {
            running_->cancel.request_stop();
        }
        for (const Wanted& one : wanted) {
            if (!one.mesh) {
                continue;
            }
            MeshCache& cache = one.mesh->derived();
            if (cache.standIn(one.target)) {
                cache.dropStandInsExcept(one.target);
                continue;
            }
            const bool isBuilding = building == one.mesh && running_->target == one.target &&
                                    !running_->cancel.stop_requested();
            const bool isQueued = std::any_of(queue_.begin(), queue_.end(), [&one](const Job& job) {
                return job.mesh == one.mesh && job.target == one.target;
            });
            if (!isBuilding && !isQueued) {
                queue_.push_back(Job{one.mesh, one.target, std::chrono::steady_clock::now(), {}});
                queued = true;
            }
        }
        if (queued && !worker_.joinable()) {
            try {
                worker_ = std::jthread([this](const std::stop_token& stop) { work(stop); });
            } catch (const std::system_error&) {
                // No thread to be had: the stand-ins are built here and now.
                while (!queue_.empty()) {
                    build(queue_.front());
                    queue_.pop_front();
                }
            }
        }
    }
    changed_.notify_all();
}

void StandIns::work(const std::stop_token& stop) {
    std::unique_lock lock(mutex_);
    while (changed_.wait(lock, stop, [this] { return !queue_.empty(); })) {
        Job job = std::move(queue_.front());
        queue_.pop_front();
        running_ = Running{job.mesh, job.target, job.wanted, job.cancel};
        lock.unlock();
        build(job);
        // The mesh is let go before the build counts as ended, so a mesh replaced during the
        // build is freed now.
        job = Job{};
        lock.lock();
        running_.reset();
        changed_.notify_all();
    }
}

void StandIns::build(const Job& job) {
    const Mesh& mesh = *job.mesh;
    MeshCache& cache = mesh.derived();
    const std::stop_token stop = job.cancel.get_token();
    if (cache.standIn(job.target) || stop.stop_requested()) {
        return;
    }
    // From the smallest stand-in kept that is bigger than the target (the one of the array
    // size shown before, as a chain of levels of detail is made), else from the mesh itself.
    std::shared_ptr<const Mesh> source;
    for (const StandInLevel& level : cache.standIns()) {
        if (level.mesh && level.mesh->triangleCount() > job.target) {
            source = level.mesh;
            break;
        }
    }
    try {
        // The original's topology on the second core while this one simplifies.
        auto closed = std::async(std::launch::async, [&cache, &mesh, &stop] {
            return cache.closedAndFacingOutward(mesh, stop);
        });
        Mesh standIn = buildStandIn(source ? *source : mesh, job.target);
        const std::optional<bool> culls = closed.get();
        if (!culls || stop.stop_requested()) {
            return;  // given up: nothing is kept
        }
        cache.keepStandIn(
            StandInLevel{job.target, std::make_shared<const Mesh>(std::move(standIn)), *culls});
    } catch (const std::exception&) {
        // A stand-in that cannot be built (out of memory) is no stand-in: the full mesh is
        // drawn, and the build is not tried again.
        cache.keepStandIn(StandInLevel{job.target, nullptr, false});
    }
    cache.dropStandInsExcept(job.target);
}

StandIns::Built StandIns::ready(const std::shared_ptr<const Mesh>& mesh,
                                std::size_t targetTriangles) {
    if (!mesh) {
        return {};
    }
    const std::optional<StandInLevel> level = mesh->derived().standIn(targetTriangles);
    return level ? Built{level->mesh, level->cullsBackFaces} : Built{};
}

void StandIns::waitAll() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return queue_.empty() && !running_; });
}

double StandIns::buildingSeconds(const std::shared_ptr<const Mesh>& mesh,
                                 std::size_t targetTriangles) const {
    const std::lock_guard lock(mutex_);
    std::optional<std::chrono::steady_clock::time_point> wanted;
    if (running_ && running_->target == targetTriangles && running_->mesh.lock() == mesh) {
        wanted = running_->wanted;
    }
    for (const Job& job : queue_) {
        if (job.mesh == mesh && job.target == targetTriangles) {
            wanted = job.wanted;
        }
    }
    if (!mesh || !wanted) {
        return 0.0;
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - *wanted).count();
}

}  // namespace igstudio
