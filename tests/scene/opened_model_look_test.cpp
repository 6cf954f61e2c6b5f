// The look a model opened from a file starts in (scene/opened_model_look.hpp), and how it lives
// beside the built-in objects' look.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/primitives.hpp"
#include "scene/status_text.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

Look lookOf(const Viewer& viewer) {
    return {viewer.fillStyle(), {viewer.lightEnabled(0), viewer.lightEnabled(1)}};
}

void press(Viewer& viewer, std::initializer_list<const char*> keys) {
    for (const char* key : keys) {
        ASSERT_TRUE(viewer.pressKey(key)) << key;
    }
}

std::shared_ptr<const Mesh> cube(bool withTexcoords) {
    Mesh mesh = makeCube();
    if (withTexcoords) {
        mesh.texcoords.assign(mesh.positions.size(), glm::vec2(0.5F));
    }
    return std::make_shared<const Mesh>(std::move(mesh));
}

// A model opened from a file, as the command line, File > Open and a drop open one.
void open(Viewer& viewer, bool withTexcoords = false, bool hasTexture = false) {
    viewer.setLoadedModel(cube(withTexcoords), "opened");
    viewer.useOpenedModelLook(hasTexture);
    viewer.apply(Action::ShowLoadedModel);
}

TEST(OpenedModelLook, TheTableIsLitSmoothInTheWhiteLightAlone) {
    EXPECT_TRUE(isLit(kOpenedModelLook.style));
    EXPECT_TRUE(isLit(kOpenedModelLook.texturedStyle));
    EXPECT_TRUE(isTextured(kOpenedModelLook.texturedStyle));
    EXPECT_NE(kOpenedModelLook.style, FillStyle::FlatLit);
    EXPECT_NE(kOpenedModelLook.texturedStyle, FillStyle::TextureFlatLit);
    EXPECT_TRUE(kOpenedModelLook.lights[0]);
    EXPECT_FALSE(kOpenedModelLook.lights[1]);
}

TEST(OpenedModelLook, TheSceneWithoutAFileStartsInTheSeedsLook) {
    Viewer viewer;
    EXPECT_EQ(viewer.object(), 1);
    EXPECT_EQ(lookOf(viewer), kSeedLook);
    EXPECT_EQ(kSeedLook, (Look{FillStyle::Solid, {true, true}}));
    EXPECT_FALSE(viewer.showsOpenedModel());
    // Object 6 without a file (the trefoil knot) is a built-in object: it shares their look.
    press(viewer, {"6", "F4", "k", "1"});
    EXPECT_EQ(lookOf(viewer), (Look{FillStyle::GouraudLit, {true, false}}));
    press(viewer, {"6"});
    EXPECT_EQ(lookOf(viewer), (Look{FillStyle::GouraudLit, {true, false}}));
    EXPECT_EQ(statusText(viewer).find("the seed's look"), std::string::npos);
}

TEST(OpenedModelLook, AnOpenedModelIsShownInTheTablesLook) {
    Viewer viewer;
    open(viewer);
    EXPECT_EQ(viewer.object(), 6);
    EXPECT_TRUE(viewer.showsOpenedModel());
    EXPECT_EQ(lookOf(viewer), openedModelLook(false));
    EXPECT_EQ(lookOf(viewer), (Look{kOpenedModelLook.style, kOpenedModelLook.lights}));
}

TEST(OpenedModelLook, ATexturedModelOpensTexturedOnlyWithTexcoordsAndAnImage) {
    Viewer textured;
    open(textured, true, true);
    EXPECT_EQ(textured.fillStyle(), kOpenedModelLook.texturedStyle);
    Viewer noImage;
    open(noImage, true, false);
    EXPECT_EQ(noImage.fillStyle(), kOpenedModelLook.style);
    Viewer noTexcoords;
    open(noTexcoords, false, true);
    EXPECT_EQ(noTexcoords.fillStyle(), kOpenedModelLook.style);
}

// The keys still switch the lights, the style and the material of the opened model.
TEST(OpenedModelLook, TheKeysStillChangeIt) {
    Viewer viewer;
    open(viewer);
    press(viewer, {"k", "j", "F3", "m"});
    EXPECT_EQ(lookOf(viewer), (Look{FillStyle::FlatLit, {false, true}}));
    EXPECT_EQ(viewer.materialIndex(), 1);
}

// 1-5, 7 and 8 show the built-in objects in their look (the seed's until the keys change it),
// and 6 gives the opened model back its own, as the keys last left either.
TEST(OpenedModelLook, BuiltInObjectsKeepTheirLookAndSixKeepsItsOwn) {
    for (const char* builtIn : {"1", "2", "3", "4", "5", "7", "8"}) {
        Viewer viewer;
        open(viewer);
        press(viewer, {"F3"});
        press(viewer, {builtIn});
        EXPECT_EQ(lookOf(viewer), kSeedLook) << builtIn;
        EXPECT_FALSE(viewer.showsOpenedModel());
        press(viewer, {"F2", "j"});
        press(viewer, {"6"});
        EXPECT_EQ(lookOf(viewer), (Look{FillStyle::FlatLit, {true, false}})) << builtIn;
        press(viewer, {"1"});
        EXPECT_EQ(lookOf(viewer), (Look{FillStyle::Chess, {false, true}})) << builtIn;
    }
}

// Opening a file shows it in the table's look whatever the previous model was in, and leaves
// the built-in objects' look alone.
TEST(OpenedModelLook, OpeningAgainStartsFromTheTable) {
    Viewer viewer;
    press(viewer, {"2", "F2"});
    open(viewer);
    press(viewer, {"F8", "k"});
    open(viewer);
    EXPECT_EQ(lookOf(viewer), openedModelLook(false));
    press(viewer, {"2"});
    EXPECT_EQ(lookOf(viewer), (Look{FillStyle::Chess, {true, true}}));
    // Opened while a built-in object is shown but not shown (the last model, at start).
    viewer.setLoadedModel(cube(false), "again");
    viewer.useOpenedModelLook(false);
    EXPECT_EQ(viewer.object(), 2);
    EXPECT_EQ(lookOf(viewer), (Look{FillStyle::Chess, {true, true}}));
    press(viewer, {"6"});
    EXPECT_EQ(lookOf(viewer), openedModelLook(false));
}

// Opened while the trefoil knot (object 6 without a file) is shown: the knot's look was the
// built-in objects', and they keep it.
TEST(OpenedModelLook, OpenedOverTheKnotTheBuiltInsKeepTheirLook) {
    Viewer viewer;
    press(viewer, {"6", "F2"});
    open(viewer);
    EXPECT_EQ(lookOf(viewer), openedModelLook(false));
    press(viewer, {"5"});
    EXPECT_EQ(lookOf(viewer), (Look{FillStyle::Chess, {true, true}}));
}

TEST(OpenedModelLook, TheStatusLineSaysTheKeysBackToTheSeedsLook) {
    Viewer viewer;
    open(viewer);
    EXPECT_EQ(seedLookKeys(viewer), "F1 k");
    EXPECT_NE(statusText(viewer).find("| F1 k: the seed's look"), std::string::npos)
        << statusText(viewer);
    press(viewer, {"F1", "k"});
    EXPECT_EQ(lookOf(viewer), kSeedLook);
    EXPECT_EQ(statusText(viewer).find("the seed's look"), std::string::npos);
    press(viewer, {"j", "F3"});
    EXPECT_EQ(seedLookKeys(viewer), "F1 j");
    press(viewer, {"2"});  // a built-in object: no hint
    EXPECT_EQ(statusText(viewer).find("the seed's look"), std::string::npos);
}

TEST(OpenedModelLook, TheHelpOverlaySaysTheKeysBackToTheSeedsLook) {
    EXPECT_NE(helpText().find("F1 k    back to the seed's look (solid, both lights)"),
              std::string::npos);
}

}  // namespace
}  // namespace igstudio
