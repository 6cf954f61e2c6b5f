#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>
#include <vector>

namespace igstudio {

// Writes a file so that nothing is lost on a fault: the bytes go to a temporary file in the
// target's folder, which is flushed, synced and renamed over the target only by commit().
// Until then the target stays byte for byte as it was; a writer destroyed without commit()
// (an exception, a full disk, a size limit) removes its temporary file. Every failure throws
// WriteError "TARGET: cannot write: REASON". A target that is a pipe or a device
// (-o /dev/stdout) cannot be replaced and is written in place; a symbolic link is followed.
// Every file igstudio writes goes through here: the meshes, the PNGs (Qt encodes them in
// memory), the graphs, the videos (ffmpeg writes into writablePath()).
class AtomicFileWriter {
  public:
    explicit AtomicFileWriter(std::filesystem::path target);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void write(const char* data, std::size_t size);
    void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
    // Syncs and closes the temporary file, without replacing the target yet: several files
    // (the frames of a PNG sequence) can be complete before the first replaces its target.
    void complete();
    // complete(), then renames the temporary file over the target and syncs the folder.
    void commit();

    [[nodiscard]] const std::filesystem::path& target() const { return target_; }
    [[nodiscard]] const std::filesystem::path& temporaryPath() const { return temporary_; }
    // Where a program igstudio runs (ffmpeg) writes the file itself: the temporary file, or
    // the target when it is written in place. What it writes lands in the same file as write().
    [[nodiscard]] const std::filesystem::path& writablePath() const {
        return temporary_.empty() ? target_ : temporary_;
    }

  private:
    [[noreturn]] void fail(int error) const;
    void discard() noexcept;

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    int fd_ = -1;
};

// The whole of `bytes` as `file`, through an AtomicFileWriter.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes);

// `file` as what `write` puts on the stream it is given, through an AtomicFileWriter (in
// blocks, so a big mesh is never held twice). A failed write throws the writer's WriteError out
// of `write`; nothing replaces `file` unless `write` returns.
void writeFileAtomically(const std::filesystem::path& file,
                         const std::function<void(std::ostream&)>& write);

// A file and what to write in it, for writeFilesAtomically.
struct AtomicFileContents {
    std::filesystem::path file;
    std::function<void(std::ostream&)> write;
};

// Files that belong together (an OBJ, its .mtl and its image): every one is written and
// synced before the first replaces its target, in the order given, so a failed write (a full
// disk, a size limit, an unwritable folder) leaves every target as it was.
void writeFilesAtomically(const std::vector<AtomicFileContents>& files);

}  // namespace igstudio
