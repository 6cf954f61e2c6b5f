// PLY faces stored as triangle strips ("element tristrips", as the Stanford and Georgia Tech
// scans have them): every list type, ascii and both byte orders, one thread and several.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace ply_strips_test {

using test::kAllFormats;

// Six vertices and the strip `lists`, counted by `countType`, of `indexType` items.
std::string withStrips(PlyFormat format, const std::vector<std::vector<double>>& lists,
                       PlyScalarType countType, PlyScalarType indexType,
                       const std::string& extraProperty = "") {
    std::vector<glm::vec3> vertices;
    for (int i = 0; i < 6; ++i) {
        vertices.emplace_back(i % 2, i / 2, 0);
    }
    return test::verticesAndLists(format, vertices, "tristrips", lists, countType, indexType,
                                  extraProperty);
}

PlyReadResult load(const std::string& text, unsigned threads = 1) {
    return test::readSplitPly(text, "strips.ply", threads);
}

// -1 restarts; the strip 0 1 2 3 4 5 makes (0 1 2) (2 1 3) (2 3 4) (4 3 5), all wound alike.
TEST(PlyStrips, EveryListTypeFormatAndThreadCountGivesTheSameTriangles) {
    const std::vector<glm::uvec3> expected = {
        {0, 1, 2}, {2, 1, 3}, {2, 3, 4}, {4, 3, 5}, {5, 4, 0}};
    for (PlyFormat format : kAllFormats) {
        for (PlyScalarType countType :
             {PlyScalarType::UInt8, PlyScalarType::Int16, PlyScalarType::UInt32}) {
            for (PlyScalarType indexType :
                 {PlyScalarType::Int8, PlyScalarType::Int16, PlyScalarType::Int32}) {
                for (unsigned threads : {1U, 4U}) {
                    SCOPED_TRACE(formatName(format) + " " + scalarTypeName(countType) + " " +
                                 scalarTypeName(indexType) + " " + std::to_string(threads));
                    const PlyReadResult result = load(
                        withStrips(format, {{0, 1, 2, 3, 4, 5, -1, 5, 4, 0}}, countType, indexType),
                        threads);
                    EXPECT_EQ(result.mesh.triangles, expected);
                    EXPECT_EQ(result.faceCount, expected.size());
                    EXPECT_TRUE(result.warnings.empty());
                }
            }
        }
    }
}

// Unsigned lists cannot hold -1: its bits, the type's largest value, restart them.
TEST(PlyStrips, UnsignedListsRestartAtTheLargestValue) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        EXPECT_EQ(load(withStrips(format, {{0, 1, 2, 255, 3, 4, 5}}, PlyScalarType::UInt8,
                                  PlyScalarType::UInt8))
                      .mesh.triangles,
                  (std::vector<glm::uvec3>{{0, 1, 2}, {3, 4, 5}}));
        EXPECT_EQ(load(withStrips(format, {{0, 1, 2, 4294967295.0, 3, 4, 5}}, PlyScalarType::UInt8,
                                  PlyScalarType::UInt32))
                      .mesh.triangles,
                  (std::vector<glm::uvec3>{{0, 1, 2}, {3, 4, 5}}));
    }
}

// Strips are joined by repeating a corner: those triangles have no area and are left out, and
// the winding goes on counting through them.
TEST(PlyStrips, DegenerateJoinsAreLeftOutAndOtherPropertiesSkipped) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        const PlyReadResult result =
            load(withStrips(format, {{0, 1, 2, 2, 3, 3, 4, 5}, {}, {1, 2}, {3, 4, 5}},
                            PlyScalarType::UInt8, PlyScalarType::Int32, "flags"));
        EXPECT_EQ(result.mesh.triangles,
                  (std::vector<glm::uvec3>{{0, 1, 2}, {4, 3, 5}, {3, 4, 5}}));
        EXPECT_EQ(result.faceCount, 3U);  // the triangles: the joins were never faces
        EXPECT_TRUE(result.warnings.empty());
    }
}

TEST(PlyStrips, TrianglesOutOfRangeAreDroppedWithTheStripNamed) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        const PlyReadResult result = load(withStrips(format, {{0, 1, 2}, {0, 1, 2, 9, 3, 4}},
                                                     PlyScalarType::UInt8, PlyScalarType::Int32));
        EXPECT_EQ(result.mesh.triangles, (std::vector<glm::uvec3>{{0, 1, 2}, {0, 1, 2}}));
        // The faces of strips are their triangles: 2 kept and 3 dropped.
        EXPECT_EQ(result.faceCount, 5U);
        EXPECT_EQ(result.droppedFaces, 3U);
        ASSERT_EQ(result.warnings.size(), 1U);
        EXPECT_EQ(result.warnings[0],
                  "strips.ply: dropped 3 faces referencing a vertex out of range; the first is "
                  "face 1 with vertex index 9 (the file has 6 vertices)");
    }
}

TEST(PlyStrips, ErrorsNameTheElementAndWhere) {
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement tristrips 1\n";
    const auto errorOf = [](const std::string& text) {
        try {
            static_cast<void>(load(text));
        } catch (const LoadError& error) {
            return std::string(error.what());
        }
        return std::string();
    };
    EXPECT_EQ(errorOf(header + "property list int float vertex_indices\nend_header\n"),
              "strips.ply: line 7: tristrips property 'vertex_indices' has non-integer items "
              "(float32)");
    EXPECT_EQ(errorOf(header + "property int vertex_indices\nend_header\n"),
              "strips.ply: line 7: tristrips property 'vertex_indices' must be a list");
    EXPECT_EQ(
        errorOf(header + "property list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                         "4 0 1 x 2\n"),
        "strips.ply: line 13: tristrips 0: 'x' is not an integer (property "
        "vertex_indices)");
    const std::string binary = withStrips(PlyFormat::BinaryLittleEndian, {{0, 1, 2, 3}},
                                          PlyScalarType::Int32, PlyScalarType::Int32);
    EXPECT_EQ(errorOf(binary.substr(0, binary.size() - 2)),
              "strips.ply: byte 252: tristrips 0: list count 4 runs past the end of the file "
              "(property vertex_indices: 16 bytes needed, 14 left)");
}

}  // namespace ply_strips_test
}  // namespace igstudio
