#pragma once

#include <optional>
#include <string>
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

inline constexpr int kSanitizerExitCode = 86;

}  // namespace igstudio::cli
