// Profiles with finite coordinates so large that the solid cannot be built in floats: refused
// with a message, never a solid with infinite vertices (found by fuzz/revolve_fuzz.cpp).
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "core/load_error.hpp"
#include "core/revolution.hpp"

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

}  // namespace
}  // namespace igstudio
