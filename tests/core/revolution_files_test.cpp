// Solids of revolution from the profile files users actually have (data/models/profiles).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/revolution/revolution.hpp"
#include "solid_checks.hpp"

namespace igstudio {
namespace revolution_files_test {

using testing::enclosedVolume;
using testing::expectWatertightSolid;

const std::filesystem::path kProfiles = std::filesystem::path(IGSTUDIO_DATA_MODELS) / "profiles";

std::vector<glm::vec3> profile(const std::string& name) {
    return readPlyPoints(kProfiles / name);
}

// The axis each file is drawn for (see data/models/README.md).
Axis intendedAxis(const std::string& name) {
    if (name == "peonX.ply") {
        return Axis::X;
    }
    return name == "peonZ.ply" ? Axis::Z : Axis::Y;
}

std::vector<std::string> profileFiles() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(kProfiles)) {
        if (entry.path().extension() == ".ply") {
            names.push_back(entry.path().filename().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(RevolveFiles, EveryProfileMakesAWatertightOutwardSolidInBothDirections) {
    const std::vector<std::string> names = profileFiles();
    ASSERT_GE(names.size(), 5U);
    for (const std::string& name : names) {
        std::vector<glm::vec3> points = profile(name);
        ASSERT_GE(points.size(), 2U) << name;
        const Axis axis = intendedAxis(name);
        for (int direction = 0; direction < 2; ++direction) {
            for (int sides : {3, 4, 5, 7, 16, 64, 500}) {
                expectWatertightSolid(revolve(points, {axis, sides}),
                                      name + " N=" + std::to_string(sides) +
                                          (direction == 0 ? " as given" : " reversed"));
            }
            std::reverse(points.begin(), points.end());
        }
    }
}

TEST(RevolveFiles, OtherAxesGiveASolidOrSayWhyNot) {
    for (const std::string& name : profileFiles()) {
        const std::vector<glm::vec3> points = profile(name);
        for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
            try {
                expectWatertightSolid(revolve(points, {axis, 12}),
                                      name + " about " + axisName(axis));
            } catch (const LoadError& error) {
                const std::string message = error.what();
                EXPECT_NE(axis, intendedAxis(name)) << message;
                EXPECT_EQ(message.rfind("solid of revolution: ", 0), 0U) << message;
            }
        }
    }
}

TEST(RevolveFiles, PeonsFirstPointUsesItsFullDistanceToTheAxis) {
    const std::vector<glm::vec3> peon = profile("peon.ply");
    ASSERT_EQ(peon.size(), 11U);
    ASSERT_FLOAT_EQ(peon[0].z, 0.13F);
    const Mesh mesh = revolve(peon, {Axis::Y, 16});
    EXPECT_EQ(mesh.vertexCount(), 11U * 16U + 2U);
    // The bottom centre, then the first point's ring.
    EXPECT_EQ(mesh.positions[0], glm::vec3(0.0F, -1.4F, 0.0F));
    for (unsigned j = 1; j <= 16; ++j) {
        const glm::vec3 p = mesh.positions[j];
        EXPECT_NEAR(std::hypot(p.x, p.z), std::hypot(1.0F, 0.13F), 1e-6F);
        EXPECT_FLOAT_EQ(p.y, -1.4F);
    }
}

TEST(RevolveFiles, TopDownAndBottomUpPawnsAreTheSameSolid) {
    const Mesh up = revolve(profile("peon.ply"), {Axis::Y, 32});
    const Mesh down = revolve(profile("peon_topdown.ply"), {Axis::Y, 32});
    EXPECT_EQ(up.vertexCount(), down.vertexCount());
    EXPECT_EQ(up.triangles, down.triangles);
    // They differ only in peon.ply's slightly wider first ring.
    EXPECT_GT(enclosedVolume(down), 0.0);
    EXPECT_NEAR(enclosedVolume(up) / enclosedVolume(down), 1.0, 0.02);
    for (std::size_t i = 1 + 32; i < up.vertexCount(); ++i) {
        EXPECT_NEAR(glm::distance(up.positions[i], down.positions[i]), 0.0F, 1e-6F) << i;
    }
}

TEST(RevolveFiles, APawnDrawnAcrossTheAxisIsRefusedWhicheverWayItIsListed) {
    // Issue 23: peon.ply about Z gave flat rings, the top-down pawn "encloses no volume".
    for (const std::string name : {"peon.ply", "peon_topdown.ply"}) {
        std::string message;
        try {
            static_cast<void>(revolve(profile(name), {Axis::Z, 16}));
        } catch (const LoadError& error) {
            message = error.what();
        }
        EXPECT_NE(message.find("does not lie in a plane containing the Z axis"), std::string::npos)
            << name << ": " << message;
        EXPECT_NE(message.find("such as XZ for the Z axis"), std::string::npos) << message;
    }
}

TEST(RevolveFiles, PawnsOnEachAxisAreTheSameSolidTurned) {
    const double onY = enclosedVolume(revolve(profile("peon_topdown.ply"), {Axis::Y, 24}));
    EXPECT_NEAR(enclosedVolume(revolve(profile("peonX.ply"), {Axis::X, 24})), onY, 1e-4);
    EXPECT_NEAR(enclosedVolume(revolve(profile("peonZ.ply"), {Axis::Z, 24})), onY, 1e-4);
}

TEST(RevolveFiles, TheCupsEndsOnTheAxisAreItsApexes) {
    const Mesh cup = revolve(profile("cup.ply"), {Axis::Y, 10});
    EXPECT_EQ(cup.vertexCount(), 4U * 10U + 2U);  // no cap centres: both ends are on the axis
    EXPECT_EQ(cup.triangleCount(), 2U * 4U * 10U);
    EXPECT_EQ(cup.positions.front(), glm::vec3(0.0F, -0.25F, 0.0F));
    EXPECT_EQ(cup.positions.back(), glm::vec3(0.0F, 0.75F, 0.0F));
}

TEST(RevolveFiles, TexturedProfilesHaveVInRangeAndAValidMesh) {
    for (const std::string& name : profileFiles()) {
        const Mesh mesh = revolveTextured(profile(name), {intendedAxis(name), 20});
        EXPECT_EQ(describeInvalidMesh(mesh), "") << name;
        EXPECT_GT(enclosedVolume(mesh), 0.0) << name;
        for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
            EXPECT_GE(mesh.texcoords[i].y, 0.0F);
            EXPECT_LE(mesh.texcoords[i].y, 1.0F);
            EXPECT_NEAR(glm::length(mesh.normals[i]), 1.0F, 1e-5F) << name << ' ' << i;
        }
    }
}

}  // namespace revolution_files_test
}  // namespace igstudio
