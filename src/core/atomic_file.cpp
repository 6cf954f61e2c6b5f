#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "core/write_error.hpp"

namespace igstudio {
namespace {

// A replaced file keeps its permissions; a new one gets what open(2) would have given it
// (mkstemp makes files private).
mode_t modeForTarget(const std::filesystem::path& target) {
    struct stat info {};
    if (stat(target.c_str(), &info) == 0 && S_ISREG(info.st_mode)) {
        return info.st_mode & 07777;
    }
    const mode_t mask = umask(0);
    umask(mask);
    return 0666 & ~mask;
}

// A stream buffer that hands full blocks to an AtomicFileWriter.
class WriterBuffer : public std::streambuf {
  public:
    explicit WriterBuffer(AtomicFileWriter& writer) : writer_(writer), block_(1U << 16U) {
        setp(block_.data(), block_.data() + block_.size());
    }

    void flushBlock() {
        writer_.write(pbase(), static_cast<std::size_t>(pptr() - pbase()));
        setp(block_.data(), block_.data() + block_.size());
    }

  protected:
    int_type overflow(int_type c) override {
        flushBlock();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override {
        flushBlock();
        return 0;
    }

  private:
    AtomicFileWriter& writer_;
    std::vector<char> block_;
};

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::filesystem::path target) : target_(std::move(target)) {
    std::error_code ignored;
    const auto status = std::filesystem::status(target_, ignored);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
        !std::filesystem::is_directory(status)) {
        // A pipe or a device (-o /dev/stdout) cannot be replaced: it is written in place.
        fd_ = open(target_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0) {
            fail(errno);
        }
        return;
    }
    if (std::filesystem::is_directory(status)) {
        // No file can be renamed over it: say so before anything is written, so that files
        // written together (writeFilesAtomically) fail before the first replaces its target.
        fail(EISDIR);
    }
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(target_, ignored))) {
        // Replace the file the link points to, not the link.
        target_ = std::filesystem::weakly_canonical(target_, ignored);
    }
    const std::filesystem::path folder =
        target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
    // Hidden and named after the target, so a leftover from a power cut says what it was.
    std::string name(".");
    name += target_.filename().string();
    name += ".XXXXXX";
    std::string pattern = (folder / name).string();
    fd_ = mkostemp(pattern.data(), O_CLOEXEC);
    if (fd_ < 0) {
        fail(errno);
    }
    temporary_ = pattern;
}

AtomicFileWriter::~AtomicFileWriter() {
    discard();
}

void AtomicFileWriter::discard() noexcept {
    if (fd_ >= 0) {
        close(fd_);
        fd_ = -1;
    }
    if (!temporary_.empty()) {
        unlink(temporary_.c_str());
        temporary_.clear();
    }
}

void AtomicFileWriter::fail(int error) const {
    throw WriteError(target_.string() + ": cannot write: " + std::strerror(error));
}

void AtomicFileWriter::write(const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t written = ::write(fd_, data, size);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            fail(errno);
        }
        data += written;
        size -= static_cast<std::size_t>(written);
    }
}

void AtomicFileWriter::complete() {
    if (fd_ < 0) {
        return;
    }
    if (!temporary_.empty() && (fchmod(fd_, modeForTarget(target_)) != 0 || fsync(fd_) != 0)) {
        fail(errno);
    }
    const int closed = close(fd_);
    fd_ = -1;
    if (closed != 0) {
        fail(errno);
    }
}

void AtomicFileWriter::commit() {
    complete();
    if (temporary_.empty()) {
        return;
    }
    if (rename(temporary_.c_str(), target_.c_str()) != 0) {
        fail(errno);
    }
    temporary_.clear();
    // The rename is only durable once the folder's entry is on disk; a folder that cannot be
    // synced (some network file systems) still holds the complete file, so this is best effort.
    const std::filesystem::path folder =
        target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
    const int folderFd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folderFd >= 0) {
        fsync(folderFd);
        close(folderFd);
    }
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes) {
    AtomicFileWriter writer(file);
    writer.write(bytes);
    writer.commit();
}

void writeFileAtomically(const std::filesystem::path& file,
                         const std::function<void(std::ostream&)>& write) {
    writeFilesAtomically({{file, write}});
}

void writeFilesAtomically(const std::vector<AtomicFileContents>& files) {
    std::vector<std::unique_ptr<AtomicFileWriter>> writers;
    for (const AtomicFileContents& contents : files) {
        writers.push_back(std::make_unique<AtomicFileWriter>(contents.file));
        WriterBuffer buffer(*writers.back());
        std::ostream out(&buffer);
        // The writer's WriteError leaves the stream with badbit set, and is rethrown from there.
        out.exceptions(std::ios::badbit);
        contents.write(out);
        buffer.flushBlock();
        writers.back()->complete();
    }
    for (const auto& writer : writers) {
        writer->commit();
    }
}

}  // namespace igstudio
