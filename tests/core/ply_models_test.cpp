#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/ply/ply_reader.hpp"

namespace igstudio {
namespace ply_models_test {

const std::filesystem::path kModels = IGSTUDIO_DATA_MODELS;

struct ModelCounts {
    const char* file;
    std::size_t vertices;
    std::size_t faces;
};

// The counts every file's header declares (see data/models/README.md).
constexpr ModelCounts kMeshes[] = {
    {"meshes/beethoven.ply", 2521, 5030},
    {"meshes/icosahedron_ascii.ply", 12, 20},
    {"meshes/small_bunny.ply", 453, 948},
    {"meshes/rana.ply", 33725, 64698},
};

TEST(PlyModels, EveryMeshLoadsWithItsHeaderCounts) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kModels / "meshes")) {
        SCOPED_TRACE(entry.path().string());
        const PlyReadResult result = readPly(entry.path());
        const PlyElement& vertex = result.header.elements[result.header.findElement("vertex")];
        const PlyElement& face = result.header.elements[result.header.findElement("face")];
        EXPECT_EQ(result.mesh.vertexCount(), vertex.count);
        EXPECT_EQ(result.faceCount, face.count);
        EXPECT_EQ(result.mesh.triangleCount(), face.count);  // all of them are triangles
        EXPECT_TRUE(result.warnings.empty());
        EXPECT_EQ(describeInvalidMesh(result.mesh), "");
        ++files;
    }
    EXPECT_EQ(files, 11U);
}

TEST(PlyModels, KnownCountsAndAttributes) {
    for (const ModelCounts& model : kMeshes) {
        SCOPED_TRACE(model.file);
        const PlyReadResult result = readPly(kModels / model.file);
        EXPECT_EQ(result.mesh.vertexCount(), model.vertices);
        EXPECT_EQ(result.mesh.triangleCount(), model.faces);
    }
    const Mesh icosahedron = readPly(kModels / "meshes/icosahedron_ascii.ply").mesh;
    EXPECT_TRUE(icosahedron.hasNormals());
    EXPECT_FALSE(icosahedron.hasTexcoords());
    const Mesh rana = readPly(kModels / "meshes/rana.ply").mesh;
    EXPECT_TRUE(rana.hasTexcoords());
    EXPECT_FALSE(rana.hasNormals());
    const Mesh bunny = readPly(kModels / "meshes/small_bunny.ply").mesh;
    EXPECT_FALSE(bunny.hasNormals() || bunny.hasColors() || bunny.hasTexcoords());
}

TEST(PlyModels, BeethovenExactValues) {
    const Mesh mesh = readPly(kModels / "meshes/beethoven.ply").mesh;
    // The last face line is "3 850 2520 2515 " (with the trailing space every line has).
    EXPECT_EQ(mesh.triangles.back(), glm::uvec3(850, 2520, 2515));
}

TEST(PlyModels, EveryProfileLoadsItsPointsAndIgnoresFaces) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kModels / "profiles")) {
        SCOPED_TRACE(entry.path().string());
        const PlyReadResult full = readPly(entry.path());
        const std::vector<glm::vec3> points = readPlyPoints(entry.path());
        EXPECT_EQ(points.size(), full.header.elements[full.header.findElement("vertex")].count);
        EXPECT_EQ(points, full.mesh.positions);
        ++files;
    }
    EXPECT_EQ(files, 5U);
}

TEST(PlyModels, CupProfileExactPoints) {
    const std::vector<glm::vec3> points = readPlyPoints(kModels / "profiles/cup.ply");
    const std::vector<glm::vec3> expected = {{0.0F, -0.25F, 0.0F}, {0.5F, -0.25F, 0.0F},
                                             {0.25F, 0.0F, 0.0F},  {0.25F, 0.25F, 0.0F},
                                             {0.75F, 0.5F, 0.0F},  {0.0F, 0.75F, 0.0F}};
    EXPECT_EQ(points, expected);
}

}  // namespace ply_models_test
}  // namespace igstudio
