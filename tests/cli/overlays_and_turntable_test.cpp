// Issue 32, items 1 and 3, on the files `igstudio` writes: the overlays over a transparent
// background keep their panels' opacity (render and PNG-sequence recordings), and a zoomed-in
// turntable's frames depend only on their angle.
#include <QImage>
#include <string>
#include <tuple>
#include <vector>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

using OverlaysAndTurntable = CliTest;

bool sameImage(const QImage& a, const QImage& b) {
    return !a.isNull() && a.size() == b.size() &&
           a.convertToFormat(QImage::Format_RGBA8888) == b.convertToFormat(QImage::Format_RGBA8888);
}

TEST_F(OverlaysAndTurntable, TheOverlaysKeepTheirOpacityOverATransparentBackground) {
    // The help overlay's panel at (600, 500) and the inspect box's beside pixel (320, 240) lie
    // over the background: they were alpha 0 there.
    for (const auto& [keys, x, y] :
         {std::tuple{"h", 600, 500}, std::tuple{"F4 inspect:320,240", 345, 265}}) {
        const ProcessResult run = igstudio(
            {"render", "--no-background", "--no-axes", "--keys", keys, "-o", path("o.png")});
        ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
        const QImage image(QString::fromStdString(path("o.png")));
        ASSERT_FALSE(image.isNull());
        EXPECT_EQ(qAlpha(image.pixel(0, 0)), 0) << keys;
        EXPECT_GE(qAlpha(image.pixel(x, y)), 180) << keys;
        EXPECT_LT(qGray(image.pixel(x, y)), 40) << keys;  // the dark panel, not darkened to 0
    }
    const ProcessResult record = igstudio({"record", "--no-background", "--keys", "h", "--seconds",
                                           "0.08", "--fps", "25", "-o", path("frame-%d.png")});
    ASSERT_TRUE(record.exited && record.exitCode == 0) << record.err;
    for (const char* frame : {"frame-0.png", "frame-1.png"}) {
        const QImage image(QString::fromStdString(path(frame)));
        ASSERT_FALSE(image.isNull()) << frame;
        EXPECT_GE(qAlpha(image.pixel(600, 500)), 180) << frame;
    }
}

TEST_F(OverlaysAndTurntable, AZoomedTurntablesFramesDependOnlyOnTheirAngle) {
    // 4 frames and 8 frames of one turn: frame k of the first is at the angle of frame 2k of the
    // second; and frame 0 is what `render` draws.
    const std::string keys = "6 PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp PgUp";
    const auto record = [&](const std::string& fps, const std::string& stem) {
        const ProcessResult run =
            igstudio({"record", "--size", "160x120", "--keys", keys, "--turntable", "--seconds",
                      "1", "--fps", fps, "-o", path(stem + "-%d.png")});
        EXPECT_TRUE(run.exited && run.exitCode == 0) << run.err;
    };
    record("4", "coarse");
    record("8", "fine");
    const ProcessResult render =
        igstudio({"render", "--size", "160x120", "--keys", keys, "-o", path("still.png")});
    ASSERT_TRUE(render.exited && render.exitCode == 0) << render.err;
    const auto frame = [&](const std::string& name) {
        return QImage(QString::fromStdString(path(name)));
    };
    EXPECT_TRUE(sameImage(frame("coarse-0.png"), frame("still.png")));
    for (int k = 0; k < 4; ++k) {
        EXPECT_TRUE(sameImage(frame("coarse-" + std::to_string(k) + ".png"),
                              frame("fine-" + std::to_string(2 * k) + ".png")))
            << k;
    }
    EXPECT_FALSE(sameImage(frame("coarse-1.png"), frame("coarse-0.png")));
}

}  // namespace
}  // namespace igstudio::cli
