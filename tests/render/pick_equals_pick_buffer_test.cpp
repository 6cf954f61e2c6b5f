#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "render_fixture.hpp"
#include "scene/pick_colour.hpp"
#include "scene/up_axis.hpp"

namespace igstudio {
namespace {

// Issue 32, item 9: the pick and the pick buffer view (key b) are one pass, so what a pick
// reports at a pixel is what the view shows there, on every pixel: thin crane members, edges
// between triangles, silhouettes, copies of an array.

// The running id the pick buffer view shows for a pick's item and triangle: ids run over the
// frame's items in order.
std::optional<std::uint32_t> runningId(const Frame& frame, const std::optional<PickHit>& hit) {
    if (!hit) {
        return std::nullopt;
    }
    std::uint64_t first = 0;
    for (std::uint32_t item = 0; item < hit->item; ++item) {
        first += frame.items[item].mesh->triangleCount();
    }
    return static_cast<std::uint32_t>((first + hit->triangle) % kPickColourIdCount);
}

class PickEqualsPickBuffer : public RenderTest {
  protected:
    // Every pixel of the view of `keys`: the pick's id, and the colour the b view shows there.
    static void expectEveryPixelAgrees(const std::string& keys, int width, int height, UpAxis up) {
        Viewer viewer;
        viewer.setViewportSize(width, height);
        viewer.setUpAxis(up);
        replay(viewer, keys);
        const Frame frame = viewer.buildFrame();
        Frame pickBuffer = frame;
        pickBuffer.pickBuffer = true;
        Framebuffer target(Framebuffer::Kind::Colour, width, height);
        renderer_->render(pickBuffer, width, height, target.id());
        const RgbaImage shown = target.readColour();
        int hits = 0;
        int disagreements = 0;
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const std::optional<PickHit> hit = renderer_->pick(frame, width, height, x, y, 0);
                const std::optional<std::uint32_t> picked = runningId(frame, hit);
                const std::optional<std::uint32_t> seen =
                    pickIndexOfPixel(std::span<const std::uint8_t, 4>(shown.at(x, y), 4));
                hits += picked ? 1 : 0;
                if (picked != seen && ++disagreements <= 5) {
                    ADD_FAILURE() << keys << " at (" << x << ", " << y << "): pick "
                                  << (picked ? std::to_string(*picked) : "none") << ", b view "
                                  << (seen ? std::to_string(*seen) : "none");
                }
            }
        }
        EXPECT_EQ(disagreements, 0) << keys;
        EXPECT_GT(hits, 0) << keys;
    }
};

TEST_F(PickEqualsPickBuffer, OnEveryPixelOfObjectsAndArrays) {
    for (const char* keys : {"1", "2 Left Up", "5 v", "6 PgUp PgUp", "8 Up Up Up", "2 9",
                             "5 9 + + +", "1 9 - wheel:-3"}) {
        expectEveryPixelAgrees(keys, 64, 48, UpAxis::PlusY);
    }
}

TEST_F(PickEqualsPickBuffer, OnEveryPixelOfTheCranesThinMembers) {
    expectEveryPixelAgrees("7", 96, 72, UpAxis::PlusY);
    expectEveryPixelAgrees("7 PgUp PgUp PgUp Left", 96, 72, UpAxis::PlusZ);
    expectEveryPixelAgrees("7 9 v", 96, 72, UpAxis::PlusY);
}

TEST_F(PickEqualsPickBuffer, TheQaSweepsPixelOfTheCrane) {
    // `render --size 320x240 --up +Z --keys "7 pick:207,110"` printed "pick: none" where b
    // showed an id; the pixels around it, where the jib's members are one pixel wide.
    Viewer viewer;
    viewer.setViewportSize(320, 240);
    viewer.setUpAxis(UpAxis::PlusZ);
    replay(viewer, "7");
    const Frame frame = viewer.buildFrame();
    Frame pickBuffer = frame;
    pickBuffer.pickBuffer = true;
    Framebuffer target(Framebuffer::Kind::Colour, 320, 240);
    renderer_->render(pickBuffer, 320, 240, target.id());
    const RgbaImage shown = target.readColour();
    int disagreements = 0;
    for (int y = 90; y < 130; ++y) {
        for (int x = 187; x < 227; ++x) {
            const std::optional<std::uint32_t> picked =
                runningId(frame, renderer_->pick(frame, 320, 240, x, y, 0));
            disagreements +=
                picked != pickIndexOfPixel(std::span<const std::uint8_t, 4>(shown.at(x, y), 4));
        }
    }
    EXPECT_EQ(disagreements, 0);
}

}  // namespace
}  // namespace igstudio
