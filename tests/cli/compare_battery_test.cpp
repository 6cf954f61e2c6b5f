// compare's battery of states: the default one when the command line gives no STATE, a
// teacher's own with --states FILE, and a STATE compared alone.
#include <QImage>
#include <algorithm>
#include <fstream>
#include <iterator>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace compare_battery_test {

const std::string kShaders = IGSTUDIO_DATA_SHADERS;
const std::string kSeed = kShaders + "/seed_phong.frag";
const std::string kWrong = kShaders + "/wrong_highlight.frag";

// The lines that start with `prefix`.
std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
    std::vector<std::string> lines;
    std::size_t from = 0;
    while (from < text.size()) {
        const std::size_t end = std::min(text.find('\n', from), text.size());
        const std::string line = text.substr(from, end - from);
        if (line.starts_with(prefix)) {
            lines.push_back(line);
        }
        from = end + 1;
    }
    return lines;
}

using CompareBattery = CliTest;

TEST_F(CompareBattery, TheSeedPassesEveryStateOfTheDefaultBattery) {
    const ProcessResult result = igstudio({"compare", "--shader", kSeed, "--size", "160x120"});
    ASSERT_TRUE(result.exited) << result.err;
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("against the built-in lighting, 160x120, 14 states\n"),
              std::string::npos)
        << result.out;
    const std::vector<std::string> states = linesStartingWith(result.out, "state ");
    ASSERT_EQ(states.size(), 14U) << result.out;
    for (const std::string& state : states) {
        EXPECT_NE(state.find("): pass, largest difference "), std::string::npos) << state;
    }
    EXPECT_EQ(states.front(), "state 1 (--keys \"5\"): pass, largest difference 0/255");
    EXPECT_NE(states.back().find("small_bunny.ply --keys \"k\""), std::string::npos);
    EXPECT_NE(result.out.find("\nresult: pass\n"), std::string::npos);
    EXPECT_EQ(result.err, "");
}

TEST_F(CompareBattery, AWrongShaderFailsInTheFirstStateThatShowsItsMistake) {
    const ProcessResult result =
        igstudio({"compare", "--shader", kWrong, "--size", "160x120", "-o", path("diff.png")});
    ASSERT_TRUE(result.exited) << result.err;
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    // With no light there is no highlight to put in the wrong place.
    EXPECT_NE(result.out.find("state 4 (--keys \"5 j k\"): pass"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("state 1 (--keys \"5\"): fail, largest difference 75/255"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("\nfirst failing state: 1 (--keys \"5\")\nlargest difference: "),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("\nresult: fail\n"), std::string::npos);
    const QImage map(QString::fromStdString(path("diff.png")));
    ASSERT_FALSE(map.isNull());
    EXPECT_EQ(map.width(), 160);
    EXPECT_EQ(map.height(), 120);
}

// The pixels of `file` that are the X axis' red.
int redPixels(const std::string& file) {
    const QImage image(QString::fromStdString(file));
    int red = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            red += c.red() > 180 && c.green() < 60 && c.blue() < 60 ? 1 : 0;
        }
    }
    return red;
}

TEST_F(CompareBattery, TheCommandLinesLookAppliesToEveryState) {
    const auto reference = [&](const std::string& stem, std::vector<std::string> more) {
        std::vector<std::string> args = {"compare", "--shader",   kWrong,    "--size",
                                         "160x120", "--pictures", path(stem)};
        args.insert(args.end(), more.begin(), more.end());
        EXPECT_EQ(igstudio(args).exitCode, 1);
        return path(stem) + "-reference.png";
    };
    EXPECT_GT(redPixels(reference("axes", {})), 0);
    EXPECT_EQ(redPixels(reference("none", {"--no-axes"})), 0);
    EXPECT_TRUE(QImage(QString::fromStdString(path("none-yours.png"))).width() == 160);
    EXPECT_TRUE(QImage(QString::fromStdString(path("none-difference.png"))).width() == 160);
}

// The seed's equation with code only a fragment shader can run: F4 and F7 run it per pixel,
// so compare does not hold it against the per-vertex reference there, and says why.
TEST_F(CompareBattery, AShaderThatRunsPerPixelInGouraudIsNotComparedWithThePerVertexReference) {
    std::ifstream in(kSeed);
    std::string seed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string normalized = "vec3 N = normalize(normal);";
    ASSERT_NE(seed.find(normalized), std::string::npos);
    seed.replace(seed.find(normalized), normalized.size(),
                 normalized + "\n    if (gl_FragCoord.x < 0.0) {\n        discard;\n    }");
    const std::string shader = write("fragcoord.frag", seed);
    const std::string why =
        "skipped: your shader runs per pixel in Gouraud shading (F4, F7), as the warning says, "
        "and the reference per vertex: their pictures differ where neither is wrong";
    const ProcessResult battery = igstudio({"compare", "--shader", shader, "--size", "160x120"});
    EXPECT_EQ(battery.exitCode, 0) << battery.out << battery.err;
    EXPECT_NE(battery.out.find("state 11 (--keys \"5 F4\"): " + why + "\n"), std::string::npos)
        << battery.out;
    EXPECT_NE(battery.out.find("state 13 (--keys \"5 F7\"): " + why + "\n"), std::string::npos);
    EXPECT_EQ(linesStartingWith(battery.out, "state ").size(), 14U);
    // A battery of states that are all skipped passes nothing (after the warning).
    const ProcessResult none = igstudio({"compare", "--shader", shader, "--size", "160x120",
                                         "--states", write("gouraud.txt", "--keys \"5 F4\"\n")});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_NE(none.err.find("\nigstudio: compare: no state of the battery could be compared, so "
                            "there is nothing to pass\n"),
              std::string::npos)
        << none.err;
    const ProcessResult alone =
        igstudio({"compare", "--shader", shader, "--size", "160x120", "--keys", "5 F4"});
    EXPECT_EQ(alone.exitCode, 2);
    EXPECT_NE(alone.err.find("igstudio: compare: the state is not compared: your shader runs per "
                             "pixel in Gouraud shading"),
              std::string::npos)
        << alone.err;
}

// The reference is drawn with the model where it is: a vertex shader that moves it is refused
// with the reason, and one that leaves it in place is compared.
TEST_F(CompareBattery, AVertexShaderThatMovesTheModelIsRefusedAndOneThatDoesNotIsCompared) {
    const std::string moved = write("moved.vert",
                                    "void main() {\n    position += normalize(normal) * 0.02;\n"
                                    "    gl_Position = projection * vec4(position, 1.0);\n}\n");
    const std::string still = write("still.vert", "void main() {}\n");
    const ProcessResult refused =
        igstudio({"compare", "--shader", kSeed, "--vertex-shader", moved, "--size", "160x120"});
    EXPECT_TRUE(failedWith(refused, 2,
                           {"compare: your vertex shader moves the model (",
                            " pixels are drawn on in one picture only), and the reference is "
                            "drawn with the model unmoved: the two cannot be compared"}));
    EXPECT_NE(refused.err.find("\nigstudio: compare: in state 1 (--keys \"5\")\n"),
              std::string::npos)
        << refused.err;
    EXPECT_EQ(refused.out.find("result: "), std::string::npos) << refused.out;
    const ProcessResult alone = igstudio({"compare", "--shader", kSeed, "--vertex-shader", moved,
                                          "--size", "160x120", "--keys", "5 F4"});
    EXPECT_TRUE(failedWith(alone, 2, {"your vertex shader moves the model"}));
    const ProcessResult compared =
        igstudio({"compare", "--shader", kSeed, "--vertex-shader", still, "--size", "160x120"});
    EXPECT_EQ(compared.exitCode, 0) << compared.out << compared.err;
}

TEST_F(CompareBattery, AStateOnTheCommandLineIsComparedAlone) {
    const ProcessResult result =
        igstudio({"compare", "--shader", kWrong, "--size", "160x120", "--keys", "5 j k"});
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_TRUE(linesStartingWith(result.out, "state ").empty()) << result.out;
    EXPECT_NE(result.out.find("against the built-in lighting, 160x120\n"), std::string::npos);
}

TEST_F(CompareBattery, AStateComparedAloneNamesTheMistakeToo) {
    const ProcessResult result =
        igstudio({"compare", "--shader", kWrong, "--size", "320x240", "--keys", "5"});
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    EXPECT_NE(result.out.find("\nworst pixel: "), std::string::npos);
    EXPECT_NE(result.out.find("\nmistake: your highlight is the reflection of L, not of -L: "
                              "reflect(L, N) for reflect(-L, N)\nresult: fail\n"),
              std::string::npos)
        << result.out;
}

TEST_F(CompareBattery, ATeachersStatesFileIsTheBattery) {
    const std::string states = write("states.txt",
                                     "# light 1 alone, then both in brass\n"
                                     "\n"
                                     "--keys \"5 j k\"\r\n"
                                     "  --keys \"5 m\"   --no-axes\n");
    const ProcessResult result =
        igstudio({"compare", "--shader", kWrong, "--size", "160x120", "--states", states});
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    const std::vector<std::string> lines = linesStartingWith(result.out, "state ");
    ASSERT_EQ(lines.size(), 2U) << result.out;
    EXPECT_EQ(lines[0], "state 1 (--keys \"5 j k\"): pass, largest difference 0/255");
    EXPECT_TRUE(lines[1].starts_with(
        "state 2 (--keys \"5 m\"   --no-axes): fail, largest difference 147/255, "))
        << lines[1];
    EXPECT_NE(result.out.find(", 2 states\n"), std::string::npos);
    EXPECT_NE(result.out.find("first failing state: 2 "), std::string::npos);
}

TEST_F(CompareBattery, ABadStatesFileIsAUsageErrorThatNamesTheLine) {
    const auto compare = [&](const std::string& file) {
        return igstudio({"compare", "--shader", kSeed, "--size", "160x120", "--states", file});
    };
    EXPECT_TRUE(failedWith(compare(path("none.txt")), 2, {"--states: cannot read", "none.txt"}));
    EXPECT_TRUE(failedWith(compare(write("empty.txt", "# nothing\n\n")), 2, {"holds no state"}));
    EXPECT_TRUE(failedWith(compare(write("size.txt", "--keys \"5\"\n--size 10x10\n")), 2,
                           {"size.txt:2: --size is the command line's, for every state"}));
    EXPECT_TRUE(failedWith(compare(write("quote.txt", "--keys \"5 j\n")), 2,
                           {"quote.txt:1: a quote is not closed"}));
    EXPECT_TRUE(
        failedWith(compare(write("key.txt", "--keys \"5 nokey\"\n")), 2, {"key.txt:1: ", "nokey"}));
    EXPECT_TRUE(failedWith(compare(write("binary.txt", std::string("\x7f"
                                                                   "ELF\x02\x01\0\0",
                                                                   8))),
                           2, {"binary.txt:1: "}));
    const ProcessResult unlit = compare(write("unlit.txt", "--keys \"5\"\n--keys \"5 F1\"\n"));
    EXPECT_TRUE(failedWith(unlit, 2, {"not lit"}));
    EXPECT_NE(unlit.err.find("in state 2 (--keys \"5 F1\")"), std::string::npos) << unlit.err;
    EXPECT_TRUE(failedWith(igstudio({"compare", "--shader", kSeed, "--keys", "5", "--states",
                                     write("one.txt", "--keys \"5\"\n")}),
                           2, {"not both"}));
    EXPECT_TRUE(failedWith(igstudio({"compare", "--shader", kSeed, "--states"}), 2,
                           {"--states needs a value"}));
}

}  // namespace compare_battery_test
}  // namespace igstudio::cli
