#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/ply_reader.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace {

using test::kAllFormats;
using test::TestPly;

PlyReadResult load(const std::string& text) {
    return readPlyFromMemory({text.data(), text.size()}, "faces.ply");
}

// Four vertices and the given faces, each face a list of `indexType` indices.
std::string withFaces(PlyFormat format, const std::vector<std::vector<double>>& faces,
                      PlyScalarType indexType = PlyScalarType::Int32) {
    TestPly ply(format);
    ply.line("element vertex 4")
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element face " + std::to_string(faces.size()))
        .line("property list uchar " + scalarTypeName(indexType) + " vertex_indices")
        .endHeader();
    for (int i = 0; i < 4; ++i) {
        ply.value(PlyScalarType::Float32, i).value(PlyScalarType::Float32, 0);
        ply.value(PlyScalarType::Float32, 0).endLine();
    }
    for (const std::vector<double>& face : faces) {
        ply.value(PlyScalarType::UInt8, static_cast<double>(face.size()));
        for (double index : face) {
            ply.value(indexType, index);
        }
        ply.endLine();
    }
    return ply.str();
}

TEST(PlyFaces, OutOfRangeFacesAreDroppedWithOneWarning) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        const PlyReadResult result =
            load(withFaces(format, {{0, 1, 2}, {0, 1, 4}, {1, 2, 3}, {-1, 0, 1}, {0, 9, 1, 2}}));
        ASSERT_EQ(result.mesh.triangleCount(), 2U);
        EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
        EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(1, 2, 3));
        EXPECT_EQ(result.faceCount, 5U);
        ASSERT_EQ(result.warnings.size(), 1U);
        EXPECT_EQ(result.warnings[0],
                  "faces.ply: dropped 3 faces referencing a vertex out of range; the first is "
                  "face 1 with vertex index 4 (the file has 4 vertices)");
    }
}

// Triangles, quads and pentagons take different paths; an index of an unsigned type is never
// shown as negative.
TEST(PlyFaces, OutOfRangeIndicesAreReportedAsWritten) {
    for (PlyFormat format : kAllFormats) {
        for (const auto& face : {std::vector<double>{-7, 0, 1}, std::vector<double>{0, -7, 1, 2},
                                 std::vector<double>{0, 1, 2, 3, -7}}) {
            SCOPED_TRACE(formatName(format) + " " + std::to_string(face.size()));
            const PlyReadResult result = load(withFaces(format, {{0, 1, 2}, face}));
            ASSERT_EQ(result.warnings.size(), 1U);
            EXPECT_NE(result.warnings[0].find("face 1 with vertex index -7"), std::string::npos)
                << result.warnings[0];
            std::vector<double> unsignedFace = face;
            std::replace(unsignedFace.begin(), unsignedFace.end(), -7.0, 4294967289.0);
            const PlyReadResult asUnsigned =
                load(withFaces(format, {unsignedFace}, PlyScalarType::UInt32));
            ASSERT_EQ(asUnsigned.warnings.size(), 1U);
            EXPECT_NE(asUnsigned.warnings[0].find("face 0 with vertex index 4294967289"),
                      std::string::npos)
                << asUnsigned.warnings[0];
        }
    }
}

TEST(PlyFaces, FacesWithFewerThanThreeIndicesAreDroppedWithAWarning) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        const PlyReadResult result = load(withFaces(format, {{0, 1, 2}, {}, {1}, {2, 3}}));
        EXPECT_EQ(result.mesh.triangleCount(), 1U);
        ASSERT_EQ(result.warnings.size(), 1U);
        EXPECT_EQ(result.warnings[0],
                  "faces.ply: dropped 3 faces with fewer than 3 vertices; the first is face 1");
    }
}

TEST(PlyFaces, PolygonsAreFanTriangulated) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        const PlyReadResult result = load(withFaces(format, {{0, 1, 2, 3}, {3, 2, 1}}));
        ASSERT_EQ(result.mesh.triangleCount(), 3U);
        EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
        EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(0, 2, 3));
        EXPECT_EQ(result.mesh.triangles[2], glm::uvec3(3, 2, 1));
        EXPECT_TRUE(result.warnings.empty());
    }
}

TEST(PlyFaces, VertexIndexIsAnAcceptedName) {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uint8 uint32 vertex_index\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    EXPECT_EQ(load(text).mesh.triangles.at(0), glm::uvec3(0, 1, 2));
}

}  // namespace
}  // namespace igstudio
