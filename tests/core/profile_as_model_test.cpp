// A profile opened as a model: every course profile is told apart from models and clouds, with
// the axis `--profile --axis` revolves it about, and is shown as its points joined in order.
#include "core/revolution/profile_as_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "core/formats/model_reader.hpp"
#include "core/primitives.hpp"

namespace igstudio {
namespace {

const std::string kModels = IGSTUDIO_DATA_MODELS;

TEST(ProfileAsModel, EveryCourseProfileIsOneAboutItsAxis) {
    // The axis each file is made for (its --axis in the course); every file in the folder.
    const std::map<std::string, Axis> axes = {{"cup.ply", Axis::Y},
                                              {"peon.ply", Axis::Y},
                                              {"peonX.ply", Axis::X},
                                              {"peonZ.ply", Axis::Z},
                                              {"peon_topdown.ply", Axis::Y}};
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kModels + "/profiles")) {
        const std::string name = entry.path().filename().string();
        SCOPED_TRACE(name);
        ++files;
        ASSERT_TRUE(axes.contains(name));
        Mesh mesh = loadModel(entry.path()).mesh;
        EXPECT_EQ(profileAxisOf(mesh), axes.at(name));
        const std::size_t points = mesh.vertexCount();
        joinProfilePoints(mesh);
        EXPECT_EQ(mesh.triangleCount(), 0U);
        ASSERT_EQ(mesh.lines.size(), points - 1);
        for (std::size_t i = 0; i < mesh.lines.size(); ++i) {
            EXPECT_EQ(mesh.lines[i], glm::uvec2(i, i + 1));
        }
        // Joined, it is still the profile it was.
        EXPECT_EQ(profileAxisOf(mesh), axes.at(name));
    }
    EXPECT_EQ(files, static_cast<int>(axes.size()));
}

TEST(ProfileAsModel, ModelsCloudsAndPointsOffAnAxisPlaneAreNone) {
    // A real point cloud (thousands of points) and real meshes.
    EXPECT_FALSE(profileAxisOf(loadModel(kModels + "/clouds/frog_points.ply").mesh));
    EXPECT_FALSE(profileAxisOf(loadModel(kModels + "/meshes/ant.ply").mesh));
    EXPECT_FALSE(profileAxisOf(makeCube()));
    // The cube's corners without faces: not in a plane through an axis.
    Mesh corners = makeCube();
    corners.triangles.clear();
    EXPECT_FALSE(profileAxisOf(corners));
    // A profile with more points than a profile file has is a cloud.
    Mesh many;
    for (std::size_t i = 0; i <= kMostProfilePoints; ++i) {
        many.positions.emplace_back(1.0F, static_cast<float>(i), 0.0F);
    }
    EXPECT_FALSE(profileAxisOf(many));
    many.positions.pop_back();
    EXPECT_EQ(profileAxisOf(many), Axis::Y);
    // Lines of its own (a glTF's) make it a model of lines, not a profile.
    many.lines = {{0, 2}};
    EXPECT_FALSE(profileAxisOf(many));
}

}  // namespace
}  // namespace igstudio
