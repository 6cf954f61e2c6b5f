#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace igstudio {

// Writes a file so that nothing is lost on a fault: the bytes go to a temporary file in the
// target's folder, which is flushed, synced and renamed over the target only by commit().
// Until then the target stays byte for byte as it was; a writer destroyed without commit()
// (an exception, a full disk, a size limit) removes its temporary file. Every failure throws
// LoadError "TARGET: cannot write: REASON". A target that is a pipe or a device
// (-o /dev/stdout) cannot be replaced and is written in place; a symbolic link is followed.
// Every file igstudio writes goes through here (the PNGs too: Qt encodes them in memory).
class AtomicFileWriter {
  public:
    explicit AtomicFileWriter(std::filesystem::path target);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void write(const char* data, std::size_t size);
    void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
    // Syncs the temporary file, renames it over the target and syncs the folder.
    void commit();

    [[nodiscard]] const std::filesystem::path& target() const { return target_; }
    [[nodiscard]] const std::filesystem::path& temporaryPath() const { return temporary_; }

  private:
    [[noreturn]] void fail(int error) const;
    void discard() noexcept;

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    int fd_ = -1;
};

// The whole of `bytes` as `file`, through an AtomicFileWriter.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace igstudio
