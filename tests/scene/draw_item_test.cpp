#include "scene/draw_item.hpp"

#include <gtest/gtest.h>

namespace igstudio {
namespace {

TEST(DrawItem, DefaultsToIdentityModelAndObjectZero) {
    const DrawItem item;
    EXPECT_EQ(item.model, glm::mat4(1.0F));
    EXPECT_EQ(item.pickObject, 0U);
    EXPECT_EQ(item.mesh, nullptr);
}

}  // namespace
}  // namespace igstudio
