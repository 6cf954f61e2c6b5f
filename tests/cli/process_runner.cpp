#include "process_runner.hpp"

#include <fcntl.h>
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

[[noreturn]] void runChild(const std::string& program, const std::vector<std::string>& args,
                           std::optional<long long> limit, int outFd, int errFd) {
    dup2(outFd, STDOUT_FILENO);
    dup2(errFd, STDERR_FILENO);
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
    char outName[] = "/tmp/igstudio-cli-out-XXXXXX";
    char errName[] = "/tmp/igstudio-cli-err-XXXXXX";
    const int outFd = mkstemp(outName);
    const int errFd = mkstemp(errName);
    if (outFd < 0 || errFd < 0) {
        throw std::runtime_error("cannot create the capture files");
    }
    const pid_t child = fork();
    if (child < 0) {
        throw std::runtime_error("fork failed");
    }
    if (child == 0) {
        runChild(program, args, addressSpaceLimitBytes, outFd, errFd);
    }
    close(outFd);
    close(errFd);
    int status = 0;
    while (waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) {
            throw std::runtime_error("waitpid failed");
        }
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
