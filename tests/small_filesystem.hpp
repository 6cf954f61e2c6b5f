#pragma once

// A small, real filesystem for the fault tests: a tmpfs mounted in a mount namespace of the test
// process's own (nothing outside it sees the mount; without root a user namespace is made
// first), so a write can run out of space for real. Where the machine allows neither, the test
// skips, saying why.
#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace igstudio::test {

class SmallFilesystem {
  public:
    SmallFilesystem(const std::filesystem::path& folder, std::size_t bytes) : folder_(folder) {
        std::filesystem::create_directories(folder_);
        if (!enterOwnMountNamespace()) {
            return;
        }
        const std::string size = "size=" + std::to_string(bytes);
        if (mount("igstudio-faults", folder_.c_str(), "tmpfs", 0, size.c_str()) != 0) {
            reason_ = std::string("cannot mount a tmpfs: ") + std::strerror(errno);
            return;
        }
        mounted_ = true;
    }
    ~SmallFilesystem() {
        if (mounted_) {
            umount2(folder_.c_str(), MNT_DETACH);
        }
    }
    SmallFilesystem(const SmallFilesystem&) = delete;
    SmallFilesystem& operator=(const SmallFilesystem&) = delete;

    [[nodiscard]] bool mounted() const { return mounted_; }
    [[nodiscard]] const std::string& whyNot() const { return reason_; }

    // Fills the filesystem with the file `name` until `leave` bytes are free.
    void fillLeaving(const std::string& name, std::size_t leave) const {
        struct statvfs info {};
        statvfs(folder_.c_str(), &info);
        const std::size_t free = static_cast<std::size_t>(info.f_bavail) * info.f_frsize;
        const std::size_t fill = free > leave ? (free - leave) / 4096 * 4096 : 0;
        std::ofstream(folder_ / name, std::ios::binary) << std::string(fill, 'f');
    }

  private:
    bool enterOwnMountNamespace() {
        if (unshare(CLONE_NEWNS) != 0) {
            const uid_t user = geteuid();
            const gid_t group = getegid();
            if (unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0) {
                reason_ = std::string("cannot make a mount namespace: ") + std::strerror(errno);
                return false;
            }
            std::ofstream("/proc/self/setgroups") << "deny";
            std::ofstream("/proc/self/uid_map") << "0 " << user << " 1";
            std::ofstream("/proc/self/gid_map") << "0 " << group << " 1";
        }
        // Mounts made here must not reach the rest of the machine.
        if (mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
            reason_ = std::string("cannot make the mounts private: ") + std::strerror(errno);
            return false;
        }
        return true;
    }

    std::filesystem::path folder_;
    bool mounted_ = false;
    std::string reason_;
};

}  // namespace igstudio::test
