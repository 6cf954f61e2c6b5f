#include "scene/up_axis.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "scene/viewer.hpp"

namespace igstudio {
namespace {

glm::vec4 direction(UpAxis axis) {
    const int index = static_cast<int>(axis) / 2;
    glm::vec4 v(0.0F);
    v[index] = static_cast<int>(axis) % 2 == 0 ? 1.0F : -1.0F;
    return v;
}

TEST(UpAxisRotation, TurnsEachAxisExactlyOntoPlusYKeepingHandedness) {
    for (const UpAxis axis : kUpAxes) {
        SCOPED_TRACE(std::string(upAxisName(axis)));
        const glm::mat4 turn = upAxisRotation(axis);
        EXPECT_EQ(turn * direction(axis), glm::vec4(0.0F, 1.0F, 0.0F, 0.0F));
        EXPECT_EQ(glm::determinant(turn), 1.0F);
        EXPECT_EQ(glm::transpose(turn) * turn, glm::mat4(1.0F));
        EXPECT_EQ(parseUpAxis(upAxisName(axis)), axis);
    }
    EXPECT_EQ(upAxisRotation(UpAxis::PlusY), glm::mat4(1.0F));
    EXPECT_EQ(parseUpAxis("-z"), UpAxis::MinusZ);
    EXPECT_EQ(parseUpAxis("Z"), std::nullopt);
    EXPECT_EQ(parseUpAxis("+W"), std::nullopt);
    EXPECT_EQ(parseUpAxis("+Z "), std::nullopt);
}

TEST(UpAxisViewer, EveryObjectIsTurnedAndAnotherModelKeepsTheTurn) {
    Viewer viewer;
    Viewer plain;
    viewer.setUpAxis(UpAxis::PlusZ);
    const glm::mat4 turn = upAxisRotation(UpAxis::PlusZ);
    for (const char* object : {"1", "2", "5", "6", "7", "8"}) {
        SCOPED_TRACE(object);
        viewer.pressKey(object);
        plain.pressKey(object);
        const Frame turned = viewer.buildFrame();
        const Frame upright = plain.buildFrame();
        ASSERT_EQ(turned.items.size(), upright.items.size());
        for (std::size_t i = 0; i < turned.items.size(); ++i) {
            EXPECT_EQ(turned.items[i].model, turn * upright.items[i].model);
        }
    }
    viewer.pressKey("6");
    viewer.setLoadedModel(viewer.currentObjectItems().front().mesh, "again");
    EXPECT_EQ(viewer.upAxis(), UpAxis::PlusZ);
    EXPECT_EQ(viewer.buildFrame().items.front().model, upAxisRotation(UpAxis::PlusZ));
}

TEST(UpAxisViewer, PickingACopyOfATurnedModelGlidesToItsCentre) {
    Viewer viewer;
    viewer.pressKey("6");
    viewer.setUpAxis(UpAxis::MinusX);
    viewer.pressKey("9");
    const Frame frame = viewer.buildFrame();
    std::uint32_t item = 0;
    while (frame.items[item].pickObject != 5) {
        ++item;
    }
    viewer.applyPick(PickHit{item, 0}, frame);
    viewer.advanceTime(2.0);
    const DrawItem& copy = frame.items[item];
    const glm::vec3 centre(copy.model * glm::vec4(computeBounds(*copy.mesh).center(), 1.0F));
    EXPECT_NEAR(glm::length(viewer.camera().target() - centre), 0.0F, 1e-4F);
}

}  // namespace
}  // namespace igstudio
