// `igstudio render --moving` draws the frame the window draws while the view moves: a model
// over 200k triangles from its stand-in, without anti-aliasing. Without --moving, full detail.
// `--frames` reports the triangles the frame draws, so the stand-in is seen to be drawn, not
// only the anti-aliasing to be off.
#include <QImage>
#include <cmath>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

// A sphere of 500 sides and 250 rings: 249,000 triangles, Gouraud lit, no axes.
const std::vector<std::string> kBigSphere = {"--sides", "500",     "--keys",   "5 F4",
                                             "--size",  "320x240", "--no-axes"};

class MovingRender : public CliTest {
  protected:
    // The image drawn, and the triangles the frame drew (from --frames' report; -1 if none).
    QImage render(const char* name, std::vector<std::string> extra, long* triangles = nullptr) {
        std::vector<std::string> args = {"render", "--frames", "1"};
        args.insert(args.end(), kBigSphere.begin(), kBigSphere.end());
        args.insert(args.end(), extra.begin(), extra.end());
        args.insert(args.end(), {"-o", path(name)});
        const ProcessResult run = igstudio(args);
        EXPECT_TRUE(run.exited && run.exitCode == 0) << run.err;
        if (triangles != nullptr) {
            *triangles = -1;
            const std::size_t end = run.err.find(" triangles");
            const std::size_t start = run.err.rfind(", ", end);
            if (end != std::string::npos && start != std::string::npos) {
                *triangles = std::stol(run.err.substr(start + 2, end - start - 2));
            }
        }
        return QImage(QString::fromStdString(path(name)));
    }
};

bool isBackground(const QImage& image, int x, int y) {
    return image.pixel(x, y) == image.pixel(0, 0);
}

TEST_F(MovingRender, WithoutMovingTheFrameIsFullDetailWithMovingTheStandInsClose) {
    long stillTriangles = 0;
    long movingTriangles = 0;
    const QImage still = render("still.png", {}, &stillTriangles);
    const QImage again = render("again.png", {});
    const QImage moving = render("moving.png", {"--moving"}, &movingTriangles);
    ASSERT_FALSE(still.isNull());
    // The full sphere still; its stand-in moving, of about kStandInTriangles (100,000).
    EXPECT_EQ(stillTriangles, 249'000);
    EXPECT_GT(movingTriangles, 50'000);
    EXPECT_LT(movingTriangles, 150'000);
    ASSERT_EQ(moving.size(), still.size());
    EXPECT_EQ(still, again);   // full detail, as drawn before stand-ins existed: deterministic
    EXPECT_NE(moving, still);  // fewer triangles and no anti-aliasing
    // The silhouettes (intersection over union) and the mean brightness of the object.
    long both = 0;
    long either = 0;
    double stillLight = 0.0;
    double movingLight = 0.0;
    long stillCount = 0;
    long movingCount = 0;
    for (int y = 0; y < still.height(); ++y) {
        for (int x = 0; x < still.width(); ++x) {
            const bool inStill = !isBackground(still, x, y);
            const bool inMoving = !isBackground(moving, x, y);
            both += inStill && inMoving ? 1 : 0;
            either += inStill || inMoving ? 1 : 0;
            if (inStill) {
                stillLight += qGray(still.pixel(x, y));
                ++stillCount;
            }
            if (inMoving) {
                movingLight += qGray(moving.pixel(x, y));
                ++movingCount;
            }
        }
    }
    ASSERT_GT(stillCount, still.width() * still.height() / 10);
    EXPECT_GE(static_cast<double>(both) / static_cast<double>(either), 0.97);
    const double stillMean = stillLight / static_cast<double>(stillCount);
    const double movingMean = movingLight / static_cast<double>(movingCount);
    EXPECT_LT(std::abs(movingMean - stillMean), 0.05 * stillMean);
}

TEST_F(MovingRender, MovingTimesItsFramesAndIsRefusedByOtherCommands) {
    const ProcessResult timed =
        igstudio({"render", "--moving", "--frames", "2", "-o", path("timed.png")});
    EXPECT_TRUE(timed.exited && timed.exitCode == 0) << timed.err;
    EXPECT_EQ(timed.err.rfind("frames: 2 median ", 0), 0U) << timed.err;
    EXPECT_NE(timed.err.find(" ms, "), std::string::npos) << timed.err;
    const ProcessResult exported = igstudio({"export", "--moving", "-o", path("x.ply")});
    EXPECT_TRUE(failedWith(exported, 2, {"--moving"}));
}

}  // namespace
}  // namespace igstudio::cli
