// The checks the solid tests rely on must themselves catch broken meshes.

#include "solid_checks.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "core/primitives.hpp"

namespace igstudio {
namespace solid_checks_test {

using testing::expectWatertightSolid;

// Every failure message the check reports for the mesh, joined.
std::string failuresOf(const Mesh& mesh) {
    ::testing::TestPartResultArray results;
    {
        const ::testing::ScopedFakeTestPartResultReporter reporter(
            ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
        expectWatertightSolid(mesh, "under test");
    }
    std::string messages;
    for (int i = 0; i < results.size(); ++i) {
        messages += results.GetTestPartResult(i).message();
        messages += '\n';
    }
    return messages;
}

TEST(SolidChecks, AcceptTheCube) {
    expectWatertightSolid(makeCube(), "cube");
}

TEST(SolidChecks, CatchAFlippedTriangle) {
    Mesh mesh = makeCube();
    std::swap(mesh.triangles[3].y, mesh.triangles[3].z);
    EXPECT_NE(failuresOf(mesh).find("opposite triangles"), std::string::npos);
}

TEST(SolidChecks, CatchAnInsideOutSolid) {
    Mesh mesh = makeCube();
    for (glm::uvec3& t : mesh.triangles) {
        std::swap(t.y, t.z);
    }
    EXPECT_NE(failuresOf(mesh).find("inside out"), std::string::npos);
}

TEST(SolidChecks, CatchARepeatedAndAnUnusedVertex) {
    Mesh mesh = makeCube();
    mesh.positions.push_back(mesh.positions[0]);
    EXPECT_NE(failuresOf(mesh).find("vertices repeated"), std::string::npos);
    mesh.positions.back() = glm::vec3(5.0F);
    EXPECT_NE(failuresOf(mesh).find("unused vertices"), std::string::npos);
}

TEST(SolidChecks, CatchAHoleAndADegenerateTriangle) {
    Mesh open = makeCube();
    open.triangles.pop_back();
    EXPECT_NE(failuresOf(open).find("opposite triangles"), std::string::npos);
    Mesh flat = makeCube();
    flat.triangles.push_back({0, 1, 1});
    EXPECT_NE(failuresOf(flat).find("degenerate triangles"), std::string::npos);
}

TEST(SolidChecks, CatchATorus) {
    // A square torus: four square rings of four quads each, stitched into a loop.
    Mesh torus;
    const float radii[] = {1.0F, 2.0F, 2.0F, 1.0F};
    const float heights[] = {0.0F, 0.0F, 1.0F, 1.0F};
    for (int k = 0; k < 4; ++k) {
        for (int j = 0; j < 4; ++j) {
            const float c = j == 0 ? 1.0F : j == 2 ? -1.0F : 0.0F;
            const float s = j == 1 ? 1.0F : j == 3 ? -1.0F : 0.0F;
            torus.positions.emplace_back(radii[k] * c, heights[k], -radii[k] * s);
        }
    }
    for (unsigned k = 0; k < 4; ++k) {
        for (unsigned j = 0; j < 4; ++j) {
            const unsigned a0 = 4 * k + j;
            const unsigned a1 = 4 * k + (j + 1) % 4;
            const unsigned b0 = 4 * ((k + 1) % 4) + j;
            const unsigned b1 = 4 * ((k + 1) % 4) + (j + 1) % 4;
            torus.triangles.emplace_back(a0, a1, b1);
            torus.triangles.emplace_back(a0, b1, b0);
        }
    }
    EXPECT_NE(failuresOf(torus).find("Euler characteristic"), std::string::npos);
}

}  // namespace solid_checks_test
}  // namespace igstudio
