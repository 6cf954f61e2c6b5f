#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply_reader.hpp"

namespace igstudio {
namespace {

// A body with an unknown element before the vertices, polygons, dropped faces and an
// unknown element at the end: every way a split between threads can go wrong.
std::string bigAsciiFile(std::size_t vertices) {
    std::string text =
        "ply\nformat ascii 1.0\nelement note 3\nproperty uchar n\nelement vertex " +
        std::to_string(vertices) +
        "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
        std::to_string(vertices) +
        "\nproperty list uchar int vertex_indices\nelement tail 2\nproperty float w\n"
        "end_header\n1\n2\n3\n";
    for (std::size_t i = 0; i < vertices; ++i) {
        text +=
            std::to_string(i) + " " + std::to_string(i % 7) + ".5 -" + std::to_string(i % 3) + "\n";
    }
    for (std::size_t f = 0; f < vertices; ++f) {
        const std::size_t a = f;
        const std::size_t b = (f + 1) % vertices;
        const std::size_t c = (f + 2) % vertices;
        if (f % 11 == 0) {
            text += "4 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) +
                    " " + std::to_string((f + 3) % vertices) + "\n";
        } else if (f % 13 == 0) {
            text += "3 " + std::to_string(a) + " " + std::to_string(vertices + f) + " 0\n";
        } else {
            text +=
                "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
        }
    }
    return text + "0.5\n1.5\n";
}

PlyReadResult loadWith(const std::string& text, unsigned threads) {
    PlyReadOptions options;
    options.threads = threads;
    options.minBytesPerThread = 1;
    return readPlyFromMemory({text.data(), text.size()}, "big.ply", options);
}

std::string errorWith(const std::string& text, unsigned threads) {
    try {
        static_cast<void>(loadWith(text, threads));
    } catch (const LoadError& error) {
        return error.what();
    }
    return "loaded";
}

TEST(PlyThreads, SplitAsciiBodiesGiveTheSameMeshAndWarnings) {
    const std::string text = bigAsciiFile(2000);
    const PlyReadResult single = loadWith(text, 1);
    ASSERT_EQ(single.mesh.vertexCount(), 2000U);
    ASSERT_EQ(single.warnings.size(), 1U);
    for (unsigned threads : {2U, 3U, 7U, 64U}) {
        SCOPED_TRACE(threads);
        const PlyReadResult split = loadWith(text, threads);
        EXPECT_EQ(split.mesh.positions, single.mesh.positions);
        EXPECT_EQ(split.mesh.triangles, single.mesh.triangles);
        EXPECT_EQ(split.warnings, single.warnings);
    }
}

TEST(PlyThreads, SplitAsciiBodiesReportTheFirstErrorInTheFile) {
    std::string text = bigAsciiFile(2000);
    const std::size_t early = text.find("\n17 ");
    const std::size_t late = text.find("\n1900 ");
    text[late + 2] = 'x';
    text[early + 2] = 'y';
    const std::string single = errorWith(text, 1);
    EXPECT_EQ(single, "big.ply: line 34: vertex 17: '1y' is not a number (property x)");
    for (unsigned threads : {2U, 5U, 64U}) {
        EXPECT_EQ(errorWith(text, threads), single) << threads;
    }
    const std::string whole = bigAsciiFile(2000);
    const std::string truncated = whole.substr(0, whole.rfind('\n', whole.size() - 200) + 1);
    const std::string message = errorWith(truncated, 1);
    EXPECT_NE(message.find("unexpected end of file"), std::string::npos) << message;
    for (unsigned threads : {2U, 5U, 64U}) {
        EXPECT_EQ(errorWith(truncated, threads), message) << threads;
    }
}

// Found by ply_fuzz (tests/corpus/ply/split_after_last_line_without_break.ply): a split that
// falls inside a last line with no line break made an empty chunk that counted that line twice.
TEST(PlyThreads, ALastLineWithoutLineBreakIsCountedOnce) {
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nelement note 2\nproperty list uchar int ids\nend_header\n";
    const std::string truncated = header + "0 0 0\n0000000000";
    const std::string expected =
        "big.ply: line 12: note 1: unexpected end of file: 1 more line of element note expected";
    const std::string complete = header + "0 0 0\n0\n2 7 8";
    for (unsigned threads : {1U, 2U, 3U, 5U, 64U}) {
        SCOPED_TRACE(threads);
        EXPECT_EQ(errorWith(truncated, threads), expected);
        EXPECT_EQ(errorWith(complete, threads), "loaded");
    }
}

// Binary with the faces read by their own thread: every face 13 bytes, so the byte count alone
// cannot tell triangles from a quad next to a two-index face.
std::string binaryFile(const std::vector<std::vector<std::int32_t>>& faces, float lastZ) {
    std::string text =
        "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nelement face " +
        std::to_string(faces.size()) +
        "\nproperty list uchar int vertex_indices\nelement tail 1\nproperty short w\n"
        "end_header\n";
    for (int i = 0; i < 4; ++i) {
        const float xyz[3] = {static_cast<float>(i), 1.0F, i == 3 ? lastZ : 0.0F};
        text.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
    }
    for (const std::vector<std::int32_t>& face : faces) {
        text += static_cast<char>(face.size());
        text.append(reinterpret_cast<const char*>(face.data()), face.size() * 4);
    }
    return text + "ab";
}

TEST(PlyThreads, BinaryFacesOnTheirOwnThreadGiveTheSameResult) {
    const std::vector<std::vector<std::vector<std::int32_t>>> cases = {
        {{0, 1, 2}, {1, 2, 3}, {0, 9, 1}, {3, 2, 1}},
        {{0, 1, 2, 3}, {0, 1}, {1, 2, 3}},
    };
    for (const auto& faces : cases) {
        const std::string text = binaryFile(faces, 0.5F);
        const PlyReadResult single = loadWith(text, 1);
        const PlyReadResult split = loadWith(text, 2);
        EXPECT_EQ(split.mesh.positions, single.mesh.positions);
        EXPECT_EQ(split.mesh.triangles, single.mesh.triangles);
        EXPECT_EQ(split.warnings, single.warnings);
        EXPECT_EQ(single.mesh.triangleCount(), 3U);
    }
    const std::string bad = binaryFile({{0, 1, 2}}, std::numeric_limits<float>::infinity());
    EXPECT_NE(errorWith(bad, 1).find("vertex 3: property z is not a finite number"),
              std::string::npos);
    EXPECT_EQ(errorWith(bad, 2), errorWith(bad, 1));
}

}  // namespace
}  // namespace igstudio
