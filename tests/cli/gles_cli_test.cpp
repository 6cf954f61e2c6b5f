// `--gles`: the commands draw through OpenGL ES 3.0, and what they draw and print is what they
// draw and print without it (the renderer's two contexts, tests/render/contexts_agree_test.cpp).
#include <gtest/gtest.h>

#include <QImage>
#include <string>
#include <vector>

#include "../common/differing_pixels.hpp"
#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace gles_cli_test {

class GlesCli : public CliTest {};

TEST_F(GlesCli, RenderDrawsAndPicksAsWithoutIt) {
    const std::string model = std::string(IGSTUDIO_DATA_MODELS) + "/meshes/cow.ply";
    const std::vector<std::vector<std::string>> states = {
        {"--keys", "2 l F2 pick:160,120"},
        {"--keys", "7 a wait:2 F3 pick:160,100"},
        {"--model", model, "--keys", "F8 k pick:160,120"},
        {"--keys", "5 F7 9 inspect:160,120"},
    };
    for (const std::vector<std::string>& state : states) {
        SCOPED_TRACE(state.back());
        std::vector<std::string> desktop = {"render", "--size", "320x240"};
        desktop.insert(desktop.end(), state.begin(), state.end());
        std::vector<std::string> es = desktop;
        desktop.insert(desktop.end(), {"-o", path("desktop.png")});
        es.insert(es.end(), {"--gles", "-o", path("es.png")});
        const ProcessResult plain = igstudio(desktop);
        const ProcessResult gles = igstudio(es);
        ASSERT_EQ(plain.exitCode, 0) << plain.err;
        ASSERT_EQ(gles.exitCode, 0) << gles.err;
        EXPECT_NE(plain.out, "");
        EXPECT_EQ(gles.out, plain.out);
        EXPECT_EQ(gles.err, plain.err);
        const QImage a(QString::fromStdString(path("desktop.png")));
        const QImage b(QString::fromStdString(path("es.png")));
        ASSERT_EQ(a.size(), QSize(320, 240));
        ASSERT_EQ(b.size(), a.size());
        EXPECT_EQ(igstudio::test::differingPixels(a, b, 1), 0);
    }
}

}  // namespace gles_cli_test
}  // namespace igstudio::cli
