#include <gtest/gtest.h>

#include "scene/crane.hpp"
#include "scene/key_table.hpp"
#include "scene/status_text.hpp"

namespace igstudio {
namespace {

TEST(StatusText, NamesTheObjectItsCountsAndTheDrawState) {
    Viewer viewer;
    viewer.pressKey("2");
    viewer.pressKey("l");
    viewer.pressKey("F3");
    viewer.pressKey("k");
    viewer.pressKey("v");
    viewer.pressKey("a");
    const std::string text = statusText(viewer);
    EXPECT_NE(text.find("2 cube (8 vertices, 12 triangles)"), std::string::npos) << text;
    EXPECT_NE(text.find("layers -lf"), std::string::npos) << text;
    EXPECT_NE(text.find("flat lit"), std::string::npos) << text;
    EXPECT_NE(text.find("lights 0-"), std::string::npos) << text;
    EXPECT_NE(text.find("parallel"), std::string::npos) << text;
    EXPECT_NE(text.find("animation on"), std::string::npos) << text;
}

TEST(StatusText, ShowsEveryDofsValueAndSpeed) {
    Viewer viewer;
    viewer.setDofValue(0, 30.0);
    viewer.setDofSpeed(0, 20.0);
    viewer.setDofValue(1, 0.8);
    const std::string text = statusText(viewer);
    EXPECT_NE(text.find("slewing 30\u00b0 (20\u00b0/s)"), std::string::npos) << text;
    EXPECT_NE(text.find("trolley travel 0.80 (0.15/s)"), std::string::npos) << text;
    EXPECT_NE(text.find("hook height"), std::string::npos) << text;
}

TEST(StatusText, HelpListsEveryKeyOfTheTableUnderItsPractical) {
    const std::string help = helpText();
    for (const KeyBinding& binding : keyTable()) {
        const std::size_t group = help.find(std::string(binding.group) + "\n");
        ASSERT_NE(group, std::string::npos) << binding.group;
        const std::size_t line = help.find("  " + std::string(binding.key) + " ", group);
        ASSERT_NE(line, std::string::npos) << binding.key;
        EXPECT_NE(help.find(std::string(binding.help), line), std::string::npos) << binding.help;
    }
}

TEST(ViewerDofs, SettersKeepTheDofWithinItsLimits) {
    Viewer viewer;
    const Dof& trolley = viewer.crane().dof(1);
    viewer.setDofValue(1, 100.0);
    EXPECT_EQ(trolley.value(), trolley.max());
    viewer.setDofValue(1, -100.0);
    EXPECT_EQ(trolley.value(), trolley.min());
    viewer.setDofValue(0, 370.0);
    EXPECT_DOUBLE_EQ(viewer.crane().dof(0).value(), 10.0);
    viewer.setDofSpeed(2, 1000.0);
    EXPECT_EQ(viewer.crane().dof(2).speed(), viewer.crane().dof(2).maxSpeed());
    viewer.setDofSpeed(2, -1.0);
    EXPECT_EQ(viewer.crane().dof(2).speed(), 0.0);
    EXPECT_THROW(viewer.setDofValue(3, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace igstudio
