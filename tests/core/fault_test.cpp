// Faults outside a file's content: writes that fail half-way (a size limit, a read-only
// folder), inputs that never end (pipes, /dev/zero) and files truncated while they load. Each
// checks the message, that the old file is byte for byte as it was and that no temporary file
// is left.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_meshes.hpp"
#include "core/atomic_file.hpp"
#include "core/formats/mesh_writers.hpp"
#include "core/formats/output_formats.hpp"
#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/ply/ply_writer.hpp"
#include "core/write_error.hpp"
#include "folder_contents.hpp"
#include "small_filesystem.hpp"

namespace igstudio {
namespace {

namespace fs = std::filesystem;

void put(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary) << bytes;
}

using test::contents;
using test::entries;

class FaultTest : public ::testing::Test {
  protected:
    void SetUp() override {
        char name[] = "/tmp/igstudio-faults-XXXXXX";
        ASSERT_NE(mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override {
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
        fs::remove_all(dir_);
    }
    fs::path dir_;
};

// How a child that ran `work` ended: its exit status and what it wrote to `message`.
struct ChildResult {
    int status = -1;
    std::string message;
};

// Runs `work` in a forked child (a size limit or another user must not touch the test
// process); the child exits 0 when `work` returns, 1 with the WriteError's text when it throws.
template <class Work>
ChildResult inChild(Work work) {
    int channel[2];
    EXPECT_EQ(pipe(channel), 0);
    const pid_t child = fork();
    if (child == 0) {
        close(channel[0]);
        int code = 0;
        std::string text;
        try {
            work();
        } catch (const WriteError& error) {
            text = error.what();
            code = 1;
        }
        const ssize_t ignored = write(channel[1], text.data(), text.size());
        static_cast<void>(ignored);
        _exit(code);
    }
    close(channel[1]);
    ChildResult result;
    char buffer[4096];
    for (ssize_t got = 0; (got = read(channel[0], buffer, sizeof(buffer))) > 0;) {
        result.message.append(buffer, static_cast<std::size_t>(got));
    }
    close(channel[0]);
    int status = 0;
    waitpid(child, &status, 0);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    return result;
}

void limitFileSize(rlim_t bytes) {
    signal(SIGXFSZ, SIG_IGN);  // as igstudio's main() does
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
}

TEST_F(FaultTest, AtomicWriteReplacesTheFileAndKeepsItsPermissions) {
    const fs::path file = dir_ / "notes.txt";
    put(file, "old");
    fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    writeFileAtomically(file, "new bytes");
    EXPECT_EQ(contents(file), "new bytes");
    EXPECT_EQ(fs::status(file).permissions(),
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"notes.txt"});
}

TEST_F(FaultTest, AWriterDroppedBeforeCommitLeavesTheOldFileAndNoTemporary) {
    const fs::path file = dir_ / "model.ply";
    put(file, "the good model");
    {
        AtomicFileWriter writer(file);
        writer.write("half a mod");
        EXPECT_EQ(writer.temporaryPath().parent_path(), dir_);
        EXPECT_TRUE(fs::exists(writer.temporaryPath()));
    }
    EXPECT_EQ(contents(file), "the good model");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"model.ply"});
}

TEST_F(FaultTest, ASizeLimitDuringAPlyExportLeavesTheOldFileUntouched) {
    const fs::path file = dir_ / "model.ply";
    const std::string good = writePlyToString(makeWavyGrid(8), PlyFormat::BinaryLittleEndian);
    put(file, good);
    const Mesh big = makeWavyGrid(100);  // about 300 KB, far over the limit
    const ChildResult result = inChild([&] {
        limitFileSize(65536);
        writePly(big, file, PlyFormat::BinaryLittleEndian);
    });
    EXPECT_EQ(result.status, 1);
    EXPECT_EQ(result.message, file.string() + ": cannot write: File too large");
    EXPECT_EQ(contents(file), good);
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"model.ply"});
}

TEST_F(FaultTest, ASizeLimitOnANewFileLeavesNothingBehind) {
    const Mesh big = makeWavyGrid(100);
    const ChildResult result = inChild([&] {
        limitFileSize(4096);
        writePly(big, dir_ / "new.ply", PlyFormat::Ascii);
    });
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.message.find("new.ply: cannot write: File too large"), std::string::npos);
    EXPECT_TRUE(entries(dir_).empty());
}

TEST_F(FaultTest, AReadOnlyFolderRefusesTheExportAndKeepsTheOldFile) {
    // Root writes into read-only folders, so as root the write runs as the user nobody.
    const fs::path file = dir_ / "model.ply";
    put(file, "the good model");
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
    const bool root = geteuid() == 0;
    const ChildResult result = inChild([&] {
        if (root && (setgid(65534) != 0 || setuid(65534) != 0)) {
            _exit(77);
        }
        writePly(makeWavyGrid(4), file, PlyFormat::BinaryLittleEndian);
    });
    if (result.status == 77) {
        GTEST_SKIP() << "running as root and cannot drop to the user nobody, and root may write "
                        "into a read-only folder";
    }
    EXPECT_EQ(result.status, 1);
    EXPECT_EQ(result.message, file.string() + ": cannot write: Permission denied");
    EXPECT_EQ(contents(file), "the good model");
    EXPECT_EQ(entries(dir_), std::vector<std::string>{"model.ply"});
}

// Every format `export` writes, from the table it picks its writer from: a new format is
// fault-tested the day it is added.
std::vector<OutputFormat> exportFormats() {
    std::vector<OutputFormat> formats;
    for (const OutputFormat& format : kOutputFormats) {
        if (format.command == OutputCommand::Export) {
            formats.push_back(format);
        }
    }
    return formats;
}

TEST_F(FaultTest, EveryExportFormatUnderASizeLimitKeepsTheOldFileAndLeavesNothing) {
    const Mesh big = makeWavyGrid(100);  // each format far over the limit
    ASSERT_FALSE(exportFormats().empty());
    for (const OutputFormat& format : exportFormats()) {
        SCOPED_TRACE(std::string(format.suffix));
        const fs::path file = dir_ / ("model" + std::string(format.suffix));
        put(file, "the good file");
        const ChildResult result = inChild([&] {
            limitFileSize(65536);
            writeMeshFile(big, file, false);
        });
        EXPECT_EQ(result.status, 1);
        EXPECT_EQ(result.message, file.string() + ": cannot write: File too large");
        EXPECT_EQ(contents(file), "the good file");
        EXPECT_EQ(entries(dir_), std::vector<std::string>{file.filename().string()});
        fs::remove(file);
        const ChildResult fresh = inChild([&] {
            limitFileSize(65536);
            writeMeshFile(big, dir_ / ("new" + std::string(format.suffix)), false);
        });
        EXPECT_EQ(fresh.status, 1);
        EXPECT_TRUE(entries(dir_).empty());
    }
}

TEST_F(FaultTest, EveryExportFormatOnAFullFilesystemKeepsTheOldFileAndLeavesNothing) {
    const fs::path folder = dir_ / "small";
    const test::SmallFilesystem small(folder, 512 * 1024);
    if (!small.mounted()) {
        GTEST_SKIP() << "no small filesystem to fill: " << small.whyNot();
    }
    small.fillLeaving("filler", 16384);
    const Mesh big = makeWavyGrid(100);
    for (const OutputFormat& format : exportFormats()) {
        SCOPED_TRACE(std::string(format.suffix));
        const fs::path file = folder / ("model" + std::string(format.suffix));
        const fs::path fresh = folder / ("new" + std::string(format.suffix));
        put(file, "the good file");
        for (const fs::path& target : {file, fresh}) {
            try {
                writeMeshFile(big, target, false);
                ADD_FAILURE() << "wrote " << target << " on a full filesystem";
            } catch (const WriteError& error) {
                EXPECT_EQ(std::string(error.what()),
                          target.string() + ": cannot write: No space left on device");
            }
        }
        EXPECT_EQ(contents(file), "the good file");
        EXPECT_EQ(entries(folder), (std::vector<std::string>{"filler", file.filename().string()}));
        fs::remove(file);
    }
}

TEST_F(FaultTest, DevZeroIsRefusedOnItsFirstBytes) {
    try {
        static_cast<void>(readPly("/dev/zero"));
        FAIL() << "read /dev/zero";
    } catch (const LoadError& error) {
        EXPECT_STREQ(error.what(),
                     "/dev/zero: line 1: not a PLY file: the first line must be 'ply', not binary "
                     "data (its first bytes: 00 00 00 00 00 00 00 00)");
    }
}

// A pipe fed by a child: `prefix`, then `filler` over and over until the reader closes it
// (then the feeder dies of SIGPIPE), or nothing more when `filler` is empty.
class Feeder {
  public:
    Feeder(const std::string& prefix, const std::string& filler) {
        int ends[2];
        EXPECT_EQ(pipe(ends), 0);
        pid_ = fork();
        if (pid_ == 0) {
            close(ends[0]);
            signal(SIGPIPE, SIG_DFL);
            writeAll(ends[1], prefix);
            while (!filler.empty()) {
                writeAll(ends[1], filler);
            }
            _exit(0);
        }
        close(ends[1]);
        fd_ = ends[0];
    }
    ~Feeder() {
        close(fd_);
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
    }
    Feeder(const Feeder&) = delete;
    Feeder& operator=(const Feeder&) = delete;

    [[nodiscard]] std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

  private:
    static void writeAll(int fd, const std::string& bytes) {
        for (std::size_t done = 0; done < bytes.size();) {
            const ssize_t wrote = write(fd, bytes.data() + done, bytes.size() - done);
            if (wrote < 0) {
                _exit(1);
            }
            done += static_cast<std::size_t>(wrote);
        }
    }
    pid_t pid_ = -1;
    int fd_ = -1;
};

TEST_F(FaultTest, AFinitePipeReadsLikeTheFile) {
    for (PlyFormat format : {PlyFormat::Ascii, PlyFormat::BinaryBigEndian}) {
        const Mesh grid = makeWavyGrid(200);  // several blocks of 64 KB
        const Feeder feeder(writePlyToString(grid, format), "");
        const PlyReadResult result = readPly(feeder.path());
        EXPECT_EQ(result.mesh.positions, grid.positions);
        EXPECT_EQ(result.mesh.triangles, grid.triangles);
        EXPECT_TRUE(result.warnings.empty());
    }
}

// A pipe that ends soon after the model is judged like the file: bytes after the last
// element are not read, and said so once.
TEST_F(FaultTest, AFinitePipeWithBytesAfterTheModelWarnsLikeTheFile) {
    for (PlyFormat format : {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian}) {
        const Mesh grid = makeWavyGrid(20);
        const std::string file = writePlyToString(grid, format);
        const Feeder feeder(file + "3 0 1 2\n", "");
        const PlyReadResult result = readPly(feeder.path());
        EXPECT_EQ(result.mesh.positions, grid.positions);
        EXPECT_EQ(result.mesh.triangles, grid.triangles);
        const std::string line =
            format == PlyFormat::Ascii
                ? " (line " + std::to_string(std::count(file.begin(), file.end(), '\n') + 1) + ")"
                : "";
        EXPECT_EQ(result.warnings,
                  std::vector<std::string>{feeder.path() + ": byte " + std::to_string(file.size()) +
                                           line +
                                           ": 8 bytes after the last element the header "
                                           "declares were not read"});
    }
}

TEST_F(FaultTest, AValidPlyFollowedByEndlessBytesLoadsWithOneWarning) {
    for (PlyFormat format : {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian}) {
        const Mesh grid = makeWavyGrid(20);
        const std::string file = writePlyToString(grid, format);
        const Feeder feeder(file, "yyyyyyyy\n");
        const PlyReadResult result = readPly(feeder.path());
        EXPECT_EQ(result.mesh.positions, grid.positions);
        EXPECT_EQ(result.mesh.triangles, grid.triangles);
        ASSERT_EQ(result.warnings.size(), 1U);
        EXPECT_EQ(result.warnings[0], feeder.path() + ": byte " + std::to_string(file.size()) +
                                          ": the stream goes on after the last element its "
                                          "header declares; the rest was not read");
    }
}

TEST_F(FaultTest, EndlessLinesFailAtOnce) {
    const Feeder feeder("", "y\n");  // yes | igstudio info /dev/stdin
    try {
        static_cast<void>(readPly(feeder.path()));
        FAIL() << "read an endless stream of y";
    } catch (const LoadError& error) {
        EXPECT_EQ(
            std::string(error.what()),
            feeder.path() + ": line 1: not a PLY file: the first line must be 'ply', not 'y'");
    }
}

TEST_F(FaultTest, ABodyThatNeverEndsFailsOnceItPassesWhatTheHeaderAllows) {
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n0 0 0\n";
    const Feeder feeder(header, std::string(4096, ' '));  // the second line never ends
    try {
        static_cast<void>(readPly(feeder.path()));
        FAIL() << "read an endless line";
    } catch (const LoadError& error) {
        const std::string message = error.what();
        EXPECT_TRUE(message.starts_with(feeder.path() + ": byte ")) << message;
        EXPECT_NE(message.find("the stream goes on past the 16777458 bytes its header allows "
                               "for the body; stopped reading"),
                  std::string::npos)
            << message;
    }
}

TEST_F(FaultTest, AHeaderSplitAcrossManyBlocksIsRead) {
    std::string comments;
    for (int i = 0; i < 3000; ++i) {
        comments += "comment a long comment line to spread the header over several blocks\n";
    }
    std::string file = writePlyToString(makeWavyGrid(3), PlyFormat::BinaryLittleEndian);
    file.insert(file.find("element"), comments);
    const Feeder feeder(file, "");
    const PlyReadResult result = readPly(feeder.path());
    EXPECT_EQ(result.mesh.positions, makeWavyGrid(3).positions);
    EXPECT_EQ(result.header.comments.size(), 3001U);
}

// The file is cut to its header (plus a few bytes) after the header was read and before the
// body is: every body path must fail with the same message, never a SIGBUS.
struct Truncation {
    const char* name;
    PlyFormat format;
    unsigned threads;
    bool extraElement;  // an element the general path skips through the mapping
};

class TruncatedWhileReading : public FaultTest, public ::testing::WithParamInterface<Truncation> {};

TEST_P(TruncatedWhileReading, FailsWithAMessage) {
    const Truncation& run = GetParam();
    std::string bytes = writePlyToString(makeWavyGrid(300), run.format);  // megabytes, many pages
    if (run.extraElement) {
        const std::size_t end = bytes.find("end_header");
        bytes.insert(end, "element note 2\nproperty list uchar int codes\n");
        bytes += run.format == PlyFormat::Ascii ? "2 1 2\n1 7\n"
                                                : std::string("\1\0\0\0\1\1\0\0\0\2", 10);
    }
    const fs::path file = dir_ / "model.ply";
    put(file, bytes);
    const std::size_t size = bytes.size();
    PlyReadOptions options;
    options.threads = run.threads;
    options.minBytesPerThread = 0;
    options.afterHeader = [&] { fs::resize_file(file, bytes.find("end_header") + 20); };
    try {
        static_cast<void>(readPly(file, options));
        FAIL() << "read a file that was cut short while it loaded";
    } catch (const LoadError& error) {
        EXPECT_EQ(std::string(error.what()),
                  file.string() + ": the file changed while it was read (" + std::to_string(size) +
                      " bytes when opened, " + std::to_string(bytes.find("end_header") + 20) +
                      " now); nothing was loaded, open it again");
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryBodyPath, TruncatedWhileReading,
    ::testing::Values(Truncation{"AsciiOneThread", PlyFormat::Ascii, 1, false},
                      Truncation{"AsciiTwoThreads", PlyFormat::Ascii, 2, false},
                      Truncation{"AsciiExtraElement", PlyFormat::Ascii, 1, true},
                      Truncation{"BinaryOneThread", PlyFormat::BinaryLittleEndian, 1, false},
                      Truncation{"BinaryTwoThreads", PlyFormat::BinaryLittleEndian, 2, false},
                      Truncation{"BinaryBigEndianExtraElement", PlyFormat::BinaryBigEndian, 1,
                                 true}),
    [](const ::testing::TestParamInfo<Truncation>& info) { return info.param.name; });

}  // namespace
}  // namespace igstudio
