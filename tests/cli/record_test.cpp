// `igstudio record`, backgrounds and f3d's spellings, checked on the files they write: frame
// counts and sizes from ffprobe, pixels from the frames.
#include <QImage>
#include <QImageReader>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../common/differing_pixels.hpp"
#include "cli_fixture.hpp"
#include "core/formats/output_formats.hpp"

namespace igstudio::cli {
namespace {

// What a shell command prints on stdout (ffprobe and ffmpeg here).
std::string commandOutput(const std::string& command) {
    std::string output;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return output;
    }
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
        output += buffer.data();
    }
    pclose(pipe);
    return output;
}

struct VideoFacts {
    int frames = 0;
    int width = 0;
    int height = 0;
    std::string codec;
    std::string pixelFormat;
};

VideoFacts probe(const std::string& file) {
    std::istringstream line(
        commandOutput("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                      "stream=codec_name,width,height,pix_fmt,nb_read_frames -of "
                      "default=noprint_wrappers=1 '" +
                      file + "'"));
    VideoFacts facts;
    std::string entry;
    while (std::getline(line, entry)) {
        const std::size_t equals = entry.find('=');
        const std::string key = entry.substr(0, equals);
        const std::string value = entry.substr(equals + 1);
        if (key == "codec_name") {
            facts.codec = value;
        } else if (key == "width") {
            facts.width = std::stoi(value);
        } else if (key == "height") {
            facts.height = std::stoi(value);
        } else if (key == "pix_fmt") {
            facts.pixelFormat = value;
        } else if (key == "nb_read_frames") {
            facts.frames = std::stoi(value);
        }
    }
    return facts;
}

// The container's length of a video, in seconds, as ffprobe reads it.
double probedSeconds(const std::string& file) {
    const std::string text = commandOutput(
        "ffprobe -v error -show_entries format=duration -of default=noprint_wrappers=1:nokey=1 '" +
        file + "'");
    return text.empty() ? -1.0 : std::stod(text);
}

struct GifFacts {
    int frames = 0;
    int milliseconds = 0;  // the delays added up
    int shortest = 1000;   // the shortest delay
};

GifFacts readGif(const std::string& file) {
    QImageReader reader(QString::fromStdString(file));
    GifFacts facts;
    while (reader.canRead() && facts.frames < 1000) {
        if (reader.read().isNull()) {
            break;
        }
        ++facts.frames;
        facts.milliseconds += reader.nextImageDelay();
        facts.shortest = std::min(facts.shortest, reader.nextImageDelay());
    }
    return facts;
}

// Frame `index` of a video, decoded to a PNG.
QImage videoFrame(const std::string& video, int index, const std::string& png) {
    commandOutput("ffmpeg -v error -y -i '" + video + "' -vf 'select=eq(n\\," +
                  std::to_string(index) + ")' -frames:v 1 '" + png + "'");
    return QImage(QString::fromStdString(png));
}

// Frame `index` of a PNG sequence named by a %04d pattern.
std::string sequenceName(const std::string& pattern, int index) {
    char number[16];
    std::snprintf(number, sizeof(number), "%04d", index);
    std::string name = pattern;
    name.replace(name.find("%04d"), 4, number);
    return name;
}

class Record : public CliTest {
  protected:
    [[nodiscard]] ProcessResult record(const std::vector<std::string>& args) const {
        std::vector<std::string> all = {"record", "--size", "160x120"};
        all.insert(all.end(), args.begin(), args.end());
        return igstudio(all);
    }
    [[nodiscard]] bool leftoverPartials() const {
        for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
            // The one writer's unfinished files are hidden: ".NAME.XXXXXX".
            if (entry.path().filename().string().starts_with(".")) {
                return true;
            }
        }
        return false;
    }
};

TEST_F(Record, EachVideoFormatHasItsFramesSizeAndChangingContent) {
    struct Case {
        const char* name;
        const char* codec;
    };
    for (const Case& c :
         {Case{"crane.mp4", "h264"}, Case{"crane.webm", "vp9"}, Case{"crane.gif", "gif"}}) {
        SCOPED_TRACE(c.name);
        const std::string out = path(c.name);
        const ProcessResult run =
            record({"--keys", "7 a F4", "--seconds", "1", "--fps", "6", "--turntable", "-o", out});
        ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
        const VideoFacts facts = probe(out);
        EXPECT_EQ(facts.codec, c.codec);
        EXPECT_EQ(facts.frames, 6);
        EXPECT_EQ(facts.width, 160);
        EXPECT_EQ(facts.height, 120);
        if (std::string(c.codec) != "gif") {
            EXPECT_EQ(facts.pixelFormat, "yuv420p");  // what every player plays
        }
        const QImage first = videoFrame(out, 0, path("first.png"));
        const QImage last = videoFrame(out, 5, path("last.png"));
        ASSERT_FALSE(first.isNull());
        ASSERT_FALSE(last.isNull());
        EXPECT_GT(test::differingPixels(first, last, 24), 100);
        EXPECT_FALSE(leftoverPartials());
    }
}

// H.264 in yuv420p has even sides: the extra column and row repeat the last ones, the
// background here, not black.
TEST_F(Record, OddSizesMakeAPlayableMp4PaddedWithItsOwnEdge) {
    const std::string out = path("odd.mp4");
    const ProcessResult run =
        igstudio({"record", "--size", "161x121", "--seconds", "0.2", "--fps", "10", "-o", out});
    ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
    const VideoFacts facts = probe(out);
    EXPECT_EQ(facts.frames, 2);
    EXPECT_EQ(facts.width, 162);
    EXPECT_EQ(facts.height, 122);
    const QImage frame = videoFrame(out, 0, path("odd-frame.png"));
    ASSERT_EQ(frame.size(), QSize(162, 122));
    const auto near = [](QRgb a, QRgb b) {
        return std::abs(qRed(a) - qRed(b)) <= 6 && std::abs(qGreen(a) - qGreen(b)) <= 6 &&
               std::abs(qBlue(a) - qBlue(b)) <= 6;
    };
    for (const int y : {0, 60, 120}) {
        EXPECT_TRUE(near(frame.pixel(161, y), frame.pixel(160, y))) << y;
        EXPECT_GT(qGray(frame.pixel(161, y)), 200) << y;  // the light grey background
    }
    for (const int x : {0, 80, 160}) {
        EXPECT_TRUE(near(frame.pixel(x, 121), frame.pixel(x, 120))) << x;
        EXPECT_GT(qGray(frame.pixel(x, 121)), 200) << x;
    }
}

// GIF delays are hundredths of a second and players show 10 ms as 100 ms: every rate gives
// delays of 20 ms or more that add up to the recording's length, frames over 50 a second
// resampled to 50.
TEST_F(Record, GifsLastTheirSecondsAtEveryFrameRate) {
    for (const int fps : {240, 100, 60, 50, 30, 25, 7}) {
        SCOPED_TRACE(fps);
        const std::string out = path("rate.gif");
        const ProcessResult run =
            igstudio({"record", "--size", "48x36", "--keys", "7 a", "--seconds", "1", "--fps",
                      std::to_string(fps), "-o", out});
        ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
        QImageReader reader(QString::fromStdString(out));
        int frames = 0;
        int total = 0;
        int shortest = 1000;
        while (reader.canRead() && frames < 1000) {
            if (reader.read().isNull()) {
                break;
            }
            ++frames;
            total += reader.nextImageDelay();
            shortest = std::min(shortest, reader.nextImageDelay());
        }
        EXPECT_EQ(frames, std::min(fps, 50));
        EXPECT_EQ(total, 1000);
        EXPECT_GE(shortest, 20);
    }
}

// round(S x F) frames, at least one, lasting S: every format record writes (the output
// table's), over a grid of rates and lengths whose products fall below, on and above halves.
TEST_F(Record, EveryFormatHasRoundedFramesAndLastsItsSeconds) {
    struct Grid {
        double fps;
        double seconds;
        int frames;  // round(S x F), at least 1, worked out by hand
    };
    const std::vector<Grid> grid = {{0.5, 0.5, 1}, {0.5, 1, 1},   {0.5, 2.3, 1}, {2.5, 0.5, 1},
                                    {2.5, 1, 3},   {2.5, 2.3, 6}, {3, 0.5, 2},   {3, 1, 3},
                                    {3, 2.3, 7},   {25, 0.5, 13}, {25, 1, 25},   {25, 2.3, 58},
                                    {60, 0.5, 30}, {60, 1, 60},   {60, 2.3, 138}};
    int formats = 0;
    for (const OutputFormat& format : kOutputFormats) {
        if (format.command != OutputCommand::Record) {
            continue;
        }
        ++formats;
        for (const Grid& g : grid) {
            std::ostringstream name;
            name << "clip-" << g.fps << "-" << g.seconds;
            const bool sequence = format.writer == OutputWriter::PngSequence;
            const std::string out =
                path(name.str() + (sequence ? "-%04d" : "") + std::string(format.suffix));
            SCOPED_TRACE(out);
            std::ostringstream fps;
            std::ostringstream seconds;
            fps << g.fps;
            seconds << g.seconds;
            const ProcessResult run = igstudio({"record", "--size", "32x24", "--fps", fps.str(),
                                                "--seconds", seconds.str(), "-o", out});
            ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
            switch (format.writer) {
                case OutputWriter::Mp4:
                case OutputWriter::Webm:
                    EXPECT_EQ(probe(out).frames, g.frames);
                    EXPECT_NEAR(probedSeconds(out), g.seconds, 0.0015);  // WebM holds ms
                    break;
                case OutputWriter::Gif: {
                    // Above 50 a second a GIF plays at 50: one frame each 20 ms step.
                    const GifFacts gif = readGif(out);
                    EXPECT_EQ(gif.frames, g.fps > 50 ? std::lround(g.seconds * 50) : g.frames);
                    EXPECT_EQ(gif.milliseconds, std::lround(g.seconds * 100) * 10);
                    EXPECT_GE(gif.shortest, 20);
                    break;
                }
                case OutputWriter::PngSequence:
                    // A sequence has no delays: its frames are frame k at k / F.
                    EXPECT_TRUE(std::filesystem::exists(sequenceName(out, g.frames - 1)));
                    EXPECT_FALSE(std::filesystem::exists(sequenceName(out, g.frames)));
                    break;
                default:
                    ADD_FAILURE() << "record writes a format this test does not know";
            }
        }
    }
    EXPECT_EQ(formats, 4);
}

// A GIF's last frame that would be left under 20 ms (50 a second over 0.51 s: 26 frames, the
// last 10 ms) is left out, the one before lasting its time: 25 frames of 20 ms, the last 30.
TEST_F(Record, AGifLeavesOutALastFramePlayersWouldHoldTooLong) {
    for (const char* fps : {"50", "100"}) {
        SCOPED_TRACE(fps);
        const std::string out = path("short-last.gif");
        const ProcessResult run =
            igstudio({"record", "--size", "32x24", "--fps", fps, "--seconds", "0.51", "-o", out});
        ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
        const GifFacts gif = readGif(out);
        EXPECT_EQ(gif.frames, 25);
        EXPECT_EQ(gif.milliseconds, 510);
        EXPECT_EQ(gif.shortest, 20);
    }
}

// Frame k of a recording is the state `render --keys "... wait:k/F"` draws.
TEST_F(Record, PngSequenceFrameKIsTheRenderAfterWaitingKOverF) {
    const std::string pattern = path("frame-%03d.png");
    const ProcessResult run =
        record({"--keys", "7 a F4", "--seconds", "1", "--fps", "4", "-o", pattern});
    ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
    for (int k = 0; k < 4; ++k) {
        SCOPED_TRACE(k);
        char name[32];
        std::snprintf(name, sizeof(name), "frame-%03d.png", k);
        const QImage frame(QString::fromStdString(path(name)));
        ASSERT_FALSE(frame.isNull());
        const std::string keys = k == 0 ? "7 a F4" : "7 a F4 wait:" + std::to_string(k * 0.25);
        const ProcessResult still =
            igstudio({"render", "--size", "160x120", "--keys", keys, "-o", path("still.png")});
        ASSERT_TRUE(still.exited && still.exitCode == 0) << still.err;
        const QImage expected(QString::fromStdString(path("still.png")));
        EXPECT_EQ(test::differingPixels(frame, expected, 2), 0);
    }
    EXPECT_FALSE(std::filesystem::exists(path("frame-004.png")));
    const QImage first(QString::fromStdString(path("frame-000.png")));
    const QImage last(QString::fromStdString(path("frame-003.png")));
    EXPECT_GT(test::differingPixels(first, last, 24), 20);  // the crane moved
}

TEST_F(Record, TurntableTurnsAStillScene) {
    const std::string pattern = path("turn-%d.png");
    const ProcessResult run =
        record({"--keys", "2 F4", "--seconds", "1", "--fps", "4", "--turntable", "-o", pattern});
    ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
    const QImage start(QString::fromStdString(path("turn-0.png")));
    const QImage half(QString::fromStdString(path("turn-2.png")));
    ASSERT_FALSE(start.isNull());
    ASSERT_FALSE(half.isNull());
    EXPECT_GT(test::differingPixels(start, half, 24), 50);
    // Without --turntable the same still scene gives the same frames: the turn made them differ.
    const ProcessResult still =
        record({"--keys", "2 F4", "--seconds", "1", "--fps", "4", "-o", path("still-%d.png")});
    ASSERT_TRUE(still.exited && still.exitCode == 0) << still.err;
    const QImage stillStart(QString::fromStdString(path("still-0.png")));
    const QImage stillHalf(QString::fromStdString(path("still-2.png")));
    EXPECT_EQ(test::differingPixels(stillStart, stillHalf), 0);
    EXPECT_EQ(test::differingPixels(stillStart, start), 0);
}

TEST_F(Record, AMissingFfmpegIsAClearErrorAndLeavesTheOldFile) {
    const std::string out = write("old.mp4", "an older recording");
    const ProcessResult run =
        runProcess("/usr/bin/env", {"PATH=/nonexistent-igstudio-path", IGSTUDIO_BINARY, "record",
                                    "--size", "64x48", "--seconds", "0.2", "-o", out});
    EXPECT_TRUE(failedWith(run, 1, {out, "ffmpeg", "Debian package ffmpeg"}));
    std::ifstream in(out);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "an older recording");
    EXPECT_FALSE(leftoverPartials());
}

TEST_F(Record, UnusableOutputsAreUsageErrors) {
    EXPECT_TRUE(failedWith(record({"-o", path("clip.avi")}), 2, {"clip.avi", ".mp4"}));
    EXPECT_TRUE(
        failedWith(record({"--no-background", "-o", path("clip.mp4")}), 2, {"--no-background"}));
    EXPECT_TRUE(failedWith(record({"--fps", "0", "-o", path("clip.gif")}), 2, {"--fps"}));
    EXPECT_TRUE(failedWith(record({"--seconds", "x", "-o", path("clip.gif")}), 2, {"--seconds"}));
    EXPECT_TRUE(failedWith(record({"--seconds"}), 2, {"--seconds"}));
    EXPECT_TRUE(failedWith(record({"-o", path("a-%d-%d.png")}), 2, {"a-%d-%d.png"}));
}

TEST_F(Record, ATransparentBackgroundHasAlphaZeroAndUndarkenedColours) {
    const ProcessResult clear =
        igstudio({"render", "--size", "160x120", "--no-axes", "--no-background", "--keys", "5 F4",
                  "-o", path("clear.png")});
    ASSERT_TRUE(clear.exited && clear.exitCode == 0) << clear.err;
    const ProcessResult opaque = igstudio(
        {"render", "--size", "160x120", "--no-axes", "--keys", "5 F4", "-o", path("opaque.png")});
    ASSERT_TRUE(opaque.exited && opaque.exitCode == 0) << opaque.err;
    const QImage image(QString::fromStdString(path("clear.png")));
    const QImage reference(QString::fromStdString(path("opaque.png")));
    ASSERT_TRUE(image.hasAlphaChannel());
    EXPECT_EQ(qAlpha(image.pixel(0, 0)), 0);
    EXPECT_EQ(qAlpha(image.pixel(80, 60)), 255);
    int background = 0;
    int darkened = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QRgb pixel = image.pixel(x, y);
            const QRgb seen = reference.pixel(x, y);
            const int alpha = qAlpha(pixel);
            background += alpha == 0 ? 1 : 0;
            // Where the sphere covers the pixel wholly, the colour is the opaque render's.
            if (alpha == 255 && std::abs(qGray(pixel) - qGray(seen)) > 2) {
                ++darkened;
            }
        }
    }
    EXPECT_GT(background, 160 * 120 / 4);
    EXPECT_EQ(darkened, 0);
}

TEST_F(Record, BackgroundColourInBothSpellings) {
    for (const char* colour : {"#336699", "0.2,0.4,0.6"}) {
        SCOPED_TRACE(colour);
        const ProcessResult run = igstudio({"render", "--resolution", "90,70", "--background-color",
                                            colour, "--output", path("bg.png")});
        ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
        const QImage image(QString::fromStdString(path("bg.png")));
        EXPECT_EQ(image.width(), 90);
        EXPECT_EQ(image.height(), 70);
        EXPECT_EQ(image.pixel(0, 0), qRgb(0x33, 0x66, 0x99));
    }
    EXPECT_TRUE(
        failedWith(igstudio({"render", "--background-color", "#12345", "-o", path("bad.png")}), 2,
                   {"--background-color", "#12345"}));
    EXPECT_TRUE(failedWith(igstudio({"render", "--resolution", "800x600", "-o", path("bad.png")}),
                           2, {"--resolution", "800x600"}));
}

}  // namespace
}  // namespace igstudio::cli
