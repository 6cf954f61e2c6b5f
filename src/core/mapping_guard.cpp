#include "core/mapping_guard.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>

namespace igstudio {
namespace {

struct GuardSlot {
    std::atomic<std::uintptr_t> begin{0};
    std::atomic<std::uintptr_t> end{0};
    std::atomic<bool> faulted{false};
    std::atomic<bool> taken{false};
};

// A signal handler can only reach static state, so the guarded ranges live here, lock-free:
// the handler may run on any thread while another registers or removes a range.
struct GuardTable {
    std::array<GuardSlot, 64> slots;
    std::atomic<std::uintptr_t> pageSize{4096};
    struct sigaction previous {};
    std::once_flag installed;
};

GuardTable& table() {
    static GuardTable instance;
    return instance;
}

void onBusError(int signal, siginfo_t* info, void* context) {
    GuardTable& guards = table();
    const auto address = reinterpret_cast<std::uintptr_t>(info->si_addr);
    for (GuardSlot& slot : guards.slots) {
        const std::uintptr_t begin = slot.begin.load();
        const std::uintptr_t end = slot.end.load();
        if (address >= begin && address < end) {
            const std::uintptr_t page = address & ~(guards.pageSize.load() - 1);
            // Zeros from the faulting page to the end of the range; the read is retried there.
            if (mmap(reinterpret_cast<void*>(page), end - page, PROT_READ,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0) != MAP_FAILED) {
                slot.faulted.store(true);
                return;
            }
        }
    }
    // Not a guarded mapping: whatever handled SIGBUS before does, or the default kills.
    const struct sigaction& previous = guards.previous;
    if ((previous.sa_flags & SA_SIGINFO) != 0 && previous.sa_sigaction != nullptr) {
        previous.sa_sigaction(signal, info, context);
        return;
    }
    if (previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN &&
        previous.sa_handler != nullptr) {
        previous.sa_handler(signal);
        return;
    }
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    sigaction(SIGBUS, &fallback, nullptr);
}

void installHandler() {
    GuardTable& guards = table();
    guards.pageSize.store(static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE)));
    struct sigaction action {};
    action.sa_sigaction = onBusError;
    action.sa_flags = SA_SIGINFO | SA_NODEFER;
    sigemptyset(&action.sa_mask);
    sigaction(SIGBUS, &action, &guards.previous);
}

}  // namespace

MappingGuard::MappingGuard(const void* begin, std::size_t size) {
    GuardTable& guards = table();
    std::call_once(guards.installed, installHandler);
    for (std::size_t i = 0; i < guards.slots.size(); ++i) {
        GuardSlot& slot = guards.slots[i];
        bool expected = false;
        if (slot.taken.compare_exchange_strong(expected, true)) {
            slot.faulted.store(false);
            slot.begin.store(reinterpret_cast<std::uintptr_t>(begin));
            slot.end.store(reinterpret_cast<std::uintptr_t>(begin) + size);
            slot_ = static_cast<int>(i);
            return;
        }
    }
}

MappingGuard::~MappingGuard() {
    if (slot_ >= 0) {
        GuardSlot& slot = table().slots[static_cast<std::size_t>(slot_)];
        slot.end.store(0);
        slot.begin.store(0);
        slot.taken.store(false);
    }
}

bool MappingGuard::faulted() const {
    return slot_ >= 0 && table().slots[static_cast<std::size_t>(slot_)].faulted.load();
}

}  // namespace igstudio
