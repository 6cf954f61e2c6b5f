#include "app/commands/interruption.hpp"

#include <csignal>

namespace igstudio {
namespace {

// A signal handler can only reach state like this: the one number it sets, read by the watch.
volatile std::sig_atomic_t receivedSignal = 0;

void noteSignal(int signal) {
    receivedSignal = signal;
}

}  // namespace

InterruptionWatch::InterruptionWatch() {
    receivedSignal = 0;
    struct sigaction note {};
    note.sa_handler = noteSignal;
    sigemptyset(&note.sa_mask);
    // A signal ignored from the start (a background job, nohup) stays ignored.
    sigaction(SIGINT, nullptr, &previousInterrupt_);
    sigaction(SIGTERM, nullptr, &previousTerminate_);
    if (previousInterrupt_.sa_handler != SIG_IGN) {
        sigaction(SIGINT, &note, nullptr);
    }
    if (previousTerminate_.sa_handler != SIG_IGN) {
        sigaction(SIGTERM, &note, nullptr);
    }
}

InterruptionWatch::~InterruptionWatch() {
    sigaction(SIGINT, &previousInterrupt_, nullptr);
    sigaction(SIGTERM, &previousTerminate_, nullptr);
}

void InterruptionWatch::throwIfRequested() const {
    if (receivedSignal != 0) {
        throw Interrupted();
    }
}

void InterruptionWatch::endIfRequested() const {
    const int signal = receivedSignal;
    if (signal == 0) {
        return;
    }
    struct sigaction byDefault {};
    byDefault.sa_handler = SIG_DFL;
    sigemptyset(&byDefault.sa_mask);
    sigaction(signal, &byDefault, nullptr);
    std::raise(signal);
}

}  // namespace igstudio
