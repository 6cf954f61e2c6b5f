// Reading a file goes two ways the same bytes in memory do not: the binary hot loops copy
// blocks out of the file (BlockFetcher, pread), and the other readers discard the mapped
// pages they have gone past (ConsumedPages). Files of tens of MB, many blocks and several
// discard steps each, must read exactly as the same bytes in memory do, errors included, and
// also when a failed parallel attempt makes the reader go over discarded pages again.
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench_meshes.hpp"
#include "core/load_error.hpp"
#include "core/mesh.hpp"
#include "core/ply/ply_block_fetcher.hpp"
#include "core/ply/ply_mapped_file.hpp"
#include "core/ply/ply_memory.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/ply/ply_writer.hpp"
#include "ply_test_file.hpp"
#include "temporary_file.hpp"

namespace igstudio {
namespace {

using test::TemporaryFile;

// `size` bytes that differ from page to page and within each page, so that a byte read from
// the wrong place shows.
std::string patternedBytes(std::size_t size) {
    std::string bytes(size, '\0');
    for (std::size_t i = 0; i < size; ++i) {
        bytes[i] = static_cast<char>(i * 31 + (i >> 12));
    }
    return bytes;
}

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

std::string errorOf(const std::function<void()>& read) {
    try {
        read();
    } catch (const LoadError& error) {
        return error.what();
    }
    return "loaded";
}

// The error for the file and for its bytes in memory, which must be the same.
std::string errorReadingFileAndMemory(const std::string& bytes, unsigned threads) {
    const TemporaryFile file(bytes);
    PlyReadOptions options;
    options.threads = threads;
    const std::string fromFile = errorOf([&] { static_cast<void>(readPly(file.path(), options)); });
    const std::string fromMemory = errorOf([&] {
        static_cast<void>(
            readPlyFromMemory({bytes.data(), bytes.size()}, file.path().string(), options));
    });
    EXPECT_EQ(fromFile, fromMemory);
    return fromFile.substr(fromFile.find(": byte ") + 2);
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

// Quads: faces of 17 bytes, read on their own thread from where they start, in blocks.
TEST(PlyMappedRead, BigQuadFilesReadAsTheirBytesInMemory) {
    const unsigned side = 700;
    for (PlyFormat format : {PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
        SCOPED_TRACE(formatName(format));
        test::TestPly ply(format);
        ply.line("element vertex " + std::to_string(side * side))
            .line("property float x")
            .line("property float y")
            .line("property float z")
            .line("element face " + std::to_string((side - 1) * (side - 1)))
            .line("property list uchar int vertex_indices")
            .endHeader();
        for (unsigned j = 0; j < side; ++j) {
            for (unsigned i = 0; i < side; ++i) {
                ply.value(PlyScalarType::Float32, i)
                    .value(PlyScalarType::Float32, j)
                    .value(PlyScalarType::Float32, (i * j) % 5);
            }
        }
        for (unsigned j = 0; j + 1 < side; ++j) {
            for (unsigned i = 0; i + 1 < side; ++i) {
                ply.value(PlyScalarType::UInt8, 4);
                for (const unsigned corner :
                     {j * side + i, j * side + i + 1, (j + 1) * side + i + 1, (j + 1) * side + i}) {
                    ply.value(PlyScalarType::Int32, corner);
                }
            }
        }
        ASSERT_GT(ply.str().size(), std::size_t{12} << 20);
        for (unsigned threads : {1U, 2U}) {
            expectFileReadsAsMemory(ply.str(), threads);
        }
        const TemporaryFile file(ply.str());
        const PlyReadResult read = readPly(file.path());
        ASSERT_EQ(read.mesh.triangleCount(), std::size_t{2} * (side - 1) * (side - 1));
        const unsigned last = (side - 2) * side + side - 2;
        EXPECT_EQ(read.mesh.triangles.back(), glm::uvec3(last, last + side + 1, last + side));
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

// A value that is not finite, far past the first block of its element: the error names the
// byte of the file, through the packed fast path and through the general one.
TEST(PlyMappedRead, ABadValueDeepInABigBinaryFileIsFoundAtItsByte) {
    const Mesh mesh = makeWavyGrid(400);  // 160,000 vertices, 318,402 triangles
    constexpr std::size_t kBad = 123457;
    for (PlyFormat format : {PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
        for (const bool withNormals : {false, true}) {
            SCOPED_TRACE(formatName(format) + (withNormals ? " with normals" : ""));
            test::TestPly ply(format);
            ply.line("element vertex " + std::to_string(mesh.vertexCount()))
                .line("property float x")
                .line("property float y")
                .line("property float z");
            if (withNormals) {
                ply.line("property float nx").line("property float ny").line("property float nz");
            }
            ply.line("element face " + std::to_string(mesh.triangleCount()))
                .line("property list uchar int vertex_indices")
                .endHeader();
            const std::size_t body = ply.str().size();
            for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
                const glm::vec3 p = mesh.positions[v];
                const float y = v == kBad ? std::numeric_limits<float>::quiet_NaN() : p.y;
                for (const float value : {p.x, y, p.z}) {
                    ply.value(PlyScalarType::Float32, value);
                }
                for (int k = 0; withNormals && k < 3; ++k) {
                    ply.value(PlyScalarType::Float32, k == 2 ? 1.0 : 0.0);
                }
            }
            for (const glm::uvec3& t : mesh.triangles) {
                ply.value(PlyScalarType::UInt8, 3);
                for (int k = 0; k < 3; ++k) {
                    ply.value(PlyScalarType::Int32, t[k]);
                }
            }
            const std::size_t stride = withNormals ? 24 : 12;
            const std::string expected = "byte " + std::to_string(body + kBad * stride + 4) +
                                         ": vertex " + std::to_string(kBad) +
                                         ": property y is not a finite number";
            for (unsigned threads : {1U, 2U}) {
                EXPECT_EQ(errorReadingFileAndMemory(ply.str(), threads), expected);
            }
        }
    }
}

// Ascii files read with several threads copy each chunk into a buffer; an error deep in a
// later chunk still names the line a sequential read gives.
TEST(PlyMappedRead, AnErrorDeepInABigAsciiFileIsFoundAtItsLine) {
    const Mesh mesh = makeWavyGrid(600);
    const std::string good = writePlyToString(mesh, PlyFormat::Ascii);
    const std::size_t body = good.find("end_header\n") + 11;
    const std::size_t headerLines =
        static_cast<std::size_t>(std::count(good.begin(), good.begin() + body, '\n'));
    auto lineStart = [&](std::size_t bodyLine) {
        std::size_t at = body;
        for (std::size_t i = 0; i < bodyLine; ++i) {
            at = good.find('\n', at) + 1;
        }
        return at;
    };
    const std::size_t badVertex = 300001;
    const std::size_t badFace = 654321;
    struct Case {
        std::size_t bodyLine;
        std::string replacement;
        std::string expected;
    };
    const Case cases[] = {
        {badVertex, "x",
         "line " + std::to_string(headerLines + badVertex + 1) + ": vertex " +
             std::to_string(badVertex) + ": 'x"},
        {mesh.vertexCount() + badFace, "3 1 2 3 4",
         "line " + std::to_string(headerLines + mesh.vertexCount() + badFace + 1) + ": face " +
             std::to_string(badFace) + ": too many values on the line"},
    };
    for (const Case& c : cases) {
        std::string bytes = good;
        const std::size_t at = lineStart(c.bodyLine);
        bytes.replace(at, bytes.find('\n', at) - at,
                      c.replacement + " " + bytes.substr(at, bytes.find('\n', at) - at));
        const TemporaryFile file(bytes);
        PlyReadOptions options;
        options.threads = 2;
        const std::string fromFile =
            errorOf([&] { static_cast<void>(readPly(file.path(), options)); });
        const std::string fromMemory = errorOf([&] {
            static_cast<void>(
                readPlyFromMemory({bytes.data(), bytes.size()}, file.path().string(), options));
        });
        EXPECT_EQ(fromFile, fromMemory);
        EXPECT_NE(fromFile.find(c.expected), std::string::npos) << fromFile;
    }
}

// Vertices of 80 KB each (x, y, z and 20,000 other floats): blocks hold at least one vertex.
TEST(PlyMappedRead, VerticesWiderThanABlockRead) {
    constexpr int kExtra = 20000;
    for (PlyFormat format : {PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
        SCOPED_TRACE(formatName(format));
        test::TestPly ply(format);
        ply.line("element vertex 3");
        for (int k = 0; k < kExtra; ++k) {
            ply.line("property float extra" + std::to_string(k));
        }
        ply.line("property float x")
            .line("property float y")
            .line("property float z")
            .line("element face 1")
            .line("property list uchar int vertex_indices")
            .endHeader();
        for (int v = 0; v < 3; ++v) {
            for (int k = 0; k < kExtra; ++k) {
                ply.value(PlyScalarType::Float32, k);
            }
            ply.value(PlyScalarType::Float32, v)
                .value(PlyScalarType::Float32, 2 * v)
                .value(PlyScalarType::Float32, -v);
        }
        ply.value(PlyScalarType::UInt8, 3);
        for (int v = 0; v < 3; ++v) {
            ply.value(PlyScalarType::Int32, v);
        }
        const TemporaryFile file(ply.str());
        const PlyReadResult read = readPly(file.path());
        const std::vector<glm::vec3> expected = {{0, 0, 0}, {1, 2, -1}, {2, 4, -2}};
        EXPECT_EQ(read.mesh.positions, expected);
        EXPECT_EQ(read.mesh.triangles, std::vector<glm::uvec3>{glm::uvec3(0, 1, 2)});
    }
}

TEST(BlockFetcher, ReadsRangesOfTheFileAndNamesTheByteWhereAShrunkFileEnds) {
    const std::string bytes = patternedBytes(std::size_t{1} << 20);
    const TemporaryFile file(bytes);
    const MappedFile mapped(file.path());
    ASSERT_GE(mapped.descriptor(), 0);
    const std::string name = "model.ply";
    BlockFetcher fromFile(mapped.bytes(), mapped.descriptor(), name);
    BlockFetcher fromMemory(mapped.bytes(), -1, name);
    for (const auto& [offset, length] : {std::pair<std::size_t, std::size_t>{0, 1},
                                         {12345, 65536},
                                         {bytes.size() - 70000, 70000},
                                         {bytes.size() - 3, 3}}) {
        EXPECT_EQ(std::string(fromFile.fetch(offset, length), length),
                  bytes.substr(offset, length));
        EXPECT_EQ(fromMemory.fetch(offset, length), mapped.bytes().data() + offset);
    }
    std::filesystem::resize_file(file.path(), 1000);
    EXPECT_EQ(errorOf([&] { fromFile.fetch(900, 200); }),
              "model.ply: byte 1000: cannot read: the file ended early (did the file change "
              "while loading?)");
}

// Whether each page of [data, data + bytes) is in memory.
std::vector<bool> residentPages(const char* data, std::size_t bytes) {
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    std::vector<unsigned char> flags((bytes + page - 1) / page);
    EXPECT_EQ(mincore(const_cast<char*>(data), bytes, flags.data()), 0);
    std::vector<bool> resident(flags.size());
    for (std::size_t i = 0; i < flags.size(); ++i) {
        resident[i] = (flags[i] & 1U) != 0;
    }
    return resident;
}

TEST(PrefaultFromTheEnd, FaultsInTheFarEndAndLeavesWhatTheFillerHasNotReached) {
    constexpr std::size_t kBytes = std::size_t{16} << 20;
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    void* mapping =
        mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ASSERT_NE(mapping, MAP_FAILED);
    char* data = static_cast<char*>(mapping);
    data[kBytes - 1] = 'z';
    std::atomic<std::size_t> filled{kBytes - (std::size_t{1} << 20)};
    prefaultFromTheEnd(data, data + kBytes, filled);  // the filler is nearly done: nothing to do
    std::vector<bool> resident = residentPages(data, kBytes);
    EXPECT_EQ(std::count(resident.begin(), resident.end(), true), 1);

    filled = std::size_t{4} << 20;
    prefaultFromTheEnd(data + 100, data + kBytes, filled);
    resident = residentPages(data, kBytes);
    const std::size_t untouched = ((std::size_t{4} << 20) + 100) / page;
    EXPECT_EQ(std::count(resident.begin(), resident.begin() + untouched, true), 0);
    // Everything from a huge page past the filler's end onwards, at most 4 MB after it.
    const std::size_t faulted = std::count(resident.begin() + untouched, resident.end(), true);
    EXPECT_GE(faulted * page, std::size_t{8} << 20);
    EXPECT_TRUE(std::all_of(resident.end() - static_cast<std::ptrdiff_t>(faulted), resident.end(),
                            [](bool r) { return r; }));
    EXPECT_EQ(data[kBytes - 1], 'z');
    EXPECT_EQ(data[kBytes - 2], '\0');
    munmap(mapping, kBytes);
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
    const std::string bytes = patternedBytes(std::size_t{16} << 20);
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
