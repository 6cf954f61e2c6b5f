#include "process_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace igstudio::cli {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

std::string readAll(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Later sanitizer flags override earlier ones, so the caller's settings (suppressions) stay.
void appendOption(const char* variable, const std::string& options) {
    const char* current = std::getenv(variable);
    const std::string value =
        current != nullptr && *current != '\0' ? std::string(current) + ":" + options : options;
    setenv(variable, value.c_str(), 1);
}

// A process that writes `prefix`, then `filler` until the reader goes away.
pid_t startFeeder(const std::string& prefix, const std::string& filler, int& readEnd) {
    int ends[2];
    if (pipe(ends) != 0) {
        throw std::runtime_error("pipe failed");
    }
    const pid_t feeder = fork();
    if (feeder < 0) {
        throw std::runtime_error("fork failed");
    }
    if (feeder == 0) {
        close(ends[0]);
        signal(SIGPIPE, SIG_DFL);
        const auto writeAll = [&](const std::string& bytes) {
            for (std::size_t done = 0; done < bytes.size();) {
                const ssize_t wrote = write(ends[1], bytes.data() + done, bytes.size() - done);
                if (wrote < 0) {
                    _exit(0);
                }
                done += static_cast<std::size_t>(wrote);
            }
        };
        writeAll(prefix);
        while (!filler.empty()) {
            writeAll(filler);
        }
        _exit(0);
    }
    close(ends[1]);
    readEnd = ends[0];
    return feeder;
}

[[noreturn]] void runChild(const std::string& program, const std::vector<std::string>& args,
                           const ProcessOptions& options, int inFd, int outFd, int errFd) {
    if (inFd >= 0) {
        dup2(inFd, STDIN_FILENO);
    }
    dup2(outFd, STDOUT_FILENO);
    dup2(errFd, STDERR_FILENO);
    for (const auto& [name, value] : options.environment) {
        setenv(name.c_str(), value.c_str(), 1);
    }
    if (options.fileSizeLimitBytes) {
        const rlimit cap{static_cast<rlim_t>(*options.fileSizeLimitBytes),
                         static_cast<rlim_t>(*options.fileSizeLimitBytes)};
        setrlimit(RLIMIT_FSIZE, &cap);
    }
    if (options.asNobodyIfRoot && geteuid() == 0 &&
        (setgid(65534) != 0 || setuid(65534) != 0 || access(program.c_str(), X_OK) != 0)) {
        _exit(kCannotDropRoot);
    }
    const std::optional<long long> limit = options.addressSpaceLimitBytes;
    const std::string exitCode = "exitcode=" + std::to_string(kSanitizerExitCode);
    appendOption("ASAN_OPTIONS", exitCode);
    appendOption("UBSAN_OPTIONS", exitCode + ":halt_on_error=1");
    if (limit) {
        if (kSanitized) {
            appendOption("ASAN_OPTIONS", "max_allocation_size_mb=" + std::to_string(*limit >> 20) +
                                             ":allocator_may_return_null=0");
        } else {
            const rlimit cap{static_cast<rlim_t>(*limit), static_cast<rlim_t>(*limit)};
            setrlimit(RLIMIT_AS, &cap);
        }
    }
    // A crash must show as a signal, not leave a core file in the test directory.
    const rlimit noCore{0, 0};
    setrlimit(RLIMIT_CORE, &noCore);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& arg : args) {
        argv.push_back(const_cast<char*>(arg.c_str()));
    }
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
}

}  // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         std::optional<long long> addressSpaceLimitBytes) {
    ProcessOptions options;
    options.addressSpaceLimitBytes = addressSpaceLimitBytes;
    return runProcess(program, args, options);
}

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const ProcessOptions& options) {
    char outName[] = "/tmp/igstudio-cli-out-XXXXXX";
    char errName[] = "/tmp/igstudio-cli-err-XXXXXX";
    const int outFd = mkstemp(outName);
    const int errFd = mkstemp(errName);
    if (outFd < 0 || errFd < 0) {
        throw std::runtime_error("cannot create the capture files");
    }
    int inFd = -1;
    const bool feeding = !options.stdinPrefix.empty() || !options.stdinFiller.empty();
    const pid_t feeder =
        feeding ? startFeeder(options.stdinPrefix, options.stdinFiller, inFd) : pid_t{-1};
    const pid_t child = fork();
    if (child < 0) {
        throw std::runtime_error("fork failed");
    }
    if (child == 0) {
        runChild(program, args, options, inFd, outFd, errFd);
    }
    close(outFd);
    close(errFd);
    if (inFd >= 0) {
        close(inFd);
    }
    if (options.whileRunning) {
        options.whileRunning(child);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) {
            throw std::runtime_error("waitpid failed");
        }
    }
    if (feeder > 0) {
        kill(feeder, SIGKILL);
        waitpid(feeder, nullptr, 0);
    }
    ProcessResult result;
    result.exited = WIFEXITED(status);
    result.exitCode = result.exited ? WEXITSTATUS(status) : -1;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    result.coreDumped = WIFSIGNALED(status) && WCOREDUMP(status);
    result.out = readAll(outName);
    result.err = readAll(errName);
    std::remove(outName);
    std::remove(errName);
    return result;
}

}  // namespace igstudio::cli
