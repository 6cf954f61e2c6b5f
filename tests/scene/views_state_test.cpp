// The state of the views that show how it works (n, b, g) and what buildFrame hands the renderer.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/crane/crane.hpp"
#include "scene/dof_colours.hpp"
#include "scene/status_text.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

TEST(ViewState, NormalsCycleOffFaceVertexOff) {
    Viewer viewer;
    viewer.pressKey("2");
    EXPECT_EQ(viewer.buildFrame().normals, NormalsView::Off);
    viewer.pressKey("n");
    EXPECT_EQ(viewer.buildFrame().normals, NormalsView::Face);
    EXPECT_NE(statusText(viewer).find("| face normals |"), std::string::npos);
    viewer.pressKey("N");
    EXPECT_EQ(viewer.buildFrame().normals, NormalsView::Vertex);
    EXPECT_NE(statusText(viewer).find("| vertex normals |"), std::string::npos);
    viewer.pressKey("n");
    EXPECT_EQ(viewer.normalsView(), NormalsView::Off);
    EXPECT_EQ(statusText(viewer).find("normals"), std::string::npos);
}

TEST(ViewState, NormalsAreAFixedFractionOfTheModelsSize) {
    Viewer viewer;
    viewer.pressKey("2");
    viewer.pressKey("n");
    // The cube spans [-1, 1]^3: its diagonal is 2 sqrt(3), and the lines 4% of it.
    EXPECT_NEAR(viewer.buildFrame().normalLength, 0.04F * 2.0F * std::sqrt(3.0F), 1e-6F);
    // The same length in every copy of an array, and whatever the crane's pose.
    viewer.pressKey("9");
    EXPECT_NEAR(viewer.buildFrame().normalLength, 0.04F * 2.0F * std::sqrt(3.0F), 1e-6F);
    viewer.pressKey("9");
    viewer.pressKey("7");
    const float crane = viewer.buildFrame().normalLength;
    viewer.pressKey("s");
    viewer.pressKey("z");
    EXPECT_EQ(viewer.buildFrame().normalLength, crane);
}

TEST(ViewState, PickBufferToggles) {
    Viewer viewer;
    EXPECT_FALSE(viewer.buildFrame().pickBuffer);
    viewer.pressKey("b");
    EXPECT_TRUE(viewer.buildFrame().pickBuffer);
    EXPECT_NE(statusText(viewer).find("| pick buffer |"), std::string::npos);
    viewer.pressKey("B");
    EXPECT_FALSE(viewer.buildFrame().pickBuffer);
}

TEST(ViewState, FramesOfTheCraneColourTheDrivenNodesByTheirDegree) {
    Viewer viewer;
    viewer.pressKey("7");
    EXPECT_TRUE(viewer.buildFrame().nodeAxes.empty());
    viewer.pressKey("g");
    const Frame frame = viewer.buildFrame();
    std::vector<NodeFrame> nodes;
    viewer.crane().appendNodeFrames(nodes);
    ASSERT_EQ(frame.nodeAxes.size(), nodes.size());
    int driven[3] = {0, 0, 0};
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        EXPECT_EQ(frame.nodeAxes[i].world, upAxisRotation(viewer.upAxis()) * nodes[i].world);
        if (nodes[i].dof) {
            ++driven[*nodes[i].dof];
            EXPECT_EQ(frame.nodeAxes[i].dofColour, std::optional(dofColour(*nodes[i].dof)));
        } else {
            EXPECT_FALSE(frame.nodeAxes[i].dofColour.has_value());
        }
    }
    // Slewing drives the slewing unit; trolley travel the trolley; the hook height the cable
    // (its two ends) and the hook block.
    EXPECT_EQ(driven[0], 1);
    EXPECT_EQ(driven[1], 1);
    EXPECT_EQ(driven[2], 2);
    EXPECT_EQ(frame.nodeAxes[0].world,
              upAxisRotation(viewer.upAxis()) * viewer.crane().worldMatrix("crane").value());
    viewer.pressKey("g");
    EXPECT_TRUE(viewer.buildFrame().nodeAxes.empty());
}

}  // namespace
}  // namespace igstudio
