// Profiles with finite coordinates so large that the solid cannot be built in floats: refused
// with a message, never a solid with infinite vertices or texture coordinates (found by
// fuzz/revolve_fuzz.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <vector>

#include "core/load_error.hpp"
#include "core/revolution/revolution.hpp"

namespace igstudio {
namespace {

TEST(RevolutionExtremes, ADistanceToTheAxisBeyondTheFloatRangeIsRefused) {
    const float big = std::numeric_limits<float>::max() * 0.9F;
    const std::vector<glm::vec3> profile = {{big, 0.0F, big}, {big, 1.0F, big}};
    EXPECT_THROW(static_cast<void>(revolve(profile, {Axis::Y, 8})), LoadError);
    EXPECT_THROW(static_cast<void>(revolveTextured(profile, {Axis::Y, 8})), LoadError);
    try {
        static_cast<void>(revolve(profile, {Axis::Y, 8}));
    } catch (const LoadError& error) {
        EXPECT_NE(std::string(error.what()).find("point 0"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("too far from the axis"), std::string::npos);
    }
}

// tests/corpus/revolve/segment_longer_than_float_range: each coordinate fits a float but the
// squared length of a segment does not, which made arc-length texture v NaN.
TEST(RevolutionExtremes, SegmentsWhoseSquaredLengthOverflowsAFloatKeepFiniteTexturing) {
    const std::vector<glm::vec3> profile = {{1e19F, -1.5e20F, 0.0F}, {1e19F, 1e18F, 0.0F}};
    const Mesh solid = revolveTextured(profile, {Axis::Y, 16});
    ASSERT_GT(solid.triangleCount(), 0U);
    float lowest = 1.0F;
    float highest = 0.0F;
    for (const glm::vec2& uv : solid.texcoords) {
        ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
        EXPECT_GE(uv.y, 0.0F);
        EXPECT_LE(uv.y, 1.0F);
        lowest = std::min(lowest, uv.y);
        highest = std::max(highest, uv.y);
    }
    EXPECT_EQ(lowest, 0.0F);
    EXPECT_EQ(highest, 1.0F);
    for (const glm::vec3& normal : solid.normals) {
        EXPECT_NEAR(glm::length(normal), 1.0F, 1e-5F);
    }
}

}  // namespace
}  // namespace igstudio
