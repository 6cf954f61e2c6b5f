#include "scene/cloud_point_size.hpp"

#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>

namespace igstudio {
namespace {

// A box that fills [-1, 1] x [-1, 1] of normalised device coordinates with the identity
// projection: 400 x 300 pixels of a 400 x 300 view.
Bounds fullView() {
    Bounds bounds;
    bounds.extend(glm::vec3(-1.0F, -1.0F, -0.5F));
    bounds.extend(glm::vec3(1.0F, 1.0F, 0.5F));
    return bounds;
}

TEST(CloudPointSize, IsTheSpacingOfTheCoveredPixelsTimesOneAndAHalf) {
    // 120,000 pixels over 1,200 points: 100 pixels each, a spacing of 10, points of 15.
    EXPECT_FLOAT_EQ(cloudPointSize(fullView(), glm::mat4(1.0F), 400, 300, 1200), 15.0F);
    // Four times the points: half the spacing.
    EXPECT_FLOAT_EQ(cloudPointSize(fullView(), glm::mat4(1.0F), 400, 300, 4800), 7.5F);
}

TEST(CloudPointSize, GrowsWithTheCloudOnScreen) {
    const glm::mat4 half = glm::scale(glm::mat4(1.0F), glm::vec3(0.5F));
    // A quarter of the area: half the spacing.
    EXPECT_FLOAT_EQ(cloudPointSize(fullView(), half, 400, 300, 1200), 7.5F);
}

TEST(CloudPointSize, StaysReadableAndBounded) {
    EXPECT_FLOAT_EQ(cloudPointSize(fullView(), glm::mat4(1.0F), 400, 300, 10'000'000),
                    kMinCloudPointSize);
    EXPECT_FLOAT_EQ(cloudPointSize(fullView(), glm::mat4(1.0F), 400, 300, 3), kMaxCloudPointSize);
    EXPECT_FLOAT_EQ(cloudPointSize(Bounds{}, glm::mat4(1.0F), 400, 300, 100), kMinCloudPointSize);
    // Only the part inside the view counts: a box twice the view is the view.
    const glm::mat4 twice = glm::scale(glm::mat4(1.0F), glm::vec3(2.0F, 2.0F, 0.5F));
    EXPECT_FLOAT_EQ(cloudPointSize(fullView(), twice, 400, 300, 1200), 15.0F);
}

}  // namespace
}  // namespace igstudio
