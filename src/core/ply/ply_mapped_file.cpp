#include "core/ply/ply_mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/load_error.hpp"

namespace igstudio {
namespace {

class FileDescriptor {
  public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) {
            close(fd_);
        }
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    [[nodiscard]] int get() const { return fd_; }
    int release() {
        const int fd = fd_;
        fd_ = -1;
        return fd;
    }

  private:
    int fd_;
};

[[noreturn]] void failSystem(const std::filesystem::path& file, const char* what) {
    throw LoadError(file.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& file) {
    FileDescriptor fd(open(file.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) {
        failSystem(file, "cannot open");
    }
    struct stat info {};
    if (fstat(fd.get(), &info) != 0) {
        failSystem(file, "cannot stat");
    }
    if (S_ISDIR(info.st_mode)) {
        throw LoadError(file.string() + ": cannot open: it is a directory");
    }
    if (S_ISREG(info.st_mode)) {
        size_ = static_cast<std::size_t>(info.st_size);
        if (size_ == 0) {
            return;
        }
        // Not MAP_POPULATE: mapping the whole file up front would hold all of it in the
        // process's memory while the arrays parsed from it grow; pages are mapped as the
        // reader reaches them (the kernel maps 16 cached pages per fault) and discarded
        // behind it (ConsumedPages). WILLNEED starts reading a file that is not cached yet.
        void* address = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd.get(), 0);
        if (address == MAP_FAILED) {
            failSystem(file, "cannot map");
        }
        madvise(address, size_, MADV_WILLNEED);
        data_ = static_cast<const char*>(address);
        descriptor_ = fd.release();
        return;
    }
    constexpr std::size_t kBlock = std::size_t{1} << 20;
    for (;;) {
        const std::size_t used = copy_.size();
        copy_.resize(used + kBlock);
        const ssize_t got = read(fd.get(), copy_.data() + used, kBlock);
        if (got < 0) {
            if (errno == EINTR) {
                copy_.resize(used);
                continue;
            }
            failSystem(file, "cannot read");
        }
        copy_.resize(used + static_cast<std::size_t>(got));
        if (got == 0) {
            break;
        }
    }
    data_ = copy_.data();
    size_ = copy_.size();
}

MappedFile::~MappedFile() {
    if (descriptor_ >= 0) {
        munmap(const_cast<char*>(data_), size_);
        close(descriptor_);
    }
}

}  // namespace igstudio
