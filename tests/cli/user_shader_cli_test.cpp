// `--shader`, `compare` and `shader-template` through the real binary: exit status, messages
// and what compare prints.
#include <signal.h>

#include <QImage>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

// Compare's "worst pixel: X,Y yours R,G,B built-in R,G,B" line.
struct WorstPixel {
    int x = 0;
    int y = 0;
    std::array<int, 3> yours{};
    std::array<int, 3> builtIn{};
};

std::optional<WorstPixel> worstPixel(const std::string& out) {
    const std::size_t at = out.find("worst pixel: ");
    WorstPixel worst;
    if (at == std::string::npos ||
        std::sscanf(out.c_str() + at, "worst pixel: %d,%d yours %d,%d,%d built-in %d,%d,%d",
                    &worst.x, &worst.y, &worst.yours[0], &worst.yours[1], &worst.yours[2],
                    &worst.builtIn[0], &worst.builtIn[1], &worst.builtIn[2]) != 8) {
        return std::nullopt;
    }
    return worst;
}

const std::string kShaders = IGSTUDIO_DATA_SHADERS;

using UserShaderCli = CliTest;

TEST_F(UserShaderCli, CompareOfTheSeedsPhongPasses) {
    const ProcessResult result = igstudio({"compare", "--shader", kShaders + "/seed_phong.frag",
                                           "--size", "320x240", "--keys", "5 F4"});
    ASSERT_TRUE(result.exited) << result.err;
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("largest difference: R "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("mean difference: R "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("pixels over 2/255: 0 of 76800"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("result: pass"), std::string::npos) << result.out;
}

TEST_F(UserShaderCli, CompareOfTheWrongShaderFailsAndNamesTheWorstPixel) {
    const ProcessResult result =
        igstudio({"compare", "--shader", kShaders + "/wrong_highlight.frag", "--size", "320x240",
                  "--keys", "5", "-o", path("diff.png")});
    ASSERT_TRUE(result.exited) << result.err;
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    const std::optional<WorstPixel> worst = worstPixel(result.out);
    ASSERT_TRUE(worst) << result.out;
    EXPECT_NE(result.out.find("result: fail"), std::string::npos);
    // The heat map: the worst pixel is the hottest, where the rest of the sphere is dim.
    const QImage map(QString::fromStdString(path("diff.png")));
    ASSERT_FALSE(map.isNull());
    EXPECT_EQ(map.width(), 320);
    const QColor hottest = map.pixelColor(worst->x, worst->y);
    EXPECT_GT(hottest.red(), 200);
    EXPECT_LT(map.pixelColor(2, 2).red(), 80);
}

// The heat map's colour for the smallest difference, 1/255, at the default tolerance (2): half
// way from blue to red, a purple, as the docs give it. The seed's Phong in F4 differs from the
// built-in lighting by 1/255 on some pixels and agrees on the rest, which are dim grey.
TEST_F(UserShaderCli, TheHeatMapShowsOneStepInPurple) {
    const ProcessResult result =
        igstudio({"compare", "--shader", kShaders + "/seed_phong.frag", "--size", "160x120",
                  "--keys", "5 F4", "-o", path("diff.png")});
    ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
    ASSERT_NE(result.out.find("largest difference: R 0 G 0 B 1 (/255)"), std::string::npos)
        << result.out;
    const QImage map(QString::fromStdString(path("diff.png")));
    ASSERT_FALSE(map.isNull());
    int oneStep = 0;
    int other = 0;
    for (int y = 0; y < map.height(); ++y) {
        for (int x = 0; x < map.width(); ++x) {
            const QRgb pixel = map.pixel(x, y);
            const bool dimGrey =
                qRed(pixel) == qGreen(pixel) && qGreen(pixel) == qBlue(pixel) && qRed(pixel) <= 64;
            oneStep += pixel == qRgb(128, 38, 115) ? 1 : 0;
            other += !dimGrey && pixel != qRgb(128, 38, 115) ? 1 : 0;
        }
    }
    EXPECT_GT(oneStep, 0);
    EXPECT_EQ(other, 0);
}

TEST_F(UserShaderCli, ATolerancePassesWhatItCovers) {
    const std::vector<std::string> args = {
        "compare", "--shader", kShaders + "/wrong_highlight.frag", "--size", "160x120",
        "--keys",  "5"};
    std::vector<std::string> loose = args;
    loose.insert(loose.end(), {"--tolerance", "255"});
    EXPECT_EQ(igstudio(loose).exitCode, 0);
    std::vector<std::string> bad = args;
    bad.insert(bad.end(), {"--tolerance", "a lot"});
    EXPECT_TRUE(failedWith(igstudio(bad), 2, {"--tolerance"}));
}

TEST_F(UserShaderCli, CompareNeedsAShaderAndALitStyle) {
    EXPECT_TRUE(failedWith(igstudio({"compare"}), 2, {"--shader"}));
    EXPECT_TRUE(failedWith(igstudio({"compare", "--tolerance"}), 2, {"--tolerance"}));
    EXPECT_TRUE(failedWith(
        igstudio({"compare", "--shader", kShaders + "/seed_phong.frag", "--frames", "2"}), 2,
        {"--frames"}));
    const ProcessResult help = igstudio({"compare", "--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--tolerance N"), std::string::npos);
    EXPECT_TRUE(failedWith(igstudio({"compare", "--shader", kShaders + "/seed_phong.frag", "--size",
                                     "160x120", "--keys", "F1"}),
                           2, {"not lit"}));
}

TEST_F(UserShaderCli, AShaderThatDoesNotCompileFailsTheRenderOnTheUsersLine) {
    const std::string shader =
        write("bad.frag", "// one\n// two\nvoid main() {\n    fragColour = vec4(nrmal, 1.0);\n}\n");
    const ProcessResult result =
        igstudio({"render", "--shader", shader, "--size", "160x120", "-o", path("out.png")});
    EXPECT_TRUE(failedWith(result, 1, {"bad.frag", "does not compile"}));
    EXPECT_NE(result.err.find("bad.frag:4:"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("nrmal"), std::string::npos) << result.err;
    EXPECT_FALSE(std::filesystem::exists(path("out.png")));
}

TEST_F(UserShaderCli, AMissingOrBinaryShaderFileIsNamed) {
    EXPECT_TRUE(failedWith(igstudio({"render", "--shader", path("none.frag"), "-o", path("o.png")}),
                           1, {"none.frag"}));
    const std::string binary = write("binary.frag", std::string("void\0main", 9));
    EXPECT_TRUE(failedWith(igstudio({"render", "--shader", binary, "-o", path("o.png")}), 1,
                           {"binary.frag", "byte 4"}));
    EXPECT_TRUE(failedWith(igstudio({"render", "--vertex-shader", binary, "-o", path("o.png")}), 2,
                           {"--shader"}));
}

TEST_F(UserShaderCli, TheTemplateIsAShaderThatDraws) {
    const ProcessResult printed = igstudio({"shader-template"});
    ASSERT_EQ(printed.exitCode, 0);
    EXPECT_NE(printed.out.find("uniform Light light[2];"), std::string::npos);
    const std::string shader = write("template.frag", printed.out);
    const ProcessResult result =
        igstudio({"render", "--shader", shader, "--size", "160x120", "-o", path("out.png")});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_TRUE(std::filesystem::exists(path("out.png")));
}

// The numbers of each "inspect:" line that gives the user's colour: "total R,G,B yours R,G,B
// difference R,G,B (/255)" (the line's end when the style is not textured).
struct SideBySide {
    std::array<double, 3> total{};
    std::array<double, 3> yours{};
    std::array<double, 3> difference{};
};

std::vector<SideBySide> sideBySide(const std::string& out) {
    std::vector<SideBySide> found;
    for (std::size_t at = out.find("total "); at != std::string::npos;
         at = out.find("total ", at + 1)) {
        SideBySide v;
        if (std::sscanf(out.c_str() + at,
                        "total %lf,%lf,%lf yours %lf,%lf,%lf difference %lf,%lf,%lf (/255)",
                        &v.total[0], &v.total[1], &v.total[2], &v.yours[0], &v.yours[1],
                        &v.yours[2], &v.difference[0], &v.difference[1], &v.difference[2]) == 9) {
            found.push_back(v);
        }
    }
    return found;
}

double largestOf(const std::array<double, 3>& values) {
    return std::max({std::abs(values[0]), std::abs(values[1]), std::abs(values[2])});
}

// With the user's shader drawing, `inspect:` gives its colour beside the reference's: the seed's
// Phong written as a user shader is within 1/255 of it in the white highlight and at two points
// away from it, in the three lit styles.
TEST_F(UserShaderCli, InspectGivesTheSeedsPhongBesideTheReferenceWithin1Of255) {
    const ProcessResult result = igstudio(
        {"render", "--shader", kShaders + "/seed_phong.frag", "--size", "320x240", "--keys",
         "5 inspect:160,93 inspect:130,150 inspect:200,160 F4 inspect:160,93 inspect:130,150 F3 "
         "inspect:160,93",
         "-o", path("out.png")});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::vector<SideBySide> inspected = sideBySide(result.out);
    ASSERT_EQ(inspected.size(), 6U) << result.out;
    for (const SideBySide& values : inspected) {
        EXPECT_LE(largestOf(values.difference), 1.0) << result.out;
        for (std::size_t c = 0; c < 3; ++c) {
            // The difference is yours minus the total, in 1/255 steps (each printed rounded).
            EXPECT_NEAR(values.difference[c] / 255.0, values.yours[c] - values.total[c], 0.0011);
        }
    }
    // The highlight: its specular term makes the total near white.
    EXPECT_GT(inspected.front().total[1], 0.95) << result.out;
}

// The deliberately wrong shader (R = reflect(L, N)): at compare's worst pixel inspect gives the
// same colour compare read back, and the difference compare found there; away from the
// highlights, where its bug does not show, none.
TEST_F(UserShaderCli, InspectShowsTheWrongShadersDifferenceInTheHighlightOnly) {
    const std::string shader = kShaders + "/wrong_highlight.frag";
    const ProcessResult compared =
        igstudio({"compare", "--shader", shader, "--size", "320x240", "--keys", "5"});
    const std::optional<WorstPixel> worst = worstPixel(compared.out);
    ASSERT_TRUE(worst) << compared.out;
    const ProcessResult result =
        igstudio({"render", "--shader", shader, "--size", "320x240", "--keys",
                  "5 inspect:" + std::to_string(worst->x) + "," + std::to_string(worst->y) +
                      " inspect:130,150",
                  "-o", path("out.png")});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::vector<SideBySide> inspected = sideBySide(result.out);
    ASSERT_EQ(inspected.size(), 2U) << result.out;
    const SideBySide& highlight = inspected.front();
    for (std::size_t c = 0; c < 3; ++c) {
        const double yours = worst->yours[c];
        const double builtIn = worst->builtIn[c];
        EXPECT_NEAR(highlight.yours[c] * 255.0, yours, 1.0) << result.out;
        EXPECT_NEAR(highlight.difference[c], yours - builtIn, 1.0) << result.out;
    }
    EXPECT_GT(largestOf(highlight.difference), 30.0) << result.out;
    EXPECT_LE(largestOf(inspected.back().difference), 1.0) << result.out;
}

// Where the user's shader does not draw (F9: the built-in lighting; an unlit style), the line is
// the reference's alone, as without --shader.
TEST_F(UserShaderCli, InspectWithoutTheUsersShaderDrawingIsTheReferenceAlone) {
    const ProcessResult builtIn =
        igstudio({"render", "--shader", kShaders + "/seed_phong.frag", "--size", "320x240",
                  "--keys", "5 F9 inspect:160,93 F1 inspect:160,93", "-o", path("out.png")});
    ASSERT_EQ(builtIn.exitCode, 0) << builtIn.err;
    EXPECT_EQ(builtIn.out.find("yours"), std::string::npos) << builtIn.out;
    const ProcessResult without =
        igstudio({"render", "--size", "320x240", "--keys", "5 F8 inspect:160,93 F1 inspect:160,93",
                  "-o", path("plain.png")});
    ASSERT_EQ(without.exitCode, 0) << without.err;
    EXPECT_EQ(builtIn.out, without.out);
}

std::string contentsOf(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Waits, up to a minute, until `condition` holds (polled: the child writes on its own time).
template <typename Condition>
bool eventually(Condition condition) {
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (!condition()) {
        if (std::chrono::steady_clock::now() > giveUp) {
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
}

// render --watch draws the picture again when the shader is saved (here as editors save: a new
// file renamed over the old one), and runs until it is stopped.
TEST_F(UserShaderCli, RenderWatchDrawsAgainWhenTheShaderChanges) {
    const std::string shader =
        write("mine.frag", "void main() { fragColour = vec4(1, 0, 0, 1); }\n");
    const std::string out = path("out.png");
    ProcessOptions options;
    bool redrawn = false;
    bool blue = false;
    options.whileRunning = [&](pid_t child) {
        if (eventually([&] { return std::filesystem::exists(out); })) {
            const std::string red = contentsOf(out);
            std::ofstream(shader + ".next") << "void main() { fragColour = vec4(0, 0, 1, 1); }\n";
            std::filesystem::rename(shader + ".next", shader);
            redrawn =
                eventually([&] { return contentsOf(out) != red && !contentsOf(out).empty(); });
            const QImage image(QString::fromStdString(out));
            blue = image.pixelColor(80, 60) == QColor(0, 0, 255);
            // The line of a redraw comes just after its picture: a third change, drawn once the
            // second's line is out, so that stopping the program cannot cut that line off.
            const std::string second = contentsOf(out);
            std::ofstream(shader + ".next") << "void main() { fragColour = vec4(0, 1, 0, 1); }\n";
            std::filesystem::rename(shader + ".next", shader);
            (void)eventually([&] { return contentsOf(out) != second && !contentsOf(out).empty(); });
        }
        kill(child, SIGTERM);
    };
    const ProcessResult result = runProcess(
        IGSTUDIO_BINARY,
        {"render", "--watch", "--shader", shader, "--size", "160x120", "--keys", "5", "-o", out},
        options);
    EXPECT_TRUE(redrawn) << result.err;
    EXPECT_TRUE(blue) << result.err;
    EXPECT_EQ(result.signal, SIGTERM) << result.err;
    EXPECT_NE(result.out.find("rendered " + out + "\nrendered " + out), std::string::npos)
        << result.out;
}

}  // namespace
}  // namespace igstudio::cli
