#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace ply_one_based_test {

using test::kAllFormats;

// A 3 x 3 grid of vertices with its faces as quads or as triangles, every index plus `base`.
std::string grid(PlyFormat format, int base, bool quads, PlyScalarType indexType) {
    std::vector<std::vector<double>> faces;
    for (int row = 0; row < 2; ++row) {
        for (int column = 0; column < 2; ++column) {
            const double a = row * 3 + column + base;
            if (quads) {
                faces.push_back({a, a + 1, a + 4, a + 3});
            } else {
                faces.push_back({a, a + 1, a + 4});
                faces.push_back({a, a + 4, a + 3});
            }
        }
    }
    std::vector<glm::vec3> vertices;
    for (int i = 0; i < 9; ++i) {
        vertices.emplace_back(i % 3, i / 3, 0.5F * static_cast<float>(i));
    }
    return test::verticesAndLists(format, vertices, "face", faces, PlyScalarType::UInt8, indexType);
}

PlyReadResult load(const std::string& text, unsigned threads = 1) {
    return test::readSplitPly(text, "grid.ply", threads);
}

TEST(PlyOneBased, AFileCountingFromOneIsReadAsItsZeroBasedTwinWithOneWarning) {
    for (PlyFormat format : kAllFormats) {
        for (bool quads : {false, true}) {
            for (PlyScalarType type : {PlyScalarType::Int32, PlyScalarType::UInt32}) {
                for (unsigned threads : {1U, 2U}) {
                    SCOPED_TRACE(formatName(format) + (quads ? " quads " : " triangles ") +
                                 scalarTypeName(type) + " threads " + std::to_string(threads));
                    const PlyReadResult zero = load(grid(format, 0, quads, type), threads);
                    const PlyReadResult one = load(grid(format, 1, quads, type), threads);
                    EXPECT_TRUE(zero.warnings.empty());
                    ASSERT_EQ(one.mesh.triangleCount(), 8U);
                    EXPECT_EQ(one.mesh.positions, zero.mesh.positions);
                    EXPECT_EQ(one.mesh.triangles, zero.mesh.triangles);
                    ASSERT_EQ(one.warnings.size(), 1U);
                    EXPECT_EQ(one.warnings[0],
                              "grid.ply: the faces number the vertices from 1 (no index is 0 and "
                              "the largest is 9, the vertex count): read them as 1-based, every "
                              "index minus one");
                }
            }
        }
    }
}

// Only a face list that never uses 0 and whose out-of-range indices all stop at the vertex
// count is read from 1; any other out-of-range face is dropped as before.
TEST(PlyOneBased, OtherOutOfRangeFacesAreStillDropped) {
    const auto faces = [](const std::string& lines, int count) {
        return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nelement face " +
               std::to_string(count) +
               "\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n"
               "0 1 0\n" +
               lines;
    };
    struct Case {
        std::string lines;
        int count;
        std::size_t kept;
    };
    const Case cases[] = {
        {"3 0 1 2\n3 1 2 4\n", 2, 1},           // uses 0: zero-based, face 1 dropped
        {"3 1 2 3\n3 2 3 5\n", 2, 1},           // 5 is past the count even from 1
        {"3 1 2 3\n4 1 2 3 5\n", 2, 1},         // the same in a quad
        {"3 1 2 3\n3 2 3 -1\n", 2, 1},          // negative
        {"3 1 2 3\n3 1 2 0\n3 2 3 4\n", 3, 2},  // a 0 in a face that is in range
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.lines);
        const std::string text = faces(c.lines, c.count);
        const PlyReadResult result = readPlyFromMemory({text.data(), text.size()}, "f.ply");
        EXPECT_EQ(result.mesh.triangleCount(), c.kept);
        ASSERT_EQ(result.warnings.size(), 1U);
        EXPECT_NE(result.warnings[0].find("referencing a vertex out of range"), std::string::npos)
            << result.warnings[0];
    }
}

// A quad whose indices are all in range from 1 counts as such, so a 1-based file of quads
// and triangles is read whole.
TEST(PlyOneBased, MixedPolygonsCountingFromOne) {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
        "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 0\n4 1 2 3 4\n3 3 4 5\n";
    const PlyReadResult result = readPlyFromMemory({text.data(), text.size()}, "m.ply");
    ASSERT_EQ(result.mesh.triangleCount(), 3U);
    EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(0, 2, 3));
    EXPECT_EQ(result.mesh.triangles[2], glm::uvec3(2, 3, 4));
    ASSERT_EQ(result.warnings.size(), 1U);
}

}  // namespace ply_one_based_test
}  // namespace igstudio
