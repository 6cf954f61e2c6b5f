// Issue 18: the reader reads what the header declares and stops. Bytes after the last element
// of a regular file are not read: the model loads as declared, with one warning that names the
// byte (and for ascii the line) where they start and how many there are, whatever they hold
// and however many threads read the body. Errors inside the body keep their messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"
#include "temporary_file.hpp"

namespace igstudio {
namespace {

using test::TemporaryFile;
using test::TestPly;

constexpr std::size_t kQuads = 100;
constexpr std::size_t kVertices = 2 * (kQuads + 1);
constexpr std::size_t kFaces = 2 * kQuads;

// A strip of quads, two triangles each; vertex `badVertex` has a y that is not a number.
std::string strip(PlyFormat format, std::size_t badVertex = kVertices) {
    TestPly ply(format);
    ply.line("element vertex " + std::to_string(kVertices))
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element face " + std::to_string(kFaces))
        .line("property list uchar int vertex_indices")
        .endHeader();
    for (std::size_t v = 0; v < kVertices; ++v) {
        const double y =
            v == badVertex ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(v % 2);
        ply.value(PlyScalarType::Float32, static_cast<double>(v / 2))
            .value(PlyScalarType::Float32, y)
            .value(PlyScalarType::Float32, 0.5)
            .endLine();
    }
    for (std::size_t q = 0; q < kQuads; ++q) {
        const auto a = static_cast<double>(2 * q);
        ply.value(PlyScalarType::UInt8, 3)
            .value(PlyScalarType::Int32, a)
            .value(PlyScalarType::Int32, a + 1)
            .value(PlyScalarType::Int32, a + 2)
            .endLine();
        ply.value(PlyScalarType::UInt8, 3)
            .value(PlyScalarType::Int32, a + 1)
            .value(PlyScalarType::Int32, a + 3)
            .value(PlyScalarType::Int32, a + 2)
            .endLine();
    }
    return ply.str();
}

// Bytes of every value, line breaks and NULs among them, more of them than the model has:
// several of the threads' chunks hold nothing else.
std::string garbage() {
    std::string bytes(8192, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        bytes[i] = static_cast<char>(i * 37 + 11);
    }
    return bytes;
}

// Faces the header does not count: text that would parse as the body's own lines.
std::string extraFaces() {
    std::string text;
    for (int i = 0; i < 50; ++i) {
        text += "3 0 1 2\n";
    }
    return text;
}

PlyReadOptions withThreads(unsigned threads) {
    PlyReadOptions options;
    options.threads = threads;
    options.minBytesPerThread = 1;  // split even these small bodies between the threads
    return options;
}

// The warning for `ignored` bytes after `model`, the whole file in front of them.
std::string expectedWarning(const std::string& file, const std::string& model, std::size_t ignored,
                            PlyFormat format) {
    std::string where = file + ": byte " + std::to_string(model.size());
    if (format == PlyFormat::Ascii) {
        const std::size_t headerEnd = model.find("end_header\n") + 11;
        const auto headerLines = static_cast<std::size_t>(std::count(
            model.begin(), model.begin() + static_cast<std::ptrdiff_t>(headerEnd), '\n'));
        where += " (line " + std::to_string(headerLines + kVertices + kFaces + 1) + ")";
    }
    return where + ": " + std::to_string(ignored) +
           " bytes after the last element the header declares were not read";
}

std::string errorReading(const std::string& bytes, unsigned threads) {
    const TemporaryFile file(bytes);
    try {
        static_cast<void>(readPly(file.path(), withThreads(threads)));
    } catch (const LoadError& error) {
        const std::string message = error.what();
        return message.substr(file.path().string().size());  // the same file name each time
    }
    return "loaded";
}

TEST(PlyTrailing, BytesAfterTheLastElementOfAFileAreOneWarningInEveryFormat) {
    for (PlyFormat format : test::kAllFormats) {
        const std::string model = strip(format);
        const PlyReadResult declared = readPlyFromMemory({model.data(), model.size()}, "m.ply");
        ASSERT_EQ(declared.mesh.vertexCount(), kVertices);
        ASSERT_EQ(declared.mesh.triangleCount(), kFaces);
        ASSERT_TRUE(declared.warnings.empty());
        for (const std::string& trailing : {extraFaces(), garbage()}) {
            const TemporaryFile file(model + trailing);
            for (unsigned threads : {1U, 2U}) {
                SCOPED_TRACE(formatName(format) + ", " + std::to_string(threads) + " threads, " +
                             std::to_string(trailing.size()) + " bytes after the model");
                const PlyReadResult read = readPly(file.path(), withThreads(threads));
                EXPECT_EQ(read.mesh.positions, declared.mesh.positions);
                EXPECT_EQ(read.mesh.triangles, declared.mesh.triangles);
                EXPECT_EQ(read.faceCount, kFaces);
                EXPECT_EQ(read.warnings,
                          std::vector<std::string>{expectedWarning(file.path().string(), model,
                                                                   trailing.size(), format)});
            }
        }
    }
}

// The chunks of a threaded ascii read start at line breaks picked by size: as the trailing
// text grows, a chunk boundary falls before, at and after the end of the last element, and
// whole chunks come to hold only trailing lines.
TEST(PlyTrailing, AnAsciiWarningIsTheSameWhereverTheThreadsSplitTheBody) {
    const std::string model = strip(PlyFormat::Ascii);
    std::string trailing;
    for (std::size_t lines = 1; lines <= 120; ++lines) {
        trailing += lines % 7 == 0 ? "\n" : "9 extra\n";
        const std::string bytes = model + trailing;
        const std::string expected = expectedWarning("", model, trailing.size(), PlyFormat::Ascii);
        for (unsigned threads : {1U, 2U, 3U}) {
            SCOPED_TRACE(std::to_string(lines) + " lines, " + std::to_string(threads) + " threads");
            const PlyReadResult read =
                readPlyFromMemory({bytes.data(), bytes.size()}, "", withThreads(threads));
            EXPECT_EQ(read.mesh.triangleCount(), kFaces);
            EXPECT_EQ(read.warnings, std::vector<std::string>{expected});
        }
    }
}

TEST(PlyTrailing, BlankLinesAfterAnAsciiBodyAreNoData) {
    const std::string model = strip(PlyFormat::Ascii);
    const TemporaryFile file(model + "\n \t\r\n\n");
    for (unsigned threads : {1U, 2U}) {
        const PlyReadResult read = readPly(file.path(), withThreads(threads));
        EXPECT_EQ(read.mesh.triangleCount(), kFaces);
        EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
    }
}

TEST(PlyTrailing, ErrorsInsideTheBodyKeepTheirMessages) {
    for (PlyFormat format : test::kAllFormats) {
        const std::string bad = strip(format, 150);
        const std::string alone = errorReading(bad, 1);
        const std::string expected =
            format == PlyFormat::Ascii
                ? ": line 160: vertex 150: property y is not a finite "
                  "number: 'nan'"
                : ": byte " + std::to_string(bad.find("end_header\n") + 11 + 150 * 12 + 4) +
                      ": vertex 150: property y is not a finite number";
        EXPECT_EQ(alone, expected);
        for (unsigned threads : {1U, 2U}) {
            SCOPED_TRACE(formatName(format) + ", " + std::to_string(threads) + " threads");
            EXPECT_EQ(errorReading(bad + extraFaces(), threads), alone);
            EXPECT_EQ(errorReading(bad + garbage(), threads), alone);
        }
        // A body shorter than its header (the last face missing): the end of the data.
        const std::string model = strip(format);
        const std::string cut =
            model.substr(0, model.size() - (format == PlyFormat::Ascii ? 14 : 13));
        EXPECT_NE(errorReading(cut, 1).find("face 199: unexpected end of file"), std::string::npos)
            << errorReading(cut, 1);
        EXPECT_EQ(errorReading(cut, 2), errorReading(cut, 1));
    }
}

}  // namespace
}  // namespace igstudio
