#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/primitives.hpp"
#include "render_fixture.hpp"
#include "scene/key_table.hpp"

namespace igstudio {
namespace inspection_box_current_test {

// Issue 32, item 2: the inspect-a-pixel box described a picture the view no longer showed
// (`F4 inspect:240,180 F1 m 2` drew the unlit cube with the box of the Gouraud tetrahedron).
// Over every key of the key table, the mouse, time and what the panel and the menus change,
// from several states: where the picture under the box changed, the box is hidden; where the
// box is still shown, it says what an inspection of its pixel says now.

constexpr int kWidth = 160;
constexpr int kHeight = 120;

class InspectionBoxCurrent : public RenderTest {
  protected:
    // The frame drawn without the overlays: the picture the box describes.
    static RgbaImage picture(const Viewer& viewer) {
        Frame frame = viewer.buildFrame();
        frame.helpOverlay = false;
        frame.inspectionBox = false;
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        renderer_->render(frame, kWidth, kHeight, target.id());
        return target.readColour();
    }

    // `change` applied after an inspection at the view's centre in state `keys`.
    static void expectBoxCurrent(const std::string& keys, const std::string& name,
                                 const std::function<void(Viewer&)>& change) {
        Viewer viewer;
        viewer.setViewportSize(kWidth, kHeight);
        replay(viewer, keys);
        const std::string inspection =
            "inspect:" + std::to_string(kWidth / 2) + "," + std::to_string(kHeight / 2);
        const std::string first = replay(viewer, inspection);
        ASSERT_TRUE(viewer.inspectedPixel()) << keys;
        ASSERT_TRUE(viewer.buildFrame().inspectionBox) << keys;
        const RgbaImage before = picture(viewer);
        change(viewer);
        const std::string what = keys + " then " + name;
        const bool shown = viewer.buildFrame().inspectionBox;
        EXPECT_EQ(shown, viewer.inspectedPixel().has_value()) << what;
        if (viewer.viewportWidth() == kWidth && viewer.viewportHeight() == kHeight &&
            differingPixels(before, picture(viewer)) != 0) {
            EXPECT_FALSE(shown) << what << ": the picture changed under the box";
        }
        if (shown) {
            // What it says is what an inspection there says now.
            EXPECT_EQ(viewer.inspectedPixel()->line + "\n", first) << what;
            EXPECT_EQ(replay(viewer, inspection), first) << what;
        }
    }
};

const std::vector<std::string> kStates = {"1 F4", "2 9 F3 Left", "7 F8 v", "6 F7 l"};

TEST_F(InspectionBoxCurrent, AfterEveryKeyOfTheKeyTable) {
    int hidden = 0;
    for (const std::string& state : kStates) {
        for (const KeyBinding& binding : keyTable()) {
            const std::string key(binding.key);
            expectBoxCurrent(state, key, [&](Viewer& viewer) {
                viewer.pressKey(key);
                hidden += viewer.inspectedPixel() ? 0 : 1;
            });
        }
    }
    // Nearly every key changes the picture; a few (h, a, Home at home, 9's + and - out of the
    // array, F12, Ctrl+O) do not.
    EXPECT_GT(hidden, static_cast<int>(kStates.size() * keyTable().size()) / 2);
}

TEST_F(InspectionBoxCurrent, AfterTheMouseAndTime) {
    const std::vector<std::string> events = {"drag:5,0",   "drag:0,0",  "pan:7,-3",    "wheel:1",
                                             "wheel:-2",   "wait:0.5",  "a wait:0.25", "pick:2,2",
                                             "pick:80,60", "Left Right"};
    for (const std::string& state : kStates) {
        for (const std::string& event : events) {
            expectBoxCurrent(state, event, [&](Viewer& viewer) { replay(viewer, event); });
        }
    }
}

TEST_F(InspectionBoxCurrent, AfterWhatThePanelAndTheMenusChange) {
    const std::vector<std::pair<std::string, std::function<void(Viewer&)>>> changes = {
        {"degree of freedom value", [](Viewer& v) { v.setDofValue(0, 1.0); }},
        {"degree of freedom speed", [](Viewer& v) { v.setDofSpeed(1, 0.5); }},
        {"up axis", [](Viewer& v) { v.setUpAxis(UpAxis::PlusZ); }},
        {"background colour", [](Viewer& v) { v.setBackground(glm::vec3(0.2F, 0.3F, 0.4F)); }},
        {"axes", [](Viewer& v) { v.setAxesVisible(!v.axesVisible()); }},
        {"model opened",
         [](Viewer& v) { v.setLoadedModel(std::make_shared<const Mesh>(makeCube()), "cube"); }},
        {"texture opened", [](Viewer& v) { v.textureChanged(); }},
        {"view resized", [](Viewer& v) { v.setViewportSize(kWidth * 2, kHeight * 2); }},
        {"sides", [](Viewer& v) { v.setSolidSides(7); }},
    };
    for (const std::string& state : kStates) {
        for (const auto& [name, change] : changes) {
            expectBoxCurrent(state, name, change);
        }
    }
    // A texture or a view size the picture is drawn with, though no frame field shows them.
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    replay(viewer, "5 F5 inspect:80,60");
    viewer.textureChanged();
    EXPECT_FALSE(viewer.inspectedPixel());
    Viewer resized;
    resized.setViewportSize(kWidth, kHeight);
    replay(resized, "5 Left inspect:80,60");
    resized.setViewportSize(kWidth * 2, kHeight * 2);
    EXPECT_FALSE(resized.inspectedPixel());
}

TEST_F(InspectionBoxCurrent, TheQaSweepsSequences) {
    for (const char* keys :
         {"F4 inspect:80,60 F1 m 2",
          "F4 inspect:80,60 Left Left Left Left Left Left Left Left Left PgDown PgDown"}) {
        Viewer viewer;
        viewer.setViewportSize(kWidth, kHeight);
        replay(viewer, keys);
        EXPECT_FALSE(viewer.inspectedPixel()) << keys;
        EXPECT_FALSE(viewer.buildFrame().inspectionBox) << keys;
    }
}

}  // namespace inspection_box_current_test
}  // namespace igstudio
