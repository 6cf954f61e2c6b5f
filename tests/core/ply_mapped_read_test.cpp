// Reading a file discards the mapped pages the reader has gone past (ConsumedPages). Files of
// tens of MB, several discard steps each, must read exactly as the same bytes in memory do,
// including when a failed parallel attempt makes the reader go over discarded pages again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>

#include "bench_meshes.hpp"
#include "core/mesh.hpp"
#include "core/ply_mapped_file.hpp"
#include "core/ply_memory.hpp"
#include "core/ply_reader.hpp"
#include "core/ply_writer.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace {

class TemporaryFile {
  public:
    explicit TemporaryFile(const std::string& bytes)
        : path_(std::filesystem::temp_directory_path() /
                ("igstudio_mapped_read_" + std::to_string(getpid()) + ".ply")) {
        std::ofstream(path_, std::ios::binary) << bytes;
    }
    ~TemporaryFile() { std::filesystem::remove(path_); }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

void expectFileReadsAsMemory(const std::string& bytes, unsigned threads) {
    const TemporaryFile file(bytes);
    PlyReadOptions options;
    options.threads = threads;
    const PlyReadResult fromFile = readPly(file.path(), options);
    const PlyReadResult fromMemory =
        readPlyFromMemory({bytes.data(), bytes.size()}, file.path().string(), options);
    EXPECT_EQ(fromFile.mesh.positions, fromMemory.mesh.positions);
    EXPECT_EQ(fromFile.mesh.triangles, fromMemory.mesh.triangles);
    EXPECT_EQ(fromFile.warnings, fromMemory.warnings);
}

TEST(PlyMappedRead, BigFilesReadAsTheirBytesInMemoryInEveryFormat) {
    const Mesh mesh = makeWavyGrid(600);  // 360,000 vertices, 717,602 triangles
    for (PlyFormat format : test::kAllFormats) {
        SCOPED_TRACE(formatName(format));
        const std::string bytes = writePlyToString(mesh, format);
        ASSERT_GT(bytes.size(), std::size_t{12} << 20);
        for (unsigned threads : {1U, 2U}) {
            expectFileReadsAsMemory(bytes, threads);
        }
        const PlyReadResult read = readPlyFromMemory({bytes.data(), bytes.size()}, "grid.ply");
        EXPECT_EQ(read.mesh.positions, mesh.positions);
        EXPECT_EQ(read.mesh.triangles, mesh.triangles);
    }
}

// A quad (17 bytes) and a two-index face (9 bytes) make the face bytes exactly 13 per face, so
// the faces are first read on their own thread as triangles; that fails at the end, and the
// whole body is read again sequentially over pages the first attempt discarded.
TEST(PlyMappedRead, TheSequentialRereadAfterAFailedSplitSeesEveryByte) {
    const unsigned side = 500;
    const Mesh mesh = makeWavyGrid(side);
    test::TestPly ply(PlyFormat::BinaryLittleEndian);
    ply.line("element vertex " + std::to_string(mesh.vertexCount()))
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element face " + std::to_string(mesh.triangleCount() + 2))
        .line("property list uchar uint vertex_indices")
        .endHeader();
    for (const glm::vec3& p : mesh.positions) {
        ply.value(PlyScalarType::Float32, p.x)
            .value(PlyScalarType::Float32, p.y)
            .value(PlyScalarType::Float32, p.z);
    }
    for (const glm::uvec3& t : mesh.triangles) {
        ply.value(PlyScalarType::UInt8, 3)
            .value(PlyScalarType::UInt32, t.x)
            .value(PlyScalarType::UInt32, t.y)
            .value(PlyScalarType::UInt32, t.z);
    }
    ply.value(PlyScalarType::UInt8, 4);
    for (const unsigned corner : {0U, 1U, side + 1, side}) {
        ply.value(PlyScalarType::UInt32, corner);
    }
    ply.value(PlyScalarType::UInt8, 2)
        .value(PlyScalarType::UInt32, 0)
        .value(PlyScalarType::UInt32, 1);
    const std::string& bytes = ply.str();
    ASSERT_GT(bytes.size(), std::size_t{9} << 20);
    expectFileReadsAsMemory(bytes, 2);
    const TemporaryFile file(bytes);
    PlyReadOptions options;
    options.threads = 2;
    const PlyReadResult read = readPly(file.path(), options);
    ASSERT_EQ(read.mesh.triangleCount(), mesh.triangleCount() + 2);
    EXPECT_EQ(read.mesh.positions, mesh.positions);
    for (std::size_t i = 0; i < mesh.triangleCount(); ++i) {
        ASSERT_EQ(read.mesh.triangles[i], mesh.triangles[i]) << i;
    }
}

// The resident kB of the mapping that starts at `start`, from /proc/self/smaps.
long residentKb(const void* start) {
    std::ifstream smaps("/proc/self/smaps");
    char prefix[32];
    std::snprintf(prefix, sizeof(prefix), "%lx-", reinterpret_cast<unsigned long>(start));
    bool inMapping = false;
    for (std::string line; std::getline(smaps, line);) {
        if (line.find('-') != std::string::npos && line.find(' ') > line.find('-')) {
            inMapping = line.starts_with(prefix);
        } else if (inMapping && line.starts_with("Rss:")) {
            return std::stol(line.substr(4));
        }
    }
    return -1;
}

TEST(ConsumedPages, DiscardsTheWholePagesBehindTheReaderAndTheBytesStayReadable) {
    std::string bytes(std::size_t{16} << 20, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        bytes[i] = static_cast<char>(i * 31 + (i >> 12));
    }
    const TemporaryFile file(bytes);
    const MappedFile mapped(file.path());
    ASSERT_TRUE(mapped.isMapping());
    const std::span<const char> view = mapped.bytes();
    auto checksum = [&] { return std::accumulate(view.begin(), view.end(), 0L); };
    const long expected = std::accumulate(bytes.begin(), bytes.end(), 0L);
    ASSERT_EQ(checksum(), expected);
    const long touched = residentKb(view.data());
    ASSERT_GE(touched, 16L << 10);

    ConsumedPages disabled(view.data(), false);
    disabled.consumedUpTo(view.data() + (std::size_t{10} << 20));
    EXPECT_EQ(residentKb(view.data()), touched);

    ConsumedPages pages(view.data() + 100, true);
    pages.consumedUpTo(view.data() + (std::size_t{2} << 20));  // below one step: kept
    EXPECT_EQ(residentKb(view.data()), touched);
    pages.consumedUpTo(view.data() + (std::size_t{10} << 20) + 100);
    const long left = residentKb(view.data());
    // [page after byte 100, page of byte 10 MB + 100) is discarded. Page cache folios can be
    // larger than a page, so the count may be off by a few pages, never by a whole step.
    EXPECT_NEAR(static_cast<double>(touched - left), 10 << 10, 64);
    EXPECT_EQ(checksum(), expected);
}

}  // namespace
}  // namespace igstudio
