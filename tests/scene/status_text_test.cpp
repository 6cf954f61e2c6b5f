#include "scene/status_text.hpp"

#include <gtest/gtest.h>

#include "scene/lighting.hpp"

namespace igstudio {
namespace {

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
