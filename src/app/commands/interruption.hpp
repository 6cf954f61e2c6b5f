#pragma once

#include <csignal>
#include <stdexcept>

namespace igstudio {

// Ctrl-C (SIGINT) and SIGTERM while a long command runs (`record`): instead of ending the
// process where it stands, which would leave the unfinished output's temporary file and a
// running ffmpeg, the signal is noted; the command stops at its next frame through
// throwIfRequested(), its writers clean up as the exception unwinds, and then
// endIfRequested() ends the process by the same signal, as the user asked. One per process at a
// time; the previous handlers come back when it goes.
class InterruptionWatch {
  public:
    InterruptionWatch();
    ~InterruptionWatch();
    InterruptionWatch(const InterruptionWatch&) = delete;
    InterruptionWatch& operator=(const InterruptionWatch&) = delete;

    struct Interrupted : std::runtime_error {
        Interrupted() : std::runtime_error("interrupted; nothing was written") {}
    };
    // Throws Interrupted once a signal came.
    void throwIfRequested() const;
    // After the cleanup: when a signal came, ends the process by it (the default action).
    void endIfRequested() const;

  private:
    struct sigaction previousInterrupt_ {};
    struct sigaction previousTerminate_ {};
};

}  // namespace igstudio
