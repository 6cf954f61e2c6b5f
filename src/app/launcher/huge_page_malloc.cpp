#include "app/launcher/huge_page_malloc.hpp"

#include <unistd.h>

#include <cstdlib>

namespace igstudio {

void restartWithHugePageMalloc(char** argv) {
    const char* current = std::getenv("GLIBC_TUNABLES");
    const std::optional<std::string> original =
        current != nullptr ? std::optional<std::string>(current) : std::nullopt;
    const std::optional<std::string> tunables = tunablesWithHugePageMalloc(current);
    if (!tunables || setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) {
        return;
    }
    // /proc/self/exe is this very program whatever argv[0] says (a relative path, a symlink).
    execv("/proc/self/exe", argv);
    // Not restarted (no /proc, say): the environment goes back to what the user gave.
    if (original) {
        setenv("GLIBC_TUNABLES", original->c_str(), 1);
    } else {
        unsetenv("GLIBC_TUNABLES");
    }
}

}  // namespace igstudio
