#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "../common/differing_pixels.hpp"

namespace {

struct Result {
    int status = -1;
    std::string output;
};

// Runs igstudio with `arguments` (shell words) without any display, as a script or CI would.
Result igstudio(const std::string& arguments) {
    const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY " +
                                std::string(IGSTUDIO_BINARY) + " " + arguments + " 2>&1";
    Result run;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return run;
    }
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
        run.output += buffer.data();
    }
    const int status = pclose(pipe);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

class Cli : public ::testing::Test {
  protected:
    QTemporaryDir folder_;
    std::string file(const char* name) { return folder_.filePath(name).toStdString(); }

    QImage render(const std::string& keys, const char* name) {
        const Result run =
            igstudio("render --size 640x480 --keys \"" + keys + "\" -o " + file(name));
        EXPECT_EQ(run.status, 0) << run.output;
        EXPECT_EQ(run.output, "");
        return QImage(QString::fromStdString(file(name)));
    }
};

TEST_F(Cli, VersionIsOneLine) {
    const Result run = igstudio("--version");
    EXPECT_EQ(run.status, 0);
    EXPECT_EQ(run.output, "igstudio " IGSTUDIO_VERSION "\n");
}

TEST_F(Cli, HelpNamesEveryCommand) {
    const Result run = igstudio("--help");
    EXPECT_EQ(run.status, 0);
    for (const char* command :
         {"render", "export", "info", "graph", "compare", "shader-template", "--version"}) {
        EXPECT_NE(run.output.find(command), std::string::npos) << command;
    }
}

TEST_F(Cli, RenderShowsTheHelpOverlayOnlyAfterH) {
    const QImage plain = render("2", "plain.png");
    const QImage help = render("2 H", "help.png");
    const QImage hidden = render("2 H h", "hidden.png");
    ASSERT_EQ(plain.size(), QSize(640, 480));
    ASSERT_EQ(help.size(), plain.size());
    // The overlay's panel and text cover much of the frame; a second H takes all of it away.
    EXPECT_GT(igstudio::test::differingPixels(plain, help), 640 * 480 / 10);
    EXPECT_EQ(igstudio::test::differingPixels(plain, hidden), 0);
    // Text is drawn: the panel holds both dark and light pixels.
    int light = 0;
    int dark = 0;
    for (int y = 20; y < 240; ++y) {
        for (int x = 20; x < 300; ++x) {
            const int grey = qGray(help.pixel(x, y));
            light += grey > 200 ? 1 : 0;
            dark += grey < 100 ? 1 : 0;
        }
    }
    EXPECT_GT(light, 200);
    EXPECT_GT(dark, 20000);
}

// Whether `output` is a miss then one Phong inspection with both lights, word for word in the
// documented shape (numbers where numbers go). Tokens, not std::regex: libstdc++'s regex
// makes g++ 12 warn in the sanitizer build.
bool isInspectionOutput(const std::string& output) {
    const auto isNumber = [](const std::string& token) {
        char* end = nullptr;
        std::strtod(token.c_str(), &end);
        return !token.empty() && end == token.c_str() + token.size();
    };
    // Three numbers joined by commas; `threeDecimals`: each written as D.DDD in 0..1.
    const auto isTriple = [&](const std::string& token, bool threeDecimals) {
        std::istringstream parts(token);
        int count = 0;
        for (std::string part; std::getline(parts, part, ',');) {
            const bool decimals =
                part.size() == 5 && (part[0] == '0' || part[0] == '1') && part[1] == '.';
            count += isNumber(part) && (!threeDecimals || decimals) ? 1 : 100;
        }
        return count == 3;
    };
    const std::string miss = "inspect: none\n";
    if (!output.starts_with(miss) || !output.ends_with("\n")) {
        return false;
    }
    std::istringstream words(output.substr(miss.size()));
    const std::vector<std::string> shape = {
        "inspect:", "object",   "0",        "triangle", "#",       "point",
        "#",        "#",        "#",        "normal",   "#",       "#",
        "#",        "phong",    "light0",   "ambient",  "#,#,#",   "diffuse",
        "#,#,#",    "specular", "#,#,#",    "light1",   "ambient", "#,#,#",
        "diffuse",  "#,#,#",    "specular", "#,#,#",    "total",   "#.###,#.###,#.###"};
    for (const std::string& expected : shape) {
        std::string word;
        if (!(words >> word)) {
            return false;
        }
        const bool fits = expected == "#"                   ? isNumber(word)
                          : expected == "#,#,#"             ? isTriple(word, false)
                          : expected == "#.###,#.###,#.###" ? isTriple(word, true)
                                                            : word == expected;
        if (!fits) {
            return false;
        }
    }
    std::string extra;
    return !(words >> extra);
}

// Inspect a pixel: `inspect:X,Y` prints the seed's equation there, and the PNG shows the box
// beside the pixel until Escape.
TEST_F(Cli, InspectPrintsTheEquationAndTheRenderShowsTheBox) {
    const std::string state = "render --size 640x480 --keys ";
    const Result run =
        igstudio(state + "\"5 F8 inspect:2,2 inspect:320,240\" -o " + file("inspected.png"));
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_TRUE(isInspectionOutput(run.output)) << run.output;

    const QImage plain = render("5 F8", "plain.png");
    const QImage inspected(QString::fromStdString(file("inspected.png")));
    const Result hiding =
        igstudio(state + "\"5 F8 inspect:320,240 Escape\" -o " + file("hidden.png"));
    EXPECT_EQ(hiding.status, 0) << hiding.output;
    const QImage hidden(QString::fromStdString(file("hidden.png")));
    ASSERT_EQ(inspected.size(), plain.size());
    // The box starts 12 pixels right of and below the pixel, which keeps its colour.
    EXPECT_EQ(inspected.pixel(320, 240), plain.pixel(320, 240));
    int changed = 0;
    for (int y = 254; y < 284; ++y) {
        for (int x = 334; x < 394; ++x) {
            changed += inspected.pixel(x, y) != plain.pixel(x, y) ? 1 : 0;
        }
    }
    EXPECT_GT(changed, 30 * 60 / 2);
    EXPECT_EQ(igstudio::test::differingPixels(plain, hidden), 0);
}

TEST_F(Cli, RenderWithAMissingTextureExitsOneNamingTheFile) {
    const Result run = igstudio("render --texture /nonexistent/picture.png --keys \"8 F5\" -o " +
                                file("missing.png"));
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(run.output.rfind("igstudio: ", 0), 0U) << run.output;
    EXPECT_NE(run.output.find("/nonexistent/picture.png"), std::string::npos) << run.output;
    EXPECT_FALSE(QFile::exists(QString::fromStdString(file("missing.png"))));
}

TEST_F(Cli, RenderWithATextureShowsItOnTheChessBoard) {
    QImage red(16, 16, QImage::Format_RGB32);
    red.fill(QColor(255, 0, 0));
    ASSERT_TRUE(red.save(QString::fromStdString(file("red.png"))));
    const Result run = igstudio("render --no-axes --size 200x150 --texture " + file("red.png") +
                                " --keys \"8 F5\" -o " + file("board.png"));
    ASSERT_EQ(run.status, 0) << run.output;
    const QImage board(QString::fromStdString(file("board.png")));
    EXPECT_EQ(board.pixel(100, 75), qRgb(255, 0, 0));
}

// Course textures circulate as WEBP or PNG files named .jpeg: images are read by content.
TEST_F(Cli, ATextureIsReadByItsContentWhateverItsSuffix) {
    QImage red(16, 16, QImage::Format_RGB32);
    red.fill(QColor(255, 0, 0));
    for (const char* format : {"WEBP", "PNG"}) {
        SCOPED_TRACE(format);
        const std::string texture = file((std::string("texture-") + format + ".jpeg").c_str());
        ASSERT_TRUE(red.save(QString::fromStdString(texture), format, 100));
        const Result run = igstudio("render --no-axes --size 200x150 --texture " + texture +
                                    " --keys \"8 F5\" -o " + file("board.png"));
        ASSERT_EQ(run.status, 0) << run.output;
        const QImage board(QString::fromStdString(file("board.png")));
        const QRgb centre = board.pixel(100, 75);
        EXPECT_GE(qRed(centre), 250);
        EXPECT_LE(qGreen(centre), 5);
        EXPECT_LE(qBlue(centre), 5);
    }
}

}  // namespace
