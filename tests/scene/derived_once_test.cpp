// A frame asks the mesh's cache for what it derives (core/mesh_cache.hpp): an n x n array of a
// model makes no pass over the model in any frame after the first, whatever n.
#include <gtest/gtest.h>

#include <memory>

#include "core/mesh_cache.hpp"
#include "core/solids.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

TEST(DerivedOnce, FramesOfATenByTenArrayMakeNoPassOverTheModelAfterTheFirst) {
    const auto mesh = std::make_shared<const Mesh>(makeSphere(60, 30));
    Viewer viewer;
    viewer.setLoadedModel(mesh, "sphere");
    viewer.pressKey("6");
    viewer.pressKey("9");
    while (viewer.arraySize() < 10) {
        viewer.pressKey("+");
    }
    ASSERT_EQ(viewer.buildFrame().items.size(), 100U);
    const std::size_t passes = mesh->derived().passes();
    EXPECT_GE(passes, 1U);  // the bounds, taken once
    for (int frame = 0; frame < 5; ++frame) {
        EXPECT_EQ(viewer.buildFrame().items.size(), 100U);
    }
    viewer.pressKey("Up");  // orbiting moves the camera, not the model
    (void)viewer.buildFrame();
    EXPECT_EQ(mesh->derived().passes(), passes);
}

}  // namespace
}  // namespace igstudio
