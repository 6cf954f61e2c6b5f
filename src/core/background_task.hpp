#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <system_error>
#include <thread>
#include <utility>

namespace igstudio {

// One piece of work on a thread of its own, whose result the owner polls without ever waiting
// for it (a frame must not stall on derived data). Destroying the task asks the work to stop
// and joins it: the work should check its stop token now and then, and may return none when
// asked to stop. When no thread can be started, the work is done in the constructor.
template <class T>
class BackgroundTask {
  public:
    BackgroundTask() = default;

    explicit BackgroundTask(std::function<std::optional<T>(std::stop_token)> work)
        : shared_(std::make_shared<Shared>()) {
        const auto run = [shared = shared_](const auto& job, const std::stop_token& stop) {
            shared->value = job(stop);
            shared->done.store(true, std::memory_order_release);
        };
        try {
            thread_ = std::jthread([run, work](const std::stop_token& stop) { run(work, stop); });
        } catch (const std::system_error&) {
            run(work, std::stop_token());
        }
    }

    // Whether there is work (done or under way); false for a default-constructed task.
    [[nodiscard]] bool started() const { return shared_ != nullptr; }

    // The result, once the work has finished with one.
    [[nodiscard]] std::optional<T> poll() const {
        if (!shared_ || !shared_->done.load(std::memory_order_acquire)) {
            return std::nullopt;
        }
        return shared_->value;
    }

    // Blocks until the work has finished (tests, and callers that need the answer now).
    std::optional<T> wait() {
        if (thread_.joinable()) {
            thread_.join();
        }
        return poll();
    }

  private:
    struct Shared {
        std::atomic<bool> done{false};
        std::optional<T> value;
    };

    std::shared_ptr<Shared> shared_;
    std::jthread thread_;  // last: joined before the rest is destroyed
};

}  // namespace igstudio
