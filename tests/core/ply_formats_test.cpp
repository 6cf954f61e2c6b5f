#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace ply_formats_test {

using test::kAllFormats;
using test::kAllTypes;
using test::kIntegerTypes;
using test::TestPly;

PlyReadResult load(const std::string& text) {
    return readPlyFromMemory({text.data(), text.size()}, "test.ply");
}

// Small exact values every scalar type holds: 0..120 fits int8.
glm::vec3 cornerOf(std::size_t i) {
    return {static_cast<float>(i), static_cast<float>(2 * i + 1), static_cast<float>(100 - i)};
}

struct Combination {
    PlyFormat format;
    PlyScalarType coordinate;
    PlyScalarType count;
    PlyScalarType index;
    std::size_t faceSize;
};

std::string makeFile(const Combination& c, std::size_t vertices, std::size_t faces) {
    TestPly ply(c.format);
    ply.line("element vertex " + std::to_string(vertices));
    for (const char* name : {"x", "y", "z"}) {
        ply.line("property " + scalarTypeName(c.coordinate) + " " + name);
    }
    ply.line("element face " + std::to_string(faces));
    ply.line("property list " + scalarTypeName(c.count) + " " + scalarTypeName(c.index) +
             " vertex_indices");
    ply.endHeader();
    for (std::size_t i = 0; i < vertices; ++i) {
        const glm::vec3 p = cornerOf(i);
        ply.value(c.coordinate, p.x).value(c.coordinate, p.y).value(c.coordinate, p.z).endLine();
    }
    for (std::size_t f = 0; f < faces; ++f) {
        ply.value(c.count, static_cast<double>(c.faceSize));
        for (std::size_t k = 0; k < c.faceSize; ++k) {
            ply.value(c.index, static_cast<double>((f + k) % vertices));
        }
        ply.endLine();
    }
    return ply.str();
}

TEST(PlyFormats, EveryFormatTypeAndFaceSizeGivesTheSameMesh) {
    constexpr std::size_t kVertices = 9;
    constexpr std::size_t kFaces = 5;
    std::size_t combinations = 0;
    for (PlyFormat format : kAllFormats) {
        for (PlyScalarType coordinate : kAllTypes) {
            for (PlyScalarType count : kIntegerTypes) {
                for (PlyScalarType index : kIntegerTypes) {
                    for (std::size_t faceSize : {3U, 4U, 7U}) {
                        const Combination c{format, coordinate, count, index, faceSize};
                        SCOPED_TRACE(formatName(format) + " " + scalarTypeName(coordinate) + " " +
                                     scalarTypeName(count) + " " + scalarTypeName(index) + " " +
                                     std::to_string(faceSize));
                        const PlyReadResult result = load(makeFile(c, kVertices, kFaces));
                        ASSERT_EQ(result.mesh.vertexCount(), kVertices);
                        for (std::size_t i = 0; i < kVertices; ++i) {
                            ASSERT_EQ(result.mesh.positions[i], cornerOf(i));
                        }
                        ASSERT_EQ(result.faceCount, kFaces);
                        ASSERT_EQ(result.mesh.triangleCount(), kFaces * (faceSize - 2));
                        std::size_t t = 0;
                        for (std::size_t f = 0; f < kFaces; ++f) {
                            for (std::size_t k = 1; k + 1 < faceSize; ++k) {
                                const glm::uvec3 expected(f % kVertices, (f + k) % kVertices,
                                                          (f + k + 1) % kVertices);
                                ASSERT_EQ(result.mesh.triangles[t++], expected);
                            }
                        }
                        ASSERT_TRUE(result.warnings.empty());
                        EXPECT_EQ(result.header.format, format);
                        ++combinations;
                    }
                }
            }
        }
    }
    EXPECT_EQ(combinations, 3U * 8U * 6U * 6U * 3U);
}

TEST(PlyFormats, TypeAliasesAreTheSameTypes) {
    const std::vector<std::pair<std::string, std::string>> aliases = {
        {"char", "int8"}, {"uchar", "uint8"}, {"short", "int16"},   {"ushort", "uint16"},
        {"int", "int32"}, {"uint", "uint32"}, {"float", "float32"}, {"double", "float64"}};
    for (const auto& [alias, canonical] : aliases) {
        const std::string text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty " + alias +
                                 " x\nproperty " + canonical + " y\nproperty " + alias +
                                 " z\nend_header\n1 2 3\n";
        const PlyReadResult result = load(text);
        const PlyElement& vertex = result.header.elements[0];
        EXPECT_EQ(vertex.properties[0].type, vertex.properties[1].type) << alias;
        EXPECT_EQ(scalarTypeName(vertex.properties[0].type), canonical);
        EXPECT_EQ(result.mesh.positions[0], glm::vec3(1, 2, 3));
    }
}

TEST(PlyFormats, NormalsColorsAndTexcoordsInEveryFormat) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        TestPly ply(format);
        ply.line("element vertex 2")
            .line("property float x")
            .line("property float y")
            .line("property float z")
            .line("property float nx")
            .line("property float ny")
            .line("property float nz")
            .line("property uchar red")
            .line("property uchar green")
            .line("property uchar blue")
            .line("property float texture_u")
            .line("property float texture_v")
            .endHeader();
        for (int i = 0; i < 2; ++i) {
            for (double v : {0.5, 1.5, 2.5}) {
                ply.value(PlyScalarType::Float32, v + i);
            }
            for (double v : {0.0, 0.0, 1.0}) {
                ply.value(PlyScalarType::Float32, v);
            }
            for (double v : {255.0, 0.0, 51.0}) {
                ply.value(PlyScalarType::UInt8, v);
            }
            ply.value(PlyScalarType::Float32, 0.25).value(PlyScalarType::Float32, 0.75).endLine();
        }
        PlyReadOptions pointsOnly;
        pointsOnly.verticesOnly = true;
        const Mesh points =
            readPlyFromMemory({ply.str().data(), ply.str().size()}, "test.ply", pointsOnly).mesh;
        EXPECT_EQ(points.positions.at(1), glm::vec3(1.5F, 2.5F, 3.5F));
        EXPECT_FALSE(points.hasNormals() || points.hasColors() || points.hasTexcoords());
        const Mesh mesh = load(ply.str()).mesh;
        ASSERT_EQ(mesh.vertexCount(), 2U);
        EXPECT_EQ(mesh.positions[1], glm::vec3(1.5F, 2.5F, 3.5F));
        EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1));
        EXPECT_EQ(mesh.colors[1], glm::vec4(1.0F, 0.0F, 51.0F / 255.0F, 1.0F));
        EXPECT_EQ(mesh.texcoords[1], glm::vec2(0.25F, 0.75F));
        EXPECT_TRUE(mesh.triangles.empty());
    }
}

TEST(PlyFormats, FloatColorsWithAlphaAndTexcoordNames) {
    for (const auto& [u, v] : std::vector<std::pair<std::string, std::string>>{
             {"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}}) {
        const std::string text =
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
            "property float alpha\nproperty float " +
            u + "\nproperty float " + v + "\nend_header\n0 0 0 0.25 0.5 0.75 0.125 0.5 1\n";
        const Mesh mesh = load(text).mesh;
        EXPECT_EQ(mesh.colors[0], glm::vec4(0.25F, 0.5F, 0.75F, 0.125F)) << u;
        EXPECT_EQ(mesh.texcoords[0], glm::vec2(0.5F, 1.0F)) << u;
    }
}

TEST(PlyFormats, UnknownElementsAndPropertiesAreSkippedInEveryFormat) {
    for (PlyFormat format : kAllFormats) {
        SCOPED_TRACE(formatName(format));
        TestPly ply(format);
        ply.line("comment before everything")
            .line("element camera 2")
            .line("property float view_x")
            .line("property list uchar int tags")
            .line("element vertex 3")
            .line("property double confidence")
            .line("property float x")
            .line("property list ushort float weights")
            .line("property float y")
            .line("obj_info between properties")
            .line("property float z")
            .line("property short flags")
            .line("element material 1")
            .line("property uchar kind")
            .line("element face 1")
            .line("property uchar face_flag")
            .line("property list uchar uint vertex_index")
            .line("property list uchar float texcoord")
            .line("element edge 1")
            .line("property int vertex1")
            .line("property int vertex2")
            .line("comment after everything")
            .endHeader();
        for (int i = 0; i < 2; ++i) {
            ply.value(PlyScalarType::Float32, 7.5).value(PlyScalarType::UInt8, 2);
            ply.value(PlyScalarType::Int32, -1).value(PlyScalarType::Int32, 9).endLine();
        }
        for (int i = 0; i < 3; ++i) {
            ply.value(PlyScalarType::Float64, 0.125).value(PlyScalarType::Float32, i);
            ply.value(PlyScalarType::UInt16, 1).value(PlyScalarType::Float32, -3.0);
            ply.value(PlyScalarType::Float32, 10 + i).value(PlyScalarType::Float32, 20 + i);
            ply.value(PlyScalarType::Int16, -5).endLine();
        }
        ply.value(PlyScalarType::UInt8, 4).endLine();
        ply.value(PlyScalarType::UInt8, 1).value(PlyScalarType::UInt8, 3);
        for (double index : {2.0, 1.0, 0.0}) {
            ply.value(PlyScalarType::UInt32, index);
        }
        ply.value(PlyScalarType::UInt8, 2).value(PlyScalarType::Float32, 0.5);
        ply.value(PlyScalarType::Float32, 0.5).endLine();
        ply.value(PlyScalarType::Int32, 0).value(PlyScalarType::Int32, 1).endLine();
        const PlyReadResult result = load(ply.str());
        ASSERT_EQ(result.mesh.vertexCount(), 3U);
        EXPECT_EQ(result.mesh.positions[2], glm::vec3(2, 12, 22));
        ASSERT_EQ(result.mesh.triangleCount(), 1U);
        EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(2, 1, 0));
        EXPECT_EQ(result.header.comments.size(), 2U);
        EXPECT_EQ(result.header.objInfo.size(), 1U);
        EXPECT_EQ(result.header.elements.size(), 5U);
    }
}

TEST(PlyFormats, CrlfAndAnyWhitespaceRuns) {
    const std::string text =
        "ply\r\nformat  \tascii   1.0\r\ncomment  two  spaces\r\nelement   vertex\t3\r\n"
        "property  float\tx\r\nproperty float   y\r\nproperty\tfloat z  \r\n"
        "element face 1\r\nproperty  list uchar  int   vertex_indices\r\nend_header\r\n"
        "0  0\t0\r\n  1 0 0  \r\n0 1 0\r\n3  0  1\t 2 \r\n";
    const PlyReadResult result = load(text);
    ASSERT_EQ(result.mesh.vertexCount(), 3U);
    EXPECT_EQ(result.mesh.positions[1], glm::vec3(1, 0, 0));
    ASSERT_EQ(result.mesh.triangleCount(), 1U);
    EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(result.header.comments[0], "two  spaces");
}

TEST(PlyFormats, CrlfBinaryHeader) {
    std::string text =
        "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 1\r\nproperty float x\r\n"
        "property float y\r\nproperty float z\r\nend_header\r\n";
    const float xyz[3] = {1.0F, 2.0F, 3.0F};
    text.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
    EXPECT_EQ(load(text).mesh.positions[0], glm::vec3(1, 2, 3));
}

TEST(PlyFormats, PointSetsWithoutFacesAreValid) {
    const std::string noFace =
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n1 2 3\n4 5 6\n";
    const PlyReadResult a = load(noFace);
    EXPECT_EQ(a.mesh.vertexCount(), 2U);
    EXPECT_EQ(a.mesh.triangleCount(), 0U);
    EXPECT_EQ(a.faceCount, 0U);
    const std::string zeroFaces =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
        "end_header\n1 2 3\n";
    EXPECT_EQ(load(zeroFaces).mesh.triangleCount(), 0U);
    const std::string empty =
        "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n";
    EXPECT_EQ(load(empty).mesh.vertexCount(), 0U);
}

TEST(PlyFormats, FacesBeforeVerticesAndNoFinalLineBreak) {
    const std::string text =
        "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
        "3 2 1 0\n0 0 0\n1 0 0\n0 1 0";
    const PlyReadResult result = load(text);
    EXPECT_EQ(result.mesh.triangles.at(0), glm::uvec3(2, 1, 0));
    EXPECT_EQ(result.mesh.positions.at(2), glm::vec3(0, 1, 0));
}

TEST(PlyFormats, AsciiNumberSpellings) {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty double y\n"
        "property int z\nend_header\n+1.5 -2e3 +7\n.25 1E-2 -0\n1e-50 3. 0\n";
    const Mesh mesh = load(text).mesh;
    EXPECT_EQ(mesh.positions[0], glm::vec3(1.5F, -2000.0F, 7.0F));
    EXPECT_EQ(mesh.positions[1], glm::vec3(0.25F, 0.01F, 0.0F));
    EXPECT_EQ(mesh.positions[2], glm::vec3(0.0F, 3.0F, 0.0F));
}

}  // namespace ply_formats_test
}  // namespace igstudio

namespace igstudio {
namespace ply_formats_test {

TEST(PlyFormats, HeaderOddsThatRealFilesHave) {
    const std::string text =
        "ply\ncomment before the format line\nformat ascii 1\n\nobj_info scanner 7\n"
        "element empty 0\nproperty float unused\nelement vertex 1\nproperty float x\n"
        "comment between properties\nproperty float y\nproperty float z\nend_header\n"
        "1 2 3\n";
    const PlyReadResult result = readPlyFromMemory({text.data(), text.size()}, "odd.ply");
    EXPECT_EQ(result.header.version, "1");
    EXPECT_EQ(result.header.comments.size(), 2U);
    EXPECT_EQ(result.header.objInfo.at(0), "scanner 7");
    EXPECT_EQ(result.header.elements.size(), 2U);
    EXPECT_EQ(result.mesh.positions.at(0), glm::vec3(1, 2, 3));
    EXPECT_EQ(result.header.dataOffset, text.size() - 6);
}

TEST(PlyFormats, IntegerColorsOfOtherWidths) {
    const std::string text =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nproperty ushort red\nproperty ushort green\nproperty ushort blue\n"
        "property ushort alpha\nend_header\n0 0 0 65535 0 13107 65535\n";
    const Mesh mesh = readPlyFromMemory({text.data(), text.size()}, "c.ply").mesh;
    EXPECT_EQ(mesh.colors.at(0), glm::vec4(1.0F, 0.0F, 0.2F, 1.0F));
}

}  // namespace ply_formats_test
}  // namespace igstudio
