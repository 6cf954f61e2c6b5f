#include "core/ply/ply_mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "core/load_error.hpp"
#include "core/mapping_guard.hpp"
#include "core/ply/ply_stream.hpp"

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
        name_ = file.string();
        guard_ = std::make_unique<MappingGuard>(data_, size_);
        return;
    }
    PlyStreamBytes stream = readPlyStream(fd.get(), file.string());
    copy_ = std::move(stream.bytes);
    warnings_ = std::move(stream.warnings);
    data_ = copy_.data();
    size_ = copy_.size();
}

void MappedFile::checkUnchanged() const {
    if (descriptor_ < 0) {
        return;
    }
    struct stat info {};
    const bool shrank =
        fstat(descriptor_, &info) == 0 && static_cast<std::size_t>(info.st_size) < size_;
    if (shrank || guard_->faulted()) {
        throw LoadError(name_ + ": the file changed while it was read (" + std::to_string(size_) +
                        " bytes when opened, " + std::to_string(info.st_size) +
                        " now); nothing was loaded, open it again");
    }
}

MappedFile::~MappedFile() {
    guard_.reset();
    if (descriptor_ >= 0) {
        munmap(const_cast<char*>(data_), size_);
        close(descriptor_);
    }
}

}  // namespace igstudio
