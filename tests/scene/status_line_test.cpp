#include <gtest/gtest.h>

#include <memory>

#include "scene/crane/crane.hpp"
#include "scene/key_table.hpp"
#include "scene/lighting.hpp"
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

TEST(StatusText, SaysVertexColoursWhereTheyAreShown) {
    Mesh coloured;
    coloured.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    coloured.triangles = {{0, 1, 2}};
    coloured.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    Viewer viewer;
    viewer.setLoadedModel(std::make_shared<const Mesh>(coloured), "coloured");
    EXPECT_EQ(statusText(viewer).find("vertex colours"), std::string::npos);  // object 1 shown
    viewer.pressKey("6");
    for (const char* style : {"F1", "F3", "F4", "F5", "F6", "F7", "F8"}) {
        viewer.pressKey(style);
        EXPECT_NE(statusText(viewer).find("vertex colours"), std::string::npos) << style;
    }
    viewer.pressKey("F2");  // chess ignores them
    EXPECT_EQ(statusText(viewer).find("vertex colours"), std::string::npos);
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

TEST(StatusText, HelpNamesTheMouseGesturesPanIncluded) {
    const std::string help = helpText();
    EXPECT_NE(help.find("drag    turn the camera"), std::string::npos) << help;
    EXPECT_NE(help.find("Shift+drag, middle drag  pan"), std::string::npos) << help;
    EXPECT_NE(help.find("right click  pick a triangle"), std::string::npos) << help;
    EXPECT_NE(help.find("Ctrl+right click  inspect the pixel"), std::string::npos) << help;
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

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(StatusText, NamesTheLightsThatAreOnAndTheMaterial) {
    Viewer viewer;
    const std::string first(materials()[0].name);
    const std::string second(materials()[1].name);
    EXPECT_TRUE(contains(statusText(viewer), "lights 01 | material " + first));
    viewer.pressKey("J");
    EXPECT_TRUE(contains(statusText(viewer), "lights -1 |"));
    viewer.pressKey("K");
    EXPECT_TRUE(contains(statusText(viewer), "lights -- |"));
    viewer.pressKey("J");
    EXPECT_TRUE(contains(statusText(viewer), "lights 0- |"));
    viewer.pressKey("M");
    EXPECT_TRUE(contains(statusText(viewer), "material " + second));
    viewer.pressKey("M");
    viewer.pressKey("M");
    EXPECT_TRUE(contains(statusText(viewer), "material " + first));
}

TEST(StatusText, SaysWhenTheObjectHasNoTextureCoordinatesInTheTexturedModes) {
    const std::string note = "no texture coordinates";
    Viewer viewer;
    viewer.pressKey("2");  // the cube has none
    EXPECT_FALSE(contains(statusText(viewer), note));
    for (const char* key : {"F5", "F6", "F7"}) {
        viewer.pressKey(key);
        EXPECT_FALSE(viewer.currentObjectHasTexcoords()) << key;
        EXPECT_TRUE(contains(statusText(viewer), note)) << key;
    }
    for (const char* key : {"8", "4", "5"}) {  // chess board, textured cylinder and sphere
        viewer.pressKey(key);
        EXPECT_TRUE(viewer.currentObjectHasTexcoords()) << key;
        EXPECT_FALSE(contains(statusText(viewer), note)) << key;
    }
    viewer.pressKey("2");
    viewer.pressKey("F3");
    EXPECT_FALSE(contains(statusText(viewer), note));
}

}  // namespace
}  // namespace igstudio
