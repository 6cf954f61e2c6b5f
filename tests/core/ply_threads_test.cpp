#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"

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

namespace igstudio {
namespace {

// A binary body of `vertices` vertices and the given faces, with elements around them as
// `layout` says: a list-free element first ("before"), the vertices after the faces
// ("vertices last"), a short-counted list of extra indices on each face ("face extras"), an
// element with lists at the end ("tail"). Faces of any size: read on their own thread from
// where they start whenever the elements before them have fixed sizes.
struct BinaryLayout {
    bool before = false;
    bool verticesLast = false;
    bool faceExtras = false;
    bool tail = false;
};

std::string binaryPolygons(PlyFormat format, std::size_t vertices,
                           const std::vector<std::vector<std::int64_t>>& faces,
                           const BinaryLayout& layout, std::size_t badVertex = ~std::size_t{0}) {
    test::TestPly ply(format);
    const std::string vertexHeader = "element vertex " + std::to_string(vertices) +
                                     "\nproperty float x\nproperty float y\nproperty float z";
    std::string faceHeader =
        "element face " + std::to_string(faces.size()) + "\nproperty list uchar int vertex_indices";
    if (layout.faceExtras) {
        faceHeader += "\nproperty list ushort uint extras";
    }
    if (layout.before) {
        ply.line("element before 3").line("property double d");
    }
    ply.line(layout.verticesLast ? faceHeader : vertexHeader)
        .line(layout.verticesLast ? vertexHeader : faceHeader);
    if (layout.tail) {
        ply.line("element tail 2").line("property list uchar float w");
    }
    ply.endHeader();
    auto writeVertices = [&] {
        for (std::size_t v = 0; v < vertices; ++v) {
            const double y = v == badVertex ? std::numeric_limits<double>::infinity() : v % 7;
            ply.value(PlyScalarType::Float32, static_cast<double>(v))
                .value(PlyScalarType::Float32, y)
                .value(PlyScalarType::Float32, -0.5);
        }
    };
    auto writeFaces = [&] {
        for (std::size_t f = 0; f < faces.size(); ++f) {
            ply.value(PlyScalarType::UInt8, static_cast<double>(faces[f].size()));
            for (const std::int64_t index : faces[f]) {
                ply.value(PlyScalarType::Int32, static_cast<double>(index));
            }
            if (layout.faceExtras) {
                ply.value(PlyScalarType::UInt16, static_cast<double>(f % 3));
                for (std::size_t k = 0; k < f % 3; ++k) {
                    ply.value(PlyScalarType::UInt32, 7);
                }
            }
        }
    };
    if (layout.before) {
        for (int k = 0; k < 3; ++k) {
            ply.value(PlyScalarType::Float64, k);
        }
    }
    if (layout.verticesLast) {
        writeFaces();
        writeVertices();
    } else {
        writeVertices();
        writeFaces();
    }
    if (layout.tail) {
        ply.value(PlyScalarType::UInt8, 1).value(PlyScalarType::Float32, 2);
        ply.value(PlyScalarType::UInt8, 0);
    }
    return ply.str();
}

// Quads, pentagons, triangles, and faces that are dropped: too few corners, a corner out of
// range or negative.
std::vector<std::vector<std::int64_t>> mixedFaces(std::size_t vertices, std::size_t count) {
    std::vector<std::vector<std::int64_t>> faces;
    for (std::size_t f = 0; f < count; ++f) {
        const auto a = static_cast<std::int64_t>(f % (vertices - 5));
        switch (f % 9) {
            case 0:
                faces.push_back({a, a + 1, a + 2});
                break;
            case 1:
                faces.push_back({a, a + 1, a + 2, a + 3, a + 4});
                break;
            case 2:
                faces.push_back(f % 2 == 0 ? std::vector<std::int64_t>{a, a + 1}
                                           : std::vector<std::int64_t>{});
                break;
            case 3:
                faces.push_back({a, static_cast<std::int64_t>(vertices) + 3, a + 1});
                break;
            case 4:
                faces.push_back({a, -2, a + 1, a + 2});
                break;
            default:
                faces.push_back({a, a + 1, a + 2, a + 3});
        }
    }
    return faces;
}

TEST(PlyThreads, BinaryPolygonsOnTheirOwnThreadGiveTheSameResult) {
    const std::size_t vertices = 3000;
    const auto faces = mixedFaces(vertices, 5000);
    for (PlyFormat format : {PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
        for (const BinaryLayout layout :
             {BinaryLayout{}, BinaryLayout{true, false, false, true},
              BinaryLayout{false, true, false, false}, BinaryLayout{true, false, true, false}}) {
            SCOPED_TRACE(formatName(format) + " before " + std::to_string(layout.before) +
                         " vertices last " + std::to_string(layout.verticesLast) + " extras " +
                         std::to_string(layout.faceExtras) + " tail " +
                         std::to_string(layout.tail));
            const std::string text = binaryPolygons(format, vertices, faces, layout);
            const PlyReadResult single = loadWith(text, 1);
            ASSERT_EQ(single.mesh.vertexCount(), vertices);
            // Per 9 faces: 1 + 3 + 0 + 0 + 0 + 4 x 2 triangles; the 5 left over make 1 + 3.
            EXPECT_EQ(single.mesh.triangleCount(), 5000 / 9 * 12 + 1 + 3);
            ASSERT_EQ(single.warnings.size(), 2U);
            const PlyReadResult split = loadWith(text, 2);
            EXPECT_EQ(split.mesh.positions, single.mesh.positions);
            EXPECT_EQ(split.mesh.triangles, single.mesh.triangles);
            EXPECT_EQ(split.warnings, single.warnings);
        }
    }
}

// Quads and, every 100th face, an empty one: the faces' size predicts 1,960 triangles (as if
// every face had three corners or more) where they make 1,980, so the array has to grow while
// the faces are read.
TEST(PlyThreads, BinaryFacesThatOutgrowTheirReservationStillReadWhole) {
    const std::size_t vertices = 300;
    std::vector<std::vector<std::int64_t>> faces(1000);
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const auto a = static_cast<std::int64_t>(f % 290);
        if (f % 100 != 99) {
            faces[f] = {a, a + 1, a + 2, a + 3};
        }
    }
    const std::string text =
        binaryPolygons(PlyFormat::BinaryLittleEndian, vertices, faces, BinaryLayout{});
    for (unsigned threads : {1U, 2U}) {
        const PlyReadResult read = loadWith(text, threads);
        ASSERT_EQ(read.mesh.triangleCount(), 1980U);
        EXPECT_EQ(read.mesh.triangles[1979], glm::uvec3(998 % 290, 998 % 290 + 2, 998 % 290 + 3));
        EXPECT_EQ(read.warnings.size(), 1U);  // the empty faces, dropped
    }
}

// Found by ply_fuzz (tests/corpus/ply/binary_points_with_trailing_bytes.ply): with no face
// element, planning the faces' thread looked up the face element anyway.
TEST(PlyThreads, BinaryPointSetsReadTheSameOnAnyThreads) {
    const std::string points =
        binaryPolygons(PlyFormat::BinaryLittleEndian, 3000, {}, BinaryLayout{});
    std::string noFaces = points;
    noFaces.replace(noFaces.find("element face 0\n"), 15, "");
    noFaces.replace(noFaces.find("property list uchar int vertex_indices\n"), 39, "");
    for (unsigned threads : {1U, 2U}) {
        SCOPED_TRACE(threads);
        const PlyReadResult read = loadWith(noFaces, threads);
        EXPECT_EQ(read.mesh.vertexCount(), 3000U);
        EXPECT_EQ(read.mesh.triangleCount(), 0U);
        const PlyReadResult trailing = loadWith(noFaces + "abc", threads);
        EXPECT_EQ(trailing.mesh.positions, read.mesh.positions);
        EXPECT_EQ(trailing.warnings,
                  std::vector<std::string>{"big.ply: byte " + std::to_string(noFaces.size()) +
                                           ": 3 bytes after the last element the header "
                                           "declares were not read"});
    }
}

TEST(PlyThreads, BinaryPolygonsOnTheirOwnThreadReportTheFirstErrorInTheFile) {
    const std::size_t vertices = 3000;
    auto faces = mixedFaces(vertices, 5000);
    const std::string good =
        binaryPolygons(PlyFormat::BinaryLittleEndian, vertices, faces, BinaryLayout{});
    // A vertex that is not finite, before a face list that runs past the end of the file.
    const std::string both =
        binaryPolygons(PlyFormat::BinaryLittleEndian, vertices, faces, BinaryLayout{}, 2500)
            .substr(0, good.size() - 3);
    const std::string single = errorWith(both, 1);
    EXPECT_NE(single.find("vertex 2500: property y is not a finite number"), std::string::npos)
        << single;
    EXPECT_EQ(errorWith(both, 2), single);
    const std::string truncated = good.substr(0, good.size() - 3);
    const std::string facesOnly = errorWith(truncated, 1);
    EXPECT_NE(facesOnly.find("face 4999"), std::string::npos) << facesOnly;
    EXPECT_EQ(errorWith(truncated, 2), facesOnly);
    // Bytes after the last face are no error, but still after a vertex's.
    const std::string trailing = both + "x";
    EXPECT_EQ(errorWith(trailing, 1), errorWith(both, 1));
    EXPECT_EQ(errorWith(trailing, 2), errorWith(both, 1));
    const std::string goodThenX = good + "x";
    const PlyReadResult whole = loadWith(good, 1);
    for (unsigned threads : {1U, 2U}) {
        const PlyReadResult read = loadWith(goodThenX, threads);
        EXPECT_EQ(read.mesh.triangles, whole.mesh.triangles);
        ASSERT_EQ(read.warnings.size(), whole.warnings.size() + 1);
        EXPECT_EQ(read.warnings[0], "big.ply: byte " + std::to_string(good.size()) +
                                        ": 1 byte after the last element the header declares "
                                        "was not read");
    }
}

}  // namespace
}  // namespace igstudio
