#include "app/io/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

extern char** environ;  // NOLINT: POSIX gives the environment only this way

namespace igstudio {
namespace {

// SIGPIPE ignored while it lives: a child that dies early makes write() fail with EPIPE
// instead of killing igstudio.
class IgnoredSigpipe {
  public:
    IgnoredSigpipe() {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        sigaction(SIGPIPE, &ignore, &previous_);
    }
    ~IgnoredSigpipe() { sigaction(SIGPIPE, &previous_, nullptr); }
    IgnoredSigpipe(const IgnoredSigpipe&) = delete;
    IgnoredSigpipe& operator=(const IgnoredSigpipe&) = delete;

  private:
    struct sigaction previous_ {};
};

void closeEnd(int& fd) {
    if (fd >= 0) {
        close(fd);
        fd = -1;
    }
}

// The spawn's file actions and attributes, released however the spawn ends.
class SpawnSetup {
  public:
    SpawnSetup() {
        posix_spawn_file_actions_init(&actions);
        posix_spawnattr_init(&attributes);
        sigset_t defaults;
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGPIPE);
        posix_spawnattr_setsigdefault(&attributes, &defaults);
        posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attributes);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;

    posix_spawn_file_actions_t actions{};
    posix_spawnattr_t attributes{};
};

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, bool captureOutput, int errorFd) {
    int input[2] = {-1, -1};
    int output[2] = {-1, -1};
    if (pipe2(input, O_CLOEXEC) != 0 || (captureOutput && pipe2(output, O_CLOEXEC) != 0)) {
        const int error = errno;
        closeEnd(input[0]);
        closeEnd(input[1]);
        throw std::system_error(error, std::generic_category());
    }
    SpawnSetup setup;
    posix_spawn_file_actions_adddup2(&setup.actions, input[0], STDIN_FILENO);
    if (captureOutput) {
        posix_spawn_file_actions_adddup2(&setup.actions, output[1], STDOUT_FILENO);
    } else {
        posix_spawn_file_actions_addopen(&setup.actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    }
    if (errorFd >= 0) {
        posix_spawn_file_actions_adddup2(&setup.actions, errorFd, STDERR_FILENO);
    }
    std::vector<char*> words;
    for (std::string& word : argv) {
        words.push_back(word.data());
    }
    words.push_back(nullptr);
    const int spawned =
        posix_spawnp(&pid_, words[0], &setup.actions, &setup.attributes, words.data(), environ);
    closeEnd(input[0]);
    closeEnd(output[1]);
    input_ = input[1];
    output_ = output[0];
    if (spawned != 0) {
        pid_ = -1;
        closeEnd(input_);
        closeEnd(output_);
        throw std::system_error(spawned, std::generic_category());
    }
}

ChildProcess::~ChildProcess() {
    terminate();
}

bool ChildProcess::write(const void* data, std::size_t size) {
    const IgnoredSigpipe quiet;
    const auto* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t written = ::write(input_, bytes, size);
        if (written < 0 && errno == EINTR) {
            continue;
        }
        if (written <= 0) {
            return false;
        }
        bytes += written;
        size -= static_cast<std::size_t>(written);
    }
    return true;
}

void ChildProcess::closeInput() {
    closeEnd(input_);
}

std::string ChildProcess::readOutput() {
    std::string bytes;
    char block[65536];
    while (output_ >= 0) {
        const ssize_t got = read(output_, block, sizeof(block));
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            closeEnd(output_);
            break;
        }
        bytes.append(block, static_cast<std::size_t>(got));
    }
    return bytes;
}

int ChildProcess::wait() {
    closeInput();
    closeEnd(output_);
    if (pid_ < 0) {
        return -1;
    }
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0) {
        if (errno != EINTR) {
            status = -1;
            break;
        }
    }
    pid_ = -1;
    return status;
}

void ChildProcess::terminate() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
    }
    static_cast<void>(wait());
}

}  // namespace igstudio
