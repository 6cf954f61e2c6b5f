#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace igstudio {

// The GLIBC_TUNABLES value that also asks glibc's malloc for transparent huge pages
// (glibc.malloc.hugetlb=1: it madvises the memory it maps), given the current value (null when
// unset). None when the value already sets glibc.malloc.hugetlb: the user's choice stands, and a
// process started with it is not started again.
[[nodiscard]] inline std::optional<std::string> tunablesWithHugePageMalloc(const char* current) {
    constexpr std::string_view kTunable = "glibc.malloc.hugetlb";
    const std::string_view existing = current != nullptr ? current : "";
    if (existing.find(kTunable) != std::string_view::npos) {
        return std::nullopt;
    }
    std::string value(existing);
    if (!value.empty()) {
        value += ':';
    }
    return value + std::string(kTunable) + "=1";
}

// Starts this program again (same arguments) with malloc on transparent huge pages, unless the
// environment already says how. Mesa's llvmpipe touches hundreds of MB of fresh memory in a big
// model's first frame, and this machine's kernel gives huge pages only where asked (madvise
// mode): with them a 4M-triangle first frame takes an eighth of the page faults
// (docs/performance.md). The tunable is read when a process starts, hence the restart; it
// happens before any library is loaded. Returns only if the restart was not needed or failed,
// and then everything runs as before.
void restartWithHugePageMalloc(char** argv);

}  // namespace igstudio
