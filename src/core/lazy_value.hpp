#pragma once

#include <condition_variable>
#include <mutex>
#include <optional>
#include <stop_token>
#include <utility>

namespace igstudio {

// A value computed once, by the first thread that asks for it, and then handed to every
// caller. Callers that arrive while it is being computed wait for it rather than compute it
// again, unless their stop token is asked first. The computation may give none (it was
// stopped): nothing is kept, and the next caller computes it anew.
template <class T>
class LazyValue {
  public:
    template <class Make>
    std::optional<T> get(const std::stop_token& stop, const Make& make) {
        std::unique_lock lock(mutex_);
        if (!changed_.wait(lock, stop, [this] { return !computing_; })) {
            return std::nullopt;
        }
        if (value_) {
            return value_;
        }
        computing_ = true;
        lock.unlock();
        std::optional<T> made;
        try {
            made = make();
        } catch (...) {
            finish(lock, std::nullopt);
            throw;
        }
        finish(lock, made);
        return made;
    }

    // The value if it has been computed, without computing it.
    [[nodiscard]] std::optional<T> peek() const {
        const std::lock_guard lock(mutex_);
        return value_;
    }

  private:
    void finish(std::unique_lock<std::mutex>& lock, std::optional<T> made) {
        lock.lock();
        computing_ = false;
        value_ = std::move(made);
        changed_.notify_all();
    }

    mutable std::mutex mutex_;
    std::condition_variable_any changed_;
    bool computing_ = false;
    std::optional<T> value_;
};

}  // namespace igstudio
