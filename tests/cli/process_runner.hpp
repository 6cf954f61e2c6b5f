#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace igstudio::cli {

// How a child process ended and what it printed.
struct ProcessResult {
    bool exited = false;  // ended through exit(); otherwise killed by a signal
    int exitCode = -1;
    int signal = 0;
    bool coreDumped = false;
    std::string out;
    std::string err;
};

// Runs `program` with `args`, stdout and stderr captured. `addressSpaceLimitBytes` caps the
// child's virtual memory (RLIMIT_AS), so an input that makes it allocate more fails instead of
// thrashing; sanitizer builds, which reserve terabytes of shadow memory, cap the allocator
// instead. Sanitizer reports in the child exit with kSanitizerExitCode, never 1 or 2.
[[nodiscard]] ProcessResult runProcess(const std::string& program,
                                       const std::vector<std::string>& args,
                                       std::optional<long long> addressSpaceLimitBytes = {});

// More control over the child, for the fault tests.
struct ProcessOptions {
    std::optional<long long> addressSpaceLimitBytes;
    std::optional<long long> fileSizeLimitBytes;  // RLIMIT_FSIZE
    // The child's standard input: these bytes, then `stdinFiller` over and over until the
    // child stops reading (an endless pipe), from a feeder process of its own.
    std::string stdinPrefix;
    std::string stdinFiller;
    std::vector<std::pair<std::string, std::string>> environment;  // set in the child
    bool asNobodyIfRoot = false;  // run as the user nobody when the tests run as root
    // Called with the child's pid once it runs, before it is waited for (to signal it).
    std::function<void(pid_t)> whileRunning;
};
[[nodiscard]] ProcessResult runProcess(const std::string& program,
                                       const std::vector<std::string>& args,
                                       const ProcessOptions& options);

inline constexpr int kSanitizerExitCode = 86;
// The child could not run the program as the user nobody (asNobodyIfRoot): it could not become
// nobody, or nobody cannot reach the program (a folder above it is private to root, as
// `mktemp -d` makes its folders).
inline constexpr int kCannotDropRoot = 77;

}  // namespace igstudio::cli
