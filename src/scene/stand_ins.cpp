#include "scene/stand_ins.hpp"

#include "core/stand_in.hpp"
#include "core/topology.hpp"

namespace igstudio {

StandIns::~StandIns() {
    // Each entry's jthread joins as the list goes; nothing else refers to the workers.
    entries_.clear();
}

StandIns::Entry* StandIns::find(const std::shared_ptr<const Mesh>& mesh,
                                std::size_t targetTriangles) const {
    for (Entry& entry : entries_) {
        // A pointer can be reused by a new Mesh after the old one died: the owner tells.
        if (entry.key == mesh.get() && entry.target == targetTriangles &&
            entry.owner.lock() == mesh) {
            return &entry;
        }
    }
    return nullptr;
}

void StandIns::collect(Entry& entry) {
    if (entry.done ||
        entry.pending.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        return;
    }
    entry.result = entry.pending.get();
    entry.done = true;
    entry.worker.join();
}

void StandIns::request(const std::shared_ptr<const Mesh>& mesh, std::size_t targetTriangles) {
    if (!mesh || find(mesh, targetTriangles) != nullptr) {
        return;
    }
    dropDead();
    Entry& entry = entries_.emplace_back();
    entry.owner = mesh;
    entry.key = mesh.get();
    entry.target = targetTriangles;
    entry.started = std::chrono::steady_clock::now();
    std::promise<Built> promise;
    entry.pending = promise.get_future();
    entry.worker =
        std::jthread([source = mesh, targetTriangles, promise = std::move(promise)]() mutable {
            // A stand-in that cannot be built (out of memory) is no stand-in: the full mesh is
            // drawn.
            Built built;
            try {
                // The original's topology on the second core while this one simplifies.
                auto closed = std::async(std::launch::async, [&source] {
                    return isClosedAndFacingOutward(*source, std::stop_token()).value_or(false);
                });
                built.mesh = std::make_shared<const Mesh>(buildStandIn(*source, targetTriangles));
                built.cullsBackFaces = closed.get();
            } catch (const std::exception&) {
                built = Built{};
            }
            // The mesh is let go before the result is handed over, so a mesh replaced during the
            // build is freed now and its entry found dead.
            source.reset();
            promise.set_value(std::move(built));
        });
}

StandIns::Built StandIns::ready(const std::shared_ptr<const Mesh>& mesh,
                                std::size_t targetTriangles) const {
    Entry* entry = find(mesh, targetTriangles);
    if (entry == nullptr) {
        return {};
    }
    collect(*entry);
    return entry->result;
}

void StandIns::waitAll() const {
    for (Entry& entry : entries_) {
        if (!entry.done) {
            entry.pending.wait();
            collect(entry);
        }
    }
}

double StandIns::buildingSeconds(const std::shared_ptr<const Mesh>& mesh,
                                 std::size_t targetTriangles) const {
    Entry* entry = find(mesh, targetTriangles);
    if (entry == nullptr) {
        return 0.0;
    }
    collect(*entry);
    if (entry->done) {
        return 0.0;
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - entry->started).count();
}

void StandIns::dropDead() {
    for (Entry& entry : entries_) {
        collect(entry);
    }
    entries_.remove_if([](const Entry& entry) { return entry.done && entry.owner.expired(); });
}

}  // namespace igstudio
