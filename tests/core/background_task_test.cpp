#include "core/background_task.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace igstudio {
namespace {

TEST(BackgroundTask, AnEmptyTaskHasNothingAndWasNotStarted) {
    BackgroundTask<int> task;
    EXPECT_FALSE(task.started());
    EXPECT_FALSE(task.poll().has_value());
    EXPECT_FALSE(task.wait().has_value());
}

TEST(BackgroundTask, TheResultIsThereOnlyOnceTheWorkHasFinished) {
    std::mutex mutex;
    std::condition_variable released;
    bool release = false;
    BackgroundTask<int> task([&](const std::stop_token&) -> std::optional<int> {
        std::unique_lock lock(mutex);
        released.wait(lock, [&] { return release; });
        return 42;
    });
    EXPECT_TRUE(task.started());
    EXPECT_FALSE(task.poll().has_value());  // still held by the lock above
    {
        const std::lock_guard lock(mutex);
        release = true;
    }
    released.notify_one();
    EXPECT_EQ(task.wait(), std::optional<int>(42));
    EXPECT_EQ(task.poll(), std::optional<int>(42));
}

TEST(BackgroundTask, DestroyingItStopsWorkThatWatchesItsToken) {
    std::atomic<bool> started{false};
    std::atomic<bool> stopped{false};
    {
        BackgroundTask<int> task([&](const std::stop_token& stop) -> std::optional<int> {
            started = true;
            while (!stop.stop_requested()) {
                std::this_thread::yield();
            }
            stopped = true;
            return std::nullopt;
        });
        while (!started) {
            std::this_thread::yield();
        }
    }
    // Joined at destruction: the work saw the request and ended.
    EXPECT_TRUE(stopped);
}

TEST(BackgroundTask, WorkThatGivesUpLeavesNoResult) {
    BackgroundTask<int> task([](const std::stop_token&) { return std::optional<int>(); });
    EXPECT_FALSE(task.wait().has_value());
}

}  // namespace
}  // namespace igstudio
