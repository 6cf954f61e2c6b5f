#include <gtest/gtest.h>

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace ply_faces_test {

using test::kAllFormats;
using test::TestPly;

PlyReadResult load(const std::string& text) {
    return readPlyFromMemory({text.data(), text.size()}, "faces.ply");
}

// Four vertices and the given faces, each face a list of `indexType` indices.
std::string withFaces(PlyFormat format, const std::vector<std::vector<double>>& faces,
                      PlyScalarType indexType = PlyScalarType::Int32) {
    return test::verticesAndLists(format, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, "face",
                                  faces, PlyScalarType::UInt8, indexType);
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

// One polygon in the plane z = 0 (or x = 0 with `inYz`), listed from corner `start`.
std::string polygonFile(PlyFormat format, const std::vector<glm::vec2>& corners, std::size_t start,
                        bool inYz = false) {
    TestPly ply(format);
    ply.line("element vertex " + std::to_string(corners.size()))
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element face 1")
        .line("property list uchar int vertex_indices")
        .endHeader();
    for (const glm::vec2& c : corners) {
        const glm::vec3 p = inYz ? glm::vec3(0.0F, c.x, c.y) : glm::vec3(c.x, c.y, 0.0F);
        ply.value(PlyScalarType::Float32, p.x).value(PlyScalarType::Float32, p.y);
        ply.value(PlyScalarType::Float32, p.z).endLine();
    }
    ply.value(PlyScalarType::UInt8, static_cast<double>(corners.size()));
    for (std::size_t i = 0; i < corners.size(); ++i) {
        ply.value(PlyScalarType::Int32, static_cast<double>((start + i) % corners.size()));
    }
    ply.endLine();
    return ply.str();
}

// Each triangle's area along the polygon's normal: negative when wound against it.
std::vector<double> windedAreas(const Mesh& mesh, const glm::vec3& normal) {
    std::vector<double> areas;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 a = mesh.positions[t.x];
        const glm::vec3 b = mesh.positions[t.y];
        const glm::vec3 c = mesh.positions[t.z];
        areas.push_back(0.5 * glm::dot(glm::cross(b - a, c - a), normal));
    }
    return areas;
}

// Issue 23: the L-shaped hexagon was fanned into area 4 with a reversed triangle.
TEST(PlyFaces, ConcavePolygonsAreEarClippedWhicheverCornerComesFirst) {
    const std::vector<glm::vec2> ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    const std::vector<glm::vec2> dart = {{0, 0}, {2, 1}, {0, 2}, {0.5F, 1}};
    const std::vector<std::pair<std::vector<glm::vec2>, double>> shapes = {{ell, 3.0}, {dart, 1.5}};
    for (const auto& [corners, area] : shapes) {
        for (PlyFormat format : kAllFormats) {
            for (std::size_t start = 0; start < corners.size(); ++start) {
                for (bool inYz : {false, true}) {
                    SCOPED_TRACE(formatName(format) + " from corner " + std::to_string(start) +
                                 (inYz ? " in YZ" : " in XY"));
                    const Mesh mesh = load(polygonFile(format, corners, start, inYz)).mesh;
                    ASSERT_EQ(mesh.triangleCount(), corners.size() - 2);
                    double total = 0.0;
                    for (double a :
                         windedAreas(mesh, inYz ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1))) {
                        EXPECT_GT(a, 0.0);
                        total += a;
                    }
                    EXPECT_NEAR(total, area, 1e-6);
                }
            }
        }
    }
}

TEST(PlyFaces, ConvexPolygonsKeepTheirFan) {
    const std::vector<glm::vec2> hexagon = {{2, 0},  {1, 1.7F},   {-1, 1.7F},
                                            {-2, 0}, {-1, -1.7F}, {1, -1.7F}};
    const Mesh mesh = load(polygonFile(PlyFormat::BinaryLittleEndian, hexagon, 2)).mesh;
    ASSERT_EQ(mesh.triangleCount(), 4U);
    for (unsigned i = 0; i < 4; ++i) {
        EXPECT_EQ(mesh.triangles[i], glm::uvec3(2, (3 + i) % 6, (4 + i) % 6));
    }
}

TEST(PlyFaces, VertexIndexIsAnAcceptedName) {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uint8 uint32 vertex_index\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    EXPECT_EQ(load(text).mesh.triangles.at(0), glm::uvec3(0, 1, 2));
}

}  // namespace ply_faces_test
}  // namespace igstudio

namespace igstudio {
namespace ply_faces_test {

// Four vertices and the given face lines, written as they stand, indices of `indexType`.
std::string asciiFaceLines(const std::vector<std::string>& lines, const std::string& indexType) {
    std::string text =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float "
        "y\nproperty float z\nelement face " +
        std::to_string(lines.size()) + "\nproperty list uchar " + indexType +
        " vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    for (const std::string& line : lines) {
        text += line;
    }
    return text;
}

std::string outcome(const std::string& text) {
    try {
        const PlyReadResult result = load(text);
        std::string said = std::to_string(result.mesh.triangleCount()) + " triangles";
        for (const glm::uvec3& t : result.mesh.triangles) {
            said += " (" + std::to_string(t.x) + " " + std::to_string(t.y) + " " +
                    std::to_string(t.z) + ")";
        }
        for (const std::string& warning : result.warnings) {
            said += "; " + warning.substr(warning.find(": ") + 2);
        }
        return said;
    } catch (const LoadError& error) {
        return error.what();
    }
}

// "3 a b c" lines take a shortcut; every line it does not take must read as it always did.
TEST(PlyFaces, AsciiTriangleLinesOfEveryShapeReadAlike) {
    struct Case {
        std::string line;
        std::string indexType;
        std::string expected;
    };
    const std::string dropped =
        "1 triangles (0 1 2); dropped 1 face referencing a vertex out of range; the first is "
        "face 1 with vertex index ";
    const Case cases[] = {
        {"3 1 2 3\n", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3 1 2 3\r\n", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3 1 2 3", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3 1 2 3\r", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3 1 2 3 \n", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3  1\t2 3\n", "uint", "2 triangles (0 1 2) (1 2 3)"},
        {"  3 1 2 3\n", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3 +1 2 003\n", "int", "2 triangles (0 1 2) (1 2 3)"},
        {"3 1 2 3 0\n", "int",
         "faces.ply: line 15: face 1: too many values on the line: expected 4, found 5 (first "
         "extra value '0')"},
        {"3 1 2\n", "int",
         "faces.ply: line 15: face 1: too few values on the line: expected 4, found 3"},
        {"3 1 2 x\n", "int",
         "faces.ply: line 15: face 1: 'x' is not an integer (property vertex_indices)"},
        {"3 1 2 3x\n", "int",
         "faces.ply: line 15: face 1: '3x' is not an integer (property vertex_indices)"},
        {"3 1 2 2147483648\n", "int",
         "faces.ply: line 15: face 1: value '2147483648' is out of range for int32 (property "
         "vertex_indices)"},
        {"3 1 2 4294967295\n", "uint", dropped + "4294967295 (the file has 4 vertices)"},
        {"3 1 2 4294967296\n", "uint",
         "faces.ply: line 15: face 1: value '4294967296' is out of range for uint32 (property "
         "vertex_indices)"},
        {"3 1 2 12345678901\n", "uint",
         "faces.ply: line 15: face 1: value '12345678901' is out of range for uint32 (property "
         "vertex_indices)"},
        {"3 1 -2 3\n", "int", dropped + "-2 (the file has 4 vertices)"},
        {"3 1 2 7\n", "int", dropped + "7 (the file has 4 vertices)"},
        {"4 0 1 2 3\n", "int", "3 triangles (0 1 2) (0 1 2) (0 2 3)"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.line);
        EXPECT_EQ(outcome(asciiFaceLines({"3 0 1 2\n", c.line}, c.indexType)), c.expected);
    }
}

}  // namespace ply_faces_test
}  // namespace igstudio
