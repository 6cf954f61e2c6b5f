// Loses one allocation on purpose: the sanitizer suite runs this to show that its options still
// let LeakSanitizer report leaks (see the Makefile's SANITIZER_ENV).
#include <cstdlib>

namespace {
// Volatile, so that the compiler can neither drop the allocation nor keep the pointer anywhere
// LeakSanitizer would find it.
void* volatile lastAllocation = nullptr;
} // namespace

int main() {
    lastAllocation = std::malloc(4096);
    lastAllocation = nullptr;
    return 0;
}
