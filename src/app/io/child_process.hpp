#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace igstudio {

// A program igstudio runs (Graphviz's dot, ffmpeg): found on the PATH and started without a
// shell, fed through a pipe on its standard input. Its standard output is a pipe that
// readOutput() drains, or /dev/null; its standard error goes to `errorFd` (-1: igstudio's own).
// The child starts with SIGPIPE at its default, whatever igstudio does with it. Destroyed while
// it runs, the child is terminated and waited for, so it never outlives the command.
class ChildProcess {
  public:
    // Throws std::system_error with posix_spawnp's error (ENOENT: not on the PATH).
    ChildProcess(std::vector<std::string> argv, bool captureOutput, int errorFd = -1);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // All of `size` bytes on the child's standard input. False, with errno set, when the child
    // stopped reading (EPIPE: SIGPIPE is ignored while writing, so it never kills igstudio).
    bool write(const void* data, std::size_t size);
    // The end of the input: the child sees end of file.
    void closeInput();
    // Everything the child writes on its standard output, until it closes it.
    [[nodiscard]] std::string readOutput();
    // Closes the input and waits for the child to end (interrupted waits retried); its status
    // as waitpid gives it, or -1 when it was already waited for.
    int wait();
    // SIGTERM, then wait().
    void terminate();

  private:
    pid_t pid_ = -1;
    int input_ = -1;
    int output_ = -1;
};

}  // namespace igstudio
