// The readers behind loadModel (STL, OFF, OBJ, glTF) and the OBJ/STL writers: exact values on
// tiny meshes written here, and the samples of data/models/formats against the same mesh in PLY.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "core/formats/mesh_writers.hpp"
#include "core/formats/model_reader.hpp"
#include "core/formats/obj_reader.hpp"
#include "core/formats/off_reader.hpp"
#include "core/formats/stl_reader.hpp"
#include "core/load_error.hpp"
#include "core/write_error.hpp"

namespace igstudio {
namespace model_formats_test {

const std::string kFormats = IGSTUDIO_DATA_MODELS "/formats";
const std::string kMeshes = IGSTUDIO_DATA_MODELS "/meshes";

std::span<const char> bytesOf(const std::string& text) {
    return {text.data(), text.size()};
}

std::string binaryStl(const std::vector<std::array<glm::vec3, 3>>& triangles,
                      const std::string& header = "test") {
    std::string bytes = header;
    bytes.resize(80, '\0');
    const auto put32 = [&](std::uint32_t value) {
        for (int b = 0; b < 4; ++b) {
            bytes += static_cast<char>((value >> (8 * b)) & 0xFFU);
        }
    };
    put32(static_cast<std::uint32_t>(triangles.size()));
    for (const auto& triangle : triangles) {
        for (int c = 0; c < 3; ++c) {
            put32(0);
        }
        for (const glm::vec3& corner : triangle) {
            for (int c = 0; c < 3; ++c) {
                std::uint32_t bits = 0;
                std::memcpy(&bits, &corner[c], 4);
                put32(bits);
            }
        }
        bytes += std::string(2, '\0');
    }
    return bytes;
}

// Which message a reader throws; empty when it reads.
template <class Read>
std::string errorOf(Read read) {
    try {
        static_cast<void>(read());
    } catch (const LoadError& error) {
        return error.what();
    } catch (const WriteError& error) {
        return error.what();
    }
    return {};
}

class ScratchFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        char name[] = "/tmp/igstudio-formats-XXXXXX";
        ASSERT_NE(mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& bytes) const {
        const std::filesystem::path file = dir_ / name;
        std::ofstream(file, std::ios::binary) << bytes;
        return file.string();
    }
    std::filesystem::path dir_;
};

// Every triangle as its three corner positions, so meshes indexed differently compare equal.
std::vector<std::array<float, 9>> cornerSoup(const Mesh& mesh) {
    std::vector<std::array<float, 9>> soup;
    for (const glm::uvec3& triangle : mesh.triangles) {
        std::array<float, 9> corners{};
        for (int k = 0; k < 3; ++k) {
            for (int c = 0; c < 3; ++c) {
                corners[static_cast<std::size_t>(k * 3 + c)] = mesh.positions[triangle[k]][c];
            }
        }
        soup.push_back(corners);
    }
    return soup;
}

TEST(Stl, BinaryCornersAreWeldedByExactPositionWithMinusZeroAsZero) {
    const std::string bytes =
        binaryStl({{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
                   {glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)},
                   {glm::vec3(-0.0F, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 0, 1e-7F)}});
    const ModelReadResult result = readStl(bytesOf(bytes), "t.stl");
    EXPECT_TRUE(result.binary);
    EXPECT_EQ(result.faceCount, 3U);
    ASSERT_EQ(result.mesh.vertexCount(), 5U);  // (1,0,1e-7) is not (1,0,0)
    ASSERT_EQ(result.mesh.triangleCount(), 3U);
    EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(1, 3, 2));
    EXPECT_EQ(result.mesh.triangles[2], glm::uvec3(0, 1, 4));
    EXPECT_FALSE(result.mesh.hasNormals());
}

TEST(Stl, BinaryWhoseHeaderSaysSolidIsBinaryWhenItsSizeSaysSo) {
    const std::string bytes =
        binaryStl({{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}}, "solid cube");
    EXPECT_EQ(detectModelFormat(bytesOf(bytes), "x.stl", "x.stl"), ModelFormat::Stl);
    const ModelReadResult result = readStl(bytesOf(bytes), "t.stl");
    EXPECT_TRUE(result.binary);
    EXPECT_EQ(result.mesh.triangleCount(), 1U);
}

TEST(Stl, TruncatedBinaryNamesTheByteWhereTheTriangleIsCut) {
    std::string bytes = binaryStl({{glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
                                   {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}});
    bytes.resize(bytes.size() - 10);
    EXPECT_EQ(errorOf([&] { return readStl(bytesOf(bytes), "t.stl"); }),
              "t.stl: byte 134: a binary STL whose header announces 2 triangles (84 + 50 x 2 = "
              "184 bytes) in a file of 174 bytes: it ends inside triangle 1");
}

// Its header says "solid" as an ascii STL's does, but its bytes are binary: it is not read as
// ascii (which failed at line 2 on a float's byte).
TEST(Stl, TruncatedBinaryWhoseHeaderSaysSolidIsNamedAsBinary) {
    std::string bytes = binaryStl({{glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
                                   {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}},
                                  "solid part");
    bytes.resize(bytes.size() - 60);
    const std::string expected =
        "t.stl: byte 84: a binary STL whose header announces 2 triangles (84 + 50 x 2 = 184 "
        "bytes) in a file of 124 bytes: it ends inside triangle 0 (its header begins with "
        "'solid', as an ascii STL does)";
    EXPECT_EQ(errorOf([&] { return readStl(bytesOf(bytes), "t.stl"); }), expected);
    EXPECT_EQ(errorOf([&] { return loadModelFromMemory(bytesOf(bytes), "t.stl"); }), expected);
}

TEST(Stl, NonFiniteBinaryCoordinateNamesItsByte) {
    const std::string bytes =
        binaryStl({{glm::vec3(0), glm::vec3(1, std::numeric_limits<float>::infinity(), 0),
                    glm::vec3(0, 1, 0)}});
    EXPECT_EQ(errorOf([&] { return readStl(bytesOf(bytes), "t.stl"); }),
              "t.stl: byte 112: triangle 0 corner 1 has a coordinate that is not finite");
}

TEST(Stl, AsciiReadsFacetsAndNamesTheLineOfAnError) {
    const std::string good =
        "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        "endloop\nendfacet\nendsolid s\n";
    const ModelReadResult result = readStl(bytesOf(good), "a.stl");
    EXPECT_FALSE(result.binary);
    EXPECT_EQ(result.mesh.vertexCount(), 3U);
    EXPECT_EQ(result.mesh.positions[1], glm::vec3(1, 0, 0));
    const std::string quad =
        "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        "vertex 1 1 0\nendloop\nendfacet\nendsolid s\n";
    EXPECT_EQ(errorOf([&] { return readStl(bytesOf(quad), "a.stl"); }),
              "a.stl: line 7: a facet has 3 vertices: expected 'endloop', found 'vertex'");
    const std::string badNumber = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 x 0\n";
    EXPECT_EQ(errorOf([&] { return readStl(bytesOf(badNumber), "a.stl"); }),
              "a.stl: line 4: expected a vertex coordinate (a finite number), found 'x'");
    EXPECT_EQ(errorOf([&] { return readStl(bytesOf(good.substr(0, good.size() - 11)), "a.stl"); }),
              "a.stl: line 9: the file ends before 'endsolid'");
}

TEST(Off, PolygonsBecomeFansAndBadFacesAreDroppedWithOneWarningEach) {
    const std::string text =
        "OFF\n# comment\n4 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 1 9\n3 0 4 2\n2 0 1\n";
    const ModelReadResult result = readOff(bytesOf(text), "q.off");
    EXPECT_EQ(result.faceCount, 4U);
    ASSERT_EQ(result.mesh.triangleCount(), 2U);
    EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(0, 2, 3));
    ASSERT_EQ(result.warnings.size(), 2U);
    EXPECT_EQ(result.warnings[0],
              "q.off: dropped 2 faces referencing a vertex out of range; the first is face 1 "
              "with vertex index 9 (the file has 4 vertices)");
    EXPECT_EQ(result.warnings[1],
              "q.off: dropped 1 face with fewer than 3 vertices; the first is face 3");
}

TEST(Off, CoffColoursIn0To255AreScaledAndAlphaIsOptional) {
    const std::string text =
        "COFF 3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0 51\n0 1 0 0 0 255\n3 0 1 2\n";
    const ModelReadResult result = readOff(bytesOf(text), "c.off");
    ASSERT_EQ(result.mesh.colors.size(), 3U);
    EXPECT_EQ(result.mesh.colors[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(result.mesh.colors[1], glm::vec4(0, 1, 0, 0.2F));
    EXPECT_EQ(result.mesh.colors[2], glm::vec4(0, 0, 1, 1));
    const std::string floats = "COFF 1 0 0\n0 0 0 0.5 0.25 1\n";
    EXPECT_EQ(readOff(bytesOf(floats), "f.off").mesh.colors[0], glm::vec4(0.5F, 0.25F, 1, 1));
}

TEST(Off, ErrorsNameTheLine) {
    EXPECT_EQ(errorOf([] { return readOff(bytesOf("OFF\n3 1 0\n0 0 0\n1 zero 0\n"), "e.off"); }),
              "e.off: line 4: expected a vertex coordinate (a finite number), found 'zero'");
    EXPECT_EQ(errorOf([] { return readOff(bytesOf("OFF\n999999 1 0\n0 0 0\n"), "e.off"); }),
              "e.off: line 2: the header's vertex count 999999 is negative or more than the file "
              "can hold");
}

TEST(Detection, ContentDecidesAndTheSuffixOnlyBreaksTies) {
    const auto detect = [](const std::string& bytes, const std::string& name) {
        return detectModelFormat(bytesOf(bytes), name, name);
    };
    EXPECT_EQ(detect("ply\nformat ascii 1.0\n", "a.stl"), ModelFormat::Ply);
    EXPECT_EQ(detect("solid x\nfacet", "a.bin"), ModelFormat::Stl);
    EXPECT_EQ(detect("# c\nOFF\n", "model"), ModelFormat::Off);
    EXPECT_EQ(detect("# exported\nv 0 0 0\n", "model"), ModelFormat::Obj);
    EXPECT_EQ(detect("", "a.obj"), ModelFormat::Obj);
    EXPECT_EQ(detect("  {\"asset\":{}}", "a.txt"), ModelFormat::Gltf);
    EXPECT_EQ(detect("glTF\x02", "a"), ModelFormat::Gltf);
    EXPECT_EQ(detect("garbage", "a.ply"), ModelFormat::Ply);
    EXPECT_EQ(detect(binaryStl({}), "noname"), ModelFormat::Stl);
    EXPECT_EQ(errorOf([&] { return detect("garbage", "a.xyz"); }),
              "a.xyz: not a model file igstudio reads: neither PLY, OBJ, STL, OFF nor glTF by "
              "its content or its suffix '.xyz'");
}

TEST_F(ScratchFolder, ObjPolygonsNegativeIndicesAndOutOfRangeFaces) {
    const std::string file = write("q.obj",
                                   "o a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\n"
                                   "f 1/1 2/2 3/1 4/2\ng b\nf -4 -3 -1\nf 1 2 7\n");
    const ModelReadResult result = loadModel(file);
    EXPECT_EQ(result.format, ModelFormat::Obj);
    EXPECT_EQ(result.faceCount, 3U);
    ASSERT_EQ(result.mesh.triangleCount(), 3U);
    EXPECT_TRUE(result.mesh.hasTexcoords());
    EXPECT_EQ(cornerSoup(result.mesh)[2],
              (std::array<float, 9>{0, 0, 0, 1, 0, 0, 0, 1, 0}));  // f -4 -3 -1
    ASSERT_EQ(result.warnings.size(), 1U);
    EXPECT_EQ(result.warnings[0],
              file +
                  ": dropped 1 face referencing a vertex out of range; the first is face 2 "
                  "with vertex index 6 (counted from 0; the file has 4 vertices)");
}

TEST_F(ScratchFolder, ObjErrorsNameTheLine) {
    const std::string file = write("z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n");
    EXPECT_EQ(errorOf([&] { return loadModel(file); }).rfind(file + ": line 4: ", 0), 0U);
}

// Found by model_fuzz: tinyobjloader reads a value past the float range as infinity.
TEST_F(ScratchFolder, ObjValuesOutOfTheFloatRangeAreRefused) {
    struct Case {
        const char* text;
        const char* what;
    };
    for (const Case& c :
         {Case{"v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n", "vertex 1 (the 'v' lines"},
          Case{"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1e39 0\nf 1/1 2/2 3/1\n",
               "texture coordinate 1 (the 'vt' lines"},
          Case{"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 -1e39\nf 1//1 2//1 3//1\n",
               "normal 0 (the 'vn' lines"}}) {
        SCOPED_TRACE(c.text);
        const std::string file = write("big.obj", c.text);
        const std::string message = errorOf([&] { return loadModel(file); });
        EXPECT_EQ(message.rfind(file + ": " + c.what, 0), 0U) << message;
        EXPECT_NE(message.find("out of the float range"), std::string::npos) << message;
    }
}

TEST(Obj, MapKdIsTheTextureFoundBesideTheObj) {
    const ModelReadResult result = loadModel(kFormats + "/chess_cube.obj");
    EXPECT_EQ(result.mesh.triangleCount(), 12U);
    ASSERT_TRUE(result.textureFile.has_value());
    EXPECT_EQ(std::filesystem::canonical(*result.textureFile),
              std::filesystem::canonical(IGSTUDIO_DATA_MODELS "/textures/chess.jpg"));
    EXPECT_FALSE(result.mesh.hasColors());
    ASSERT_TRUE(result.mesh.hasTexcoords());
    for (const glm::vec2& uv : result.mesh.texcoords) {
        EXPECT_TRUE((uv.x == 0 || uv.x == 1) && (uv.y == 0 || uv.y == 1));
    }
}

TEST(Obj, KdIsTheColourWithoutAnImage) {
    const ModelReadResult result = loadModel(kFormats + "/kd_cube.obj");
    EXPECT_FALSE(result.textureFile.has_value());
    ASSERT_TRUE(result.mesh.hasColors());
    std::size_t red = 0;
    std::size_t blue = 0;
    for (const glm::uvec3& triangle : result.mesh.triangles) {
        const glm::vec4 color = result.mesh.colors[triangle.x];
        red += color == glm::vec4(0.8F, 0.1F, 0.1F, 1) ? 1 : 0;
        blue += color == glm::vec4(0.1F, 0.2F, 0.9F, 1) ? 1 : 0;
    }
    EXPECT_EQ(red, 6U);  // 3 quads each
    EXPECT_EQ(blue, 6U);
}

TEST_F(ScratchFolder, GltfNodeTransformsAreAppliedAndMirrorsKeepTheWinding) {
    // One triangle (0,0,0) (1,0,0) (0,1,0); node 0 moves it by x+1, its child mirrors x.
    const std::string file = write(
        "t.gltf",
        R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
        R"("nodes":[{"mesh":0,"translation":[1,0,0],"children":[1]},{"mesh":0,"scale":[-1,1,1]}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
        R"("buffers":[{"byteLength":42,"uri":"data:application/octet-stream;base64,)"
        R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIA"}],)"
        R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
        R"({"buffer":0,"byteOffset":36,"byteLength":6}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)"
        R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
    const ModelReadResult result = loadModel(file);
    EXPECT_EQ(result.format, ModelFormat::Gltf);
    ASSERT_EQ(result.mesh.vertexCount(), 6U);
    EXPECT_EQ(result.mesh.positions[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(result.mesh.positions[1], glm::vec3(2, 0, 0));
    EXPECT_EQ(result.mesh.positions[4], glm::vec3(0, 0, 0));  // -1 + 1
    ASSERT_EQ(result.mesh.triangleCount(), 2U);
    EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(3, 5, 4));  // mirrored: winding swapped
}

TEST_F(ScratchFolder, GltfNormalsAndNormalisedByteColoursFollowTheNodeRotation) {
    // Positions (1,0,0) (0,1,0) (0,0,0); normals x, z, z; COLOR_0 as normalised bytes, VEC3 with
    // a 4-byte stride; the node turns it 90 degrees about z.
    const std::string file = write(
        "c.gltf",
        R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],)"
        R"("nodes":[{"mesh":0,"rotation":[0,0,0.70710678,0.70710678]}],)"
        R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"COLOR_0":2}}]}],)"
        R"("buffers":[{"byteLength":84,"uri":"data:application/octet-stream;base64,)"
        R"(AACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAAAAAAIA/)"
        R"(AAAAAAAAAAAAAIA//wAAAAD/AAAAAP8A"}],)"
        R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
        R"({"buffer":0,"byteOffset":36,"byteLength":36},)"
        R"({"buffer":0,"byteOffset":72,"byteLength":12,"byteStride":4}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)"
        R"({"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},)"
        R"({"bufferView":2,"componentType":5121,"normalized":true,"count":3,"type":"VEC3"}]})");
    const ModelReadResult result = loadModel(file);
    ASSERT_EQ(result.mesh.vertexCount(), 3U);
    ASSERT_EQ(result.mesh.triangleCount(), 1U);  // no indices: 0 1 2
    EXPECT_NEAR(result.mesh.positions[0].x, 0.0F, 1e-6F);
    EXPECT_NEAR(result.mesh.positions[0].y, 1.0F, 1e-6F);
    ASSERT_TRUE(result.mesh.hasNormals());
    EXPECT_NEAR(result.mesh.normals[0].y, 1.0F, 1e-6F);
    EXPECT_NEAR(result.mesh.normals[1].z, 1.0F, 1e-6F);
    ASSERT_TRUE(result.mesh.hasColors());
    EXPECT_EQ(result.mesh.colors[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(result.mesh.colors[2], glm::vec4(0, 0, 1, 1));
}

TEST_F(ScratchFolder, GltfErrorsNameTheJsonPositionOrTheObject) {
    const std::string broken =
        write("b.gltf", "{\"asset\": {\"version\": \"2.0\"},\n \"scenes\": [");
    EXPECT_EQ(errorOf([&] { return loadModel(broken); }),
              broken + ": line 2, column 13: the JSON ends before it is complete");
    const std::string shortBuffer = write(
        "s.gltf",
        R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
        R"("buffers":[{"byteLength":12,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAA"}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":12}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}]})");
    EXPECT_EQ(errorOf([&] { return loadModel(shortBuffer); }),
              shortBuffer +
                  ": accessors[0]: 3 elements of 12 bytes from byte 0 do not fit in "
                  "buffer view 0 (12 bytes) of a 12-byte buffer");
}

TEST(Gltf, TheBaseColourImageIsKeptAsInTheFileAndVRunsUp) {
    const ModelReadResult result = loadModel(kFormats + "/quarters_quad.gltf");
    // Not decoded: its bytes, decoded when a frame first shows them.
    ASSERT_EQ(result.textures.size(), 1U);
    EXPECT_EQ(result.textures[0].origin, "images[0] (quarters.png)");
    std::ifstream png(kFormats + "/quarters.png", std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(png)),
                                          std::istreambuf_iterator<char>());
    EXPECT_EQ(result.textures[0].encoded, bytes);
    EXPECT_EQ(result.externalBytes, bytes.size());
    ASSERT_EQ(result.mesh.texcoords.size(), 4U);
    EXPECT_EQ(result.mesh.texcoords[0], glm::vec2(0, 0));  // glTF (0, 1): the image's bottom
    EXPECT_EQ(result.mesh.texcoords[2], glm::vec2(1, 1));
}

// The same course mesh (ant.ply) in every format: the same triangles, corner for corner.
class SameMeshAsPly : public ::testing::TestWithParam<const char*> {};

TEST_P(SameMeshAsPly, CountsBoundsAndTrianglesMatch) {
    const ModelReadResult ply = loadModel(kMeshes + "/ant.ply");
    const ModelReadResult other = loadModel(kFormats + "/" + GetParam());
    EXPECT_TRUE(other.warnings.empty());
    EXPECT_EQ(other.mesh.vertexCount(), ply.mesh.vertexCount());
    EXPECT_EQ(other.faceCount, ply.faceCount);
    EXPECT_EQ(other.mesh.triangleCount(), ply.mesh.triangleCount());
    const Bounds a = computeBounds(ply.mesh);
    const Bounds b = computeBounds(other.mesh);
    EXPECT_EQ(a.min, b.min);
    EXPECT_EQ(a.max, b.max);
    EXPECT_EQ(cornerSoup(other.mesh), cornerSoup(ply.mesh));
}

INSTANTIATE_TEST_SUITE_P(Samples, SameMeshAsPly,
                         ::testing::Values("ant.obj", "ant.stl", "ant.off", "ant.gltf", "ant.glb"));

TEST(Samples, AsciiStlAndCoffMatchTheIcosahedron) {
    const ModelReadResult ply = loadModel(kMeshes + "/icosahedron_ascii.ply");
    for (const char* name : {"icosahedron_ascii.stl", "icosahedron_colors.off"}) {
        const ModelReadResult other = loadModel(kFormats + "/" + name);
        EXPECT_EQ(cornerSoup(other.mesh), cornerSoup(ply.mesh)) << name;
    }
    EXPECT_TRUE(loadModel(kFormats + "/icosahedron_colors.off").mesh.hasColors());
}

TEST_F(ScratchFolder, ObjAndStlWritersReadBackTheSameMesh) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.1F, 0.2F, 1e-30F}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}};
    mesh.texcoords = {{0, 0}, {1, 0}, {0, 1}, {0.5F, 0.25F}};
    mesh.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0.5F, 0.5F, 0.5F, 1}};
    writeMeshFile(mesh, dir_ / "m.obj", false);
    const Mesh obj = loadModel(dir_ / "m.obj").mesh;
    EXPECT_EQ(obj.positions, mesh.positions);
    EXPECT_EQ(obj.triangles, mesh.triangles);
    EXPECT_EQ(obj.normals, mesh.normals);
    EXPECT_EQ(obj.texcoords, mesh.texcoords);
    EXPECT_EQ(obj.colors, mesh.colors);

    writeMeshFile(mesh, dir_ / "m.STL", false);
    EXPECT_EQ(std::filesystem::file_size(dir_ / "m.STL"), 84U + 2 * 50);
    const Mesh stl = loadModel(dir_ / "m.STL").mesh;
    EXPECT_EQ(stl.positions, mesh.positions);
    EXPECT_EQ(stl.triangles, mesh.triangles);

    EXPECT_EQ(errorOf([&] {
                  writeMeshFile(mesh, dir_ / "m.fbx", false);
                  return 0;
              }),
              (dir_ / "m.fbx").string() +
                  ": cannot export to '.fbx': the suffix must be .ply, "
                  ".obj or .stl");
}

}  // namespace model_formats_test
}  // namespace igstudio
