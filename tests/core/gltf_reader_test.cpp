// The glTF reader on small files written here (tests/common/gltf_builder.hpp): transforms,
// dropped faces, materials, samplers, sparse accessors, points and lines, and its errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../common/gltf_builder.hpp"
#include "core/formats/model_reader.hpp"
#include "core/load_error.hpp"
#include "core/mesh.hpp"

namespace igstudio {
namespace {

using testing::GltfBuilder;

// A 1 x 1 white PNG.
const std::string kPng =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP4//8/AAX+Av4N70a4AAAAAElFTkSuQmCC";

class GltfFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("igstudio-gltf-" + std::to_string(::getpid()) + "-" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    std::string write(const std::string& name, const std::string& bytes) const {
        const std::filesystem::path path = folder_ / name;
        std::ofstream(path, std::ios::binary) << bytes;
        return path.string();
    }

    static std::string errorOf(const std::string& file) {
        try {
            static_cast<void>(loadModel(file));
        } catch (const LoadError& error) {
            return error.what();
        }
        return {};
    }

    std::filesystem::path folder_;
};

// One triangle in the z = 0 plane, normals +z, under a node with `node` as its members.
std::string triangleUnder(GltfBuilder& gltf, const std::string& node) {
    const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int normals = gltf.floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    return R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0)" + node +
           R"(}],"meshes":[{"primitives":[{"attributes":{"POSITION":)" + std::to_string(positions) +
           R"(,"NORMAL":)" + std::to_string(normals) + "}}]}],";
}

TEST_F(GltfFiles, ASingularNodeMatrixGivesFiniteNormalsAlongTheFlattenedPlane) {
    // The matrix maps x to nothing and y to -z: the triangle becomes a segment on the z axis
    // (rank 1 in the plane: no normal survives) ...
    GltfBuilder flat;
    const std::string file =
        write("flat.gltf",
              flat.gltf(triangleUnder(flat, R"(,"matrix":[0,0,0,0, 0,0,-1,0, 0,1,0,0, 0,0,0,1])")));
    const ModelReadResult result = loadModel(file);
    ASSERT_EQ(result.mesh.normals.size(), 3U);
    for (const glm::vec3& normal : result.mesh.normals) {
        EXPECT_TRUE(std::isfinite(normal.x) && std::isfinite(normal.y) && std::isfinite(normal.z));
        EXPECT_EQ(normal, glm::vec3(0.0F));
    }
    // ... while a flattening along z keeps the triangle, and its normals stay +z.
    GltfBuilder squashed;
    const std::string other =
        write("squashed.gltf", squashed.gltf(triangleUnder(
                                   squashed, R"(,"matrix":[2,0,0,0, 0,2,0,0, 0,0,0,0, 0,0,0,1])")));
    const ModelReadResult kept = loadModel(other);
    ASSERT_EQ(kept.mesh.normals.size(), 3U);
    for (const glm::vec3& normal : kept.mesh.normals) {
        EXPECT_EQ(normal, glm::vec3(0, 0, 1));
    }
    EXPECT_EQ(kept.mesh.positions[1], glm::vec3(2, 0, 0));
}

TEST_F(GltfFiles, HugeScalesKeepUnitNormalsAndMirrorsTurnThem) {
    GltfBuilder gltf;
    const std::string file =
        write("huge.gltf", gltf.gltf(triangleUnder(gltf, R"(,"scale":[1e25,1e25,-1e25])")));
    const ModelReadResult result = loadModel(file);
    ASSERT_EQ(result.mesh.normals.size(), 3U);
    EXPECT_EQ(result.mesh.normals[0], glm::vec3(0, 0, -1));
}

TEST_F(GltfFiles, ANodeTransformOutOfTheFloatRangeIsRefusedNamingTheNode) {
    GltfBuilder gltf;
    const std::string file =
        write("inf.gltf", gltf.gltf(triangleUnder(gltf, R"(,"translation":[1e39,0,0])")));
    EXPECT_EQ(errorOf(file),
              file +
                  ": nodes[0]: its transform (with its parents') is not finite or is out of "
                  "the float range");
    GltfBuilder far;
    const std::string moved =
        write("far.gltf", far.gltf(triangleUnder(far, R"(,"scale":[1e38,1e38,1e38],)"
                                                      R"("translation":[3e38,0,0])")));
    EXPECT_EQ(errorOf(moved), moved +
                                  ": meshes[0].primitives[0]: a position moved by its node's "
                                  "transform is out of the float range");
}

TEST_F(GltfFiles, DroppedTrianglesAreCountedApartFromTheFaces) {
    GltfBuilder gltf;
    const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int indices = gltf.indices16({0, 1, 2, 0, 1, 7});
    const std::string file =
        write("dropped.gltf", gltf.gltf(R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" +
                                        std::to_string(positions) + R"(},"indices":)" +
                                        std::to_string(indices) + "}]}],"));
    const ModelReadResult result = loadModel(file);
    EXPECT_EQ(result.faceCount, 2U);
    EXPECT_EQ(result.droppedFaces, 1U);
    EXPECT_EQ(result.mesh.triangleCount(), 1U);
    ASSERT_EQ(result.warnings.size(), 1U);
}

// One triangle, positions only: the JSON members besides the builder's.
std::string plainTriangle(GltfBuilder& gltf, const std::string& more = "") {
    const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    return R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" + std::to_string(positions) +
           "}}]}]," + more;
}

TEST_F(GltfFiles, RequiredExtensionsAreNamedInTheError) {
    // A Draco mesh's accessors have no buffer views: the extension is the reason, not them.
    GltfBuilder gltf;
    const std::string file = write(
        "draco.gltf",
        gltf.gltf(plainTriangle(gltf, R"("extensionsUsed":["KHR_draco_mesh_compression"],)"
                                      R"("extensionsRequired":["KHR_draco_mesh_compression"],)")));
    EXPECT_EQ(errorOf(file), file +
                                 ": extensionsRequired: KHR_draco_mesh_compression is not "
                                 "supported (igstudio reads core glTF 2.0)");
    // Used but not required: read without it.
    GltfBuilder optional;
    const std::string used = write(
        "used.gltf",
        optional.gltf(plainTriangle(optional, R"("extensionsUsed":["KHR_materials_variants"],)")));
    EXPECT_EQ(loadModel(used).mesh.triangleCount(), 1U);
}

TEST_F(GltfFiles, GlbLengthErrorsSayWhichLengthIsWrong) {
    GltfBuilder gltf;
    const std::string good = gltf.glb(plainTriangle(gltf));
    EXPECT_EQ(loadModel(write("good.glb", good)).mesh.triangleCount(), 1U);
    std::string longer = good;
    longer[8] = static_cast<char>(longer[8] + 4);
    const std::string header = write("header.glb", longer);
    EXPECT_EQ(errorOf(header), header + ": GLB: the header's length (bytes 8-11) is " +
                                   std::to_string(good.size() + 4) + " bytes, but the file is " +
                                   std::to_string(good.size()));
    std::string json = good;
    json[13] = static_cast<char>(json[13] + 1);  // + 256 bytes
    const std::string chunk = write("json.glb", json);
    EXPECT_NE(errorOf(chunk).find(": GLB: the JSON chunk's length (bytes 12-15) is "),
              std::string::npos)
        << errorOf(chunk);
    const std::string truncated = write("short.glb", good.substr(0, 16));
    EXPECT_EQ(errorOf(truncated), truncated +
                                      ": GLB: the file is 16 bytes, shorter than the "
                                      "12-byte header and a chunk header");
}

// tinygltf said "[json.exception.parse_error.101] parse error at line 1, column 11: syntax
// error while parsing value - invalid literal; last read: '"asset": b'" and "File not found :
// Buggy0.bin" (under "JSON:"): each failure is said in igstudio's words, with where it is.
TEST_F(GltfFiles, JsonErrorsNameTheirLineColumnAndByte) {
    const std::string literal = write("literal.gltf", "{\"asset\": b}");
    EXPECT_EQ(
        errorOf(literal),
        literal + ": line 1, column 11: not valid JSON at 'b' (the line reads '{\"asset\": b}')");
    const std::string cut =
        write("cut.gltf", "{\"asset\": {\"version\": \"2.0\"},\n \"scenes\": [");
    EXPECT_EQ(errorOf(cut), cut + ": line 2, column 13: the JSON ends before it is complete");
    const std::string empty = write("empty.gltf", "");
    EXPECT_EQ(errorOf(empty), empty + ": the file is empty");
    GltfBuilder gltf;
    static_cast<void>(gltf.floats({0, 0, 0}, "VEC3"));  // tinygltf refuses an empty BIN chunk
    const std::string glb = write("literal.glb", gltf.glb(R"("asset": b,)"));
    EXPECT_EQ(errorOf(glb),
              glb +
                  ": byte 30 (line 1, column 11 of the JSON chunk): not valid JSON "
                  "at 'b' (the line reads '{\"asset\": b,\"buffers\":[{\"byteLength\":12}"
                  "'...)");
}

TEST_F(GltfFiles, ABufferFileThatIsMissingOrShortIsNamedWithWhereItWasLookedFor) {
    const std::string json =
        R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
        R"("buffers":[{"byteLength":36,"uri":"Buggy0.bin"}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
        R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}]})";
    const std::string file = write("buggy.gltf", json);
    const std::string bin = (folder_ / "Buggy0.bin").string();
    EXPECT_EQ(
        errorOf(file),
        file + ": buffers[0]: its file 'Buggy0.bin' is not there (looked for at " + bin + ")");
    write("Buggy0.bin", std::string(24, '\0'));
    EXPECT_EQ(errorOf(file),
              file + ": buffers[0]: its file " + bin + " is 24 bytes, but its byteLength is 36");
    write("Buggy0.bin", std::string(36, '\0'));
    EXPECT_EQ(loadModel(file).mesh.positions.size(), 3U);
}

TEST_F(GltfFiles, SparseAccessorsReplaceTheirElements) {
    // Base positions all zero but vertex 1 at x = 1; the sparse part sets vertex 2 to y = 1 and
    // moves vertex 0 to z = 5; a second accessor has no buffer view at all (zeros) but its
    // sparse elements.
    GltfBuilder gltf;
    const int base = gltf.floats({0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3");
    static_cast<void>(base);
    const std::vector<std::uint16_t> indices{2, 0};
    const std::vector<float> values{0, 1, 0, 0, 0, 5};
    const int indexView = gltf.view(indices.data(), indices.size() * 2);
    const int valueView = gltf.view(values.data(), values.size() * 4);
    const std::string sparse =
        R"("sparse":{"count":2,"indices":{"bufferView":)" + std::to_string(indexView) +
        R"(,"componentType":5123},"values":{"bufferView":)" + std::to_string(valueView) + "}}";
    const int positions = gltf.accessor(
        R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)" + sparse + "}");
    const int normals =
        gltf.accessor(R"({"componentType":5126,"count":3,"type":"VEC3",)" + sparse + "}");
    const std::string file =
        write("sparse.gltf", gltf.gltf(R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" +
                                       std::to_string(positions) + R"(,"NORMAL":)" +
                                       std::to_string(normals) + "}}]}],"));
    const ModelReadResult result = loadModel(file);
    ASSERT_EQ(result.mesh.vertexCount(), 3U);
    EXPECT_EQ(result.mesh.positions[0], glm::vec3(0, 0, 5));
    EXPECT_EQ(result.mesh.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(result.mesh.positions[2], glm::vec3(0, 1, 0));
    EXPECT_EQ(result.mesh.normals[1], glm::vec3(0, 0, 0));
    EXPECT_EQ(result.mesh.normals[2], glm::vec3(0, 1, 0));

    GltfBuilder bad;
    bad.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const std::vector<std::uint16_t> past{3};
    const int pastView = bad.view(past.data(), 2);
    const int oneValue = bad.view(values.data(), 12);
    const int broken = bad.accessor(
        R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","sparse":{"count":1,)"
        R"("indices":{"bufferView":)" +
        std::to_string(pastView) + R"(,"componentType":5123},"values":{"bufferView":)" +
        std::to_string(oneValue) + "}}}");
    const std::string badFile =
        write("bad.gltf", bad.gltf(R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" +
                                   std::to_string(broken) + "}}]}],"));
    EXPECT_EQ(errorOf(badFile),
              badFile + ": accessors[1]: sparse index 0 is 3, past its 3 elements");
}

TEST_F(GltfFiles, APointsPrimitiveIsAPointCloud) {
    GltfBuilder gltf;
    const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC3");
    const std::string file =
        write("points.gltf", gltf.gltf(R"("meshes":[{"primitives":[{"mode":0,"attributes":{)"
                                       R"("POSITION":)" +
                                       std::to_string(positions) + "}}]}],"));
    const ModelReadResult result = loadModel(file);
    EXPECT_EQ(result.mesh.vertexCount(), 4U);
    EXPECT_EQ(result.mesh.triangleCount(), 0U);
    EXPECT_EQ(result.faceCount, 0U);
    EXPECT_TRUE(result.warnings.empty());
}

// LINES pairs the indices, LINE_STRIP joins neighbours, LINE_LOOP closes the strip; segments
// past the vertices are dropped with a warning naming the primitive.
TEST_F(GltfFiles, LinesPrimitivesGiveSegments) {
    const auto linesOf = [&](int mode, const std::vector<std::uint16_t>& indices) {
        GltfBuilder gltf;
        const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");
        const int index = gltf.indices16(indices);
        return loadModel(write(
            "lines" + std::to_string(mode) + ".gltf",
            gltf.gltf(R"("meshes":[{"primitives":[{"mode":)" + std::to_string(mode) +
                      R"(,"indices":)" + std::to_string(index) + R"(,"attributes":{"POSITION":)" +
                      std::to_string(positions) + "}}]}],")));
    };
    using Lines = std::vector<glm::uvec2>;
    const ModelReadResult pairs = linesOf(1, {0, 1, 2, 3});
    EXPECT_EQ(pairs.mesh.lines, (Lines{{0, 1}, {2, 3}}));
    EXPECT_EQ(pairs.mesh.triangleCount(), 0U);
    EXPECT_EQ(pairs.mesh.vertexCount(), 4U);
    EXPECT_TRUE(pairs.warnings.empty());
    EXPECT_EQ(linesOf(3, {0, 1, 2, 3}).mesh.lines, (Lines{{0, 1}, {1, 2}, {2, 3}}));
    EXPECT_EQ(linesOf(2, {0, 1, 2, 3}).mesh.lines, (Lines{{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
    const ModelReadResult past = linesOf(1, {0, 1, 2, 9});
    EXPECT_EQ(past.mesh.lines, (Lines{{0, 1}}));
    ASSERT_EQ(past.warnings.size(), 1U);
    EXPECT_NE(past.warnings[0].find("dropped 1 line referencing a vertex out of range; the "
                                    "first is in meshes[0].primitives[0] with vertex index 9"),
              std::string::npos)
        << past.warnings[0];
    EXPECT_EQ(describeInvalidMesh(past.mesh), "");
}

// Lines beside triangles, in two primitives: the second's segments are numbered after the
// first's vertices.
TEST_F(GltfFiles, LinesBesideTrianglesKeepTheirVertices) {
    GltfBuilder gltf;
    const int triangle = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int segment = gltf.floats({0, 0, 1, 1, 1, 1}, "VEC3");
    const ModelReadResult result = loadModel(
        write("mixed.gltf",
              gltf.gltf(R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" +
                        std::to_string(triangle) + R"(}},{"mode":1,"attributes":{"POSITION":)" +
                        std::to_string(segment) + "}}]}],")));
    EXPECT_EQ(result.mesh.triangleCount(), 1U);
    EXPECT_EQ(result.mesh.lines, (std::vector<glm::uvec2>{{3, 4}}));
    EXPECT_EQ(describeInvalidMesh(result.mesh), "");
}

TEST_F(GltfFiles, TheBaseColourTexturesSamplerIsTaken) {
    // A 1 x 1 PNG (white), its texture clamped in s, mirrored in t, nearest both ways.
    const std::string png =
        "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAIAAACQd1PeAAAADElEQVR4nGP4//8/"
        "AAX+Av4N70a4AAAAAElFTkSuQmCC";
    const auto fileWith = [&](const std::string& sampler) {
        GltfBuilder gltf;
        const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
        const int uvs = gltf.floats({0, 0, 1, 0, 0, 1}, "VEC2");
        return gltf.gltf(
            R"("meshes":[{"primitives":[{"material":0,"attributes":{"POSITION":)" +
            std::to_string(positions) + R"(,"TEXCOORD_0":)" + std::to_string(uvs) +
            R"(}}]}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
            R"("textures":[{"source":0)" +
            sampler + R"(}],"images":[{"uri":"data:image/png;base64,)" + png + "\"}],");
    };
    const ModelReadResult given = loadModel(
        write("sampled.gltf", fileWith(R"(,"sampler":0}],"samplers":[{"wrapS":33071,"wrapT":33648,)"
                                       R"("magFilter":9728,"minFilter":9984)")));
    ASSERT_EQ(given.textures.size(), 1U);
    const TextureSampler& sampler = given.textures[0].sampler;
    EXPECT_EQ(sampler.wrapS, TextureWrap::ClampToEdge);
    EXPECT_EQ(sampler.wrapT, TextureWrap::MirroredRepeat);
    EXPECT_EQ(sampler.magnify, TextureFilter::Nearest);
    EXPECT_EQ(sampler.minify, TextureFilter::Nearest);
    EXPECT_TRUE(sampler.mipmaps);
    EXPECT_EQ(sampler.betweenMipmaps, TextureFilter::Nearest);
    // No sampler: glTF's default, repeat, and igstudio's trilinear filtering.
    const ModelReadResult plain = loadModel(write("plain.gltf", fileWith("")));
    ASSERT_EQ(plain.textures.size(), 1U);
    EXPECT_EQ(plain.textures[0].sampler, TextureSampler{});
    EXPECT_EQ(plain.textures[0].sampler.wrapT, TextureWrap::Repeat);
}

TEST(GltfSampler, MinificationFiltersWithoutMipmapsTurnThemOff) {
    EXPECT_FALSE(gltfSampler(-1, -1, -1, 9729).mipmaps);
    EXPECT_EQ(gltfSampler(-1, -1, -1, 9728).minify, TextureFilter::Nearest);
    const TextureSampler linear = gltfSampler(10497, 33071, 9729, 9987);
    EXPECT_TRUE(linear.mipmaps);
    EXPECT_EQ(linear.betweenMipmaps, TextureFilter::Linear);
    EXPECT_EQ(linear.wrapT, TextureWrap::ClampToEdge);
    EXPECT_EQ(gltfSampler(-1, -1, -1, 9986).minify, TextureFilter::Nearest);
    EXPECT_EQ(gltfSampler(-1, -1, -1, 9986).betweenMipmaps, TextureFilter::Linear);
}

// Three primitives, one triangle each: material 0 textured (image 0) with a pink factor,
// material 1 untextured grey, material 2 textured (image 1) over green COLOR_0; material 2's
// normal map is image 2, which igstudio does not show.
std::string threeMaterials(GltfBuilder& gltf, bool vertexColours) {
    const std::vector<float> corners{0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::vector<float> uv{0, 0, 1, 0, 0, 1};
    std::string primitives;
    for (int m = 0; m < 3; ++m) {
        const int positions = gltf.floats(corners, "VEC3");
        const int texcoords = gltf.floats(uv, "VEC2");
        std::string attributes = R"("POSITION":)" + std::to_string(positions) +
                                 R"(,"TEXCOORD_0":)" + std::to_string(texcoords);
        if (m == 2 && vertexColours) {
            attributes += R"(,"COLOR_0":)" +
                          std::to_string(gltf.floats({0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1}, "VEC4"));
        }
        primitives += std::string(m == 0 ? "" : ",") + R"({"material":)" + std::to_string(m) +
                      R"(,"attributes":{)" + attributes + "}}";
    }
    const std::string image = R"({"uri":"data:image/png;base64,)" + kPng + "\"}";
    return R"("meshes":[{"primitives":[)" + primitives + "]}]," +
           R"("materials":[)"
           R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0},"baseColorFactor":[1,0.5,1,1]}},)"
           R"({"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.5,0.5,1]}},)"
           R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":1}},"normalTexture":{"index":2}}],)"
           R"("textures":[{"source":0},{"source":1},{"source":2}],"images":[)" +
           image + "," + image + "," + image + "],";
}

TEST_F(GltfFiles, EachMaterialIsARangeWithItsOwnTextureAndColour) {
    GltfBuilder gltf;
    const ModelReadResult result =
        loadModel(write("three.gltf", gltf.gltf(threeMaterials(gltf, true))));
    // Only the base colour images, in the order they are first used.
    ASSERT_EQ(result.textures.size(), 2U);
    EXPECT_EQ(result.textures[0].origin, "images[0]");
    EXPECT_EQ(result.textures[1].origin, "images[1]");
    EXPECT_FALSE(result.textures[0].encoded.empty());
    const Mesh& mesh = result.mesh;
    ASSERT_EQ(mesh.triangleCount(), 3U);
    // None says doubleSided: all three single-sided, as glTF's default is.
    EXPECT_EQ(mesh.materialRanges,
              (std::vector<MaterialRange>{{0, 1, 0, false}, {1, 1, -1, false}, {2, 1, 1, false}}));
    EXPECT_TRUE(describeInvalidMesh(mesh).empty());
    // COLOR_0 times the factor: the textured pink, the grey, the vertex green.
    ASSERT_EQ(mesh.colors.size(), 9U);
    EXPECT_EQ(mesh.colors[mesh.triangles[0].x], glm::vec4(1, 0.5F, 1, 1));
    EXPECT_EQ(mesh.colors[mesh.triangles[1].x], glm::vec4(0.5F, 0.5F, 0.5F, 1));
    EXPECT_EQ(mesh.colors[mesh.triangles[2].x], glm::vec4(0, 1, 0, 1));
    EXPECT_FALSE(result.materialColours);
    // Without COLOR_0 the colours are only the materials'.
    GltfBuilder plain;
    EXPECT_TRUE(
        loadModel(write("plain.gltf", plain.gltf(threeMaterials(plain, false)))).materialColours);
}

TEST_F(GltfFiles, RangesThatDisagreeWithTheTrianglesAreAnInvalidMesh) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 1}};
    mesh.materialRanges = {{0, 1, 0}, {1, 1, -1}};
    EXPECT_EQ(describeInvalidMesh(mesh), "");
    mesh.materialRanges = {{0, 1, 0}, {2, 1, -1}};
    EXPECT_EQ(describeInvalidMesh(mesh), "material range 1 starts at triangle 2, not 1");
    mesh.materialRanges = {{0, 1, 0}};
    EXPECT_EQ(describeInvalidMesh(mesh), "the material ranges cover 1 of 2 triangles");
}

TEST_F(GltfFiles, AnObjWithTwoImagesHasARangePerMaterialRun) {
    write("a.png", "not decoded here");
    write("b.png", "nor this");
    write("two.mtl",
          "newmtl a\nmap_Kd a.png\nnewmtl b\nmap_Kd b.png\nnewmtl grey\nKd 0.5 0.5 0.5\n");
    const std::string obj =
        write("two.obj",
              "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "usemtl a\nf 1/1 2/2 3/3 4/4\nusemtl grey\nf 1/1 3/3 2/2\nusemtl b\nf 1/1 2/2 3/3\n"
              "usemtl a\nf 1/1 3/3 4/4\n");
    const ModelReadResult result = loadModel(obj);
    ASSERT_EQ(result.textures.size(), 2U);
    EXPECT_EQ(std::filesystem::path(result.textures[0].origin).filename(), "a.png");
    EXPECT_EQ(result.textures[1].file->filename(), "b.png");
    EXPECT_EQ(result.mesh.materialRanges,
              (std::vector<MaterialRange>{{0, 2, 0}, {2, 1, -1}, {3, 1, 1}, {4, 1, 0}}));
    EXPECT_TRUE(describeInvalidMesh(result.mesh).empty());
    EXPECT_TRUE(result.materialColours);
}

// One triangle per material given (the JSON of a material; empty for a primitive without one),
// and one primitive of lines, which no range holds.
std::string trianglesWithMaterials(GltfBuilder& gltf, const std::vector<std::string>& materials) {
    std::string primitives;
    std::string list;
    for (std::size_t m = 0; m < materials.size(); ++m) {
        const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
        primitives += R"({"attributes":{"POSITION":)" + std::to_string(positions) + "}";
        if (!materials[m].empty()) {
            primitives += R"(,"material":)" + std::to_string(m);
        }
        primitives += "},";
        list += (list.empty() ? "" : ",") + (materials[m].empty() ? "{}" : materials[m]);
    }
    const int segment = gltf.floats({0, 0, 1, 1, 1, 1}, "VEC3");
    primitives += R"({"mode":1,"attributes":{"POSITION":)" + std::to_string(segment) + "}}";
    return R"("meshes":[{"primitives":[)" + primitives + "]}],\"materials\":[" + list + "],";
}

TEST_F(GltfFiles, MaterialsAreSingleSidedUnlessTheySayDoubleSided) {
    GltfBuilder gltf;
    const ModelReadResult result = loadModel(
        write("sides.gltf",
              gltf.gltf(trianglesWithMaterials(
                  gltf, {R"({"doubleSided":true})", R"({"doubleSided":true})",
                         R"({"doubleSided":false})", "{}", "", R"({"doubleSided":true})"}))));
    // Runs of one side merged; no material is glTF's default material, single-sided too.
    EXPECT_EQ(result.mesh.materialRanges,
              (std::vector<MaterialRange>{{0, 2, -1, true}, {2, 3, -1, false}, {5, 1, -1, true}}));
    EXPECT_EQ(describeInvalidMesh(result.mesh), "");
    // Double-sided throughout and untextured: no ranges, drawn as any other format's mesh.
    GltfBuilder both;
    EXPECT_TRUE(loadModel(write("both.gltf", both.gltf(trianglesWithMaterials(
                                                 both, {R"({"doubleSided":true})"}))))
                    .mesh.materialRanges.empty());
    // Single-sided throughout: one range.
    GltfBuilder single;
    EXPECT_EQ(
        loadModel(write("single.gltf", single.gltf(trianglesWithMaterials(single, {"", "{}", ""}))))
            .mesh.materialRanges,
        (std::vector<MaterialRange>{{0, 3, -1, false}}));
}

// A textured triangle: TEXCOORD_0 (0,0) (1,0) (0,1), TEXCOORD_1 (0.5,0.5) each, and `texture`
// the members of its base colour texture reference after "index".
std::string texturedTriangle(GltfBuilder& gltf, const std::string& texture) {
    const int positions = gltf.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int first = gltf.floats({0, 0, 1, 0, 0, 1}, "VEC2");
    const int second = gltf.floats({0.5F, 0.5F, 0.5F, 0.5F, 0.5F, 0.5F}, "VEC2");
    return R"("extensionsUsed":["KHR_texture_transform"],"meshes":[{"primitives":[{"attributes":{"POSITION":)" +
           std::to_string(positions) + R"(,"TEXCOORD_0":)" + std::to_string(first) +
           R"(,"TEXCOORD_1":)" + std::to_string(second) +
           R"(},"material":0}]}],"materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0)" +
           texture + R"(}}}],"textures":[{"source":0}],"images":[{"uri":"data:image/png;base64,)" +
           kPng + "\"}],";
}

TEST_F(GltfFiles, KhrTextureTransformIsAppliedToTheCoordinatesOnLoad) {
    const auto texcoordsOf = [&](const std::string& texture) {
        GltfBuilder gltf;
        return loadModel(write("t.gltf", gltf.gltf(texturedTriangle(gltf, texture))))
            .mesh.texcoords;
    };
    // igstudio's v runs up the image: each expected value is (u, 1 - v) of glTF's.
    const auto expectCoordinates = [](const std::vector<glm::vec2>& got,
                                      const std::vector<glm::vec2>& gltfCoordinates) {
        ASSERT_EQ(got.size(), gltfCoordinates.size());
        for (std::size_t i = 0; i < got.size(); ++i) {
            EXPECT_NEAR(got[i].x, gltfCoordinates[i].x, 1e-6F) << i;
            EXPECT_NEAR(got[i].y, 1.0F - gltfCoordinates[i].y, 1e-6F) << i;
        }
    };
    expectCoordinates(texcoordsOf(""), {{0, 0}, {1, 0}, {0, 1}});
    // Scale, then rotation (a quarter turn takes (u, v) to (v, -u)), then offset.
    const std::string ext = R"(,"extensions":{"KHR_texture_transform":)";
    expectCoordinates(texcoordsOf(ext + R"({"offset":[0.25,0.5]}})"),
                      {{0.25F, 0.5F}, {1.25F, 0.5F}, {0.25F, 1.5F}});
    expectCoordinates(texcoordsOf(ext + R"({"scale":[2,3]}})"), {{0, 0}, {2, 0}, {0, 3}});
    expectCoordinates(texcoordsOf(ext + R"({"rotation":1.5707963267948966}})"),
                      {{0, 0}, {0, -1}, {1, 0}});
    expectCoordinates(
        texcoordsOf(ext + R"({"offset":[1,2],"rotation":1.5707963267948966,"scale":[2,3]}})"),
        {{1, 2}, {1, 0}, {4, 2}});
    // The set read: the transform's texCoord over the reference's own.
    expectCoordinates(texcoordsOf(R"(,"texCoord":1)"), {{0.5F, 0.5F}, {0.5F, 0.5F}, {0.5F, 0.5F}});
    expectCoordinates(texcoordsOf(R"(,"texCoord":1)" + ext + R"({"texCoord":0}})"),
                      {{0, 0}, {1, 0}, {0, 1}});
    expectCoordinates(texcoordsOf(ext + R"({"texCoord":1,"offset":[0.5,0]}})"),
                      {{1, 0.5F}, {1, 0.5F}, {1, 0.5F}});
    // A set the primitive lacks: no coordinates, and a warning naming the primitive.
    GltfBuilder gltf;
    const ModelReadResult missing = loadModel(
        write("missing.gltf", gltf.gltf(texturedTriangle(gltf, ext + R"({"texCoord":2}})"))));
    EXPECT_TRUE(missing.mesh.texcoords.empty());
    EXPECT_EQ(missing.warnings,
              (std::vector<std::string>{
                  (folder_ / "missing.gltf").string() +
                  ": meshes[0].primitives[0]: its material's base colour texture reads TEXCOORD_2, "
                  "which it does not have: drawn without the texture"}));
}

TEST_F(GltfFiles, AMalformedTextureTransformIsRefusedNamingTheMaterial) {
    const std::string where =
        "materials[0].pbrMetallicRoughness.baseColorTexture.extensions: KHR_texture_transform";
    const std::string ext = R"(,"extensions":{"KHR_texture_transform":)";
    for (const auto& [transform, message] : std::vector<std::pair<std::string, std::string>>{
             {R"({"offset":[1]})", where + ".offset must be an array of 2 numbers"},
             {R"({"scale":"big"})", where + ".scale must be an array of 2 numbers"},
             {R"({"rotation":"x"})", where + ".rotation must be a number in the float range"},
             {R"({"scale":[1,1e39]})", where + ".scale must be a number in the float range"},
             {R"({"texCoord":-1})",
              where + ".texCoord must be a texture coordinate set, 0 or more"}}) {
        SCOPED_TRACE(transform);
        GltfBuilder gltf;
        const std::string file =
            write("bad.gltf", gltf.gltf(texturedTriangle(gltf, ext + transform + "}")));
        EXPECT_EQ(errorOf(file), file + ": " + message);
    }
}

}  // namespace
}  // namespace igstudio
