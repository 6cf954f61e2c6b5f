#include "app/commands/record_command.hpp"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "app/commands/command_failure.hpp"
#include "app/commands/headless_view.hpp"
#include "app/commands/interruption.hpp"
#include "app/commands/state_options.hpp"
#include "app/commands/usage_error.hpp"
#include "app/io/video_encoder.hpp"

namespace igstudio {

namespace {

constexpr const char* kRecordUsage =
    "usage: igstudio record [STATE] -o OUT [--seconds S] [--fps F] [--turntable]\n"
    "Draws the state's animation off-screen (no window, no X server), the clock advancing 1/F\n"
    "a frame, into OUT.mp4 (H.264), OUT.webm (VP9), OUT.gif (looping) or a PNG sequence\n"
    "(OUT holds %d or %0Nd, e.g. frames-%04d.png; frame 0 is the state itself). Videos are\n"
    "encoded by the ffmpeg program. An MP4 of an odd width or height gets one more column or\n"
    "row repeating the last (H.264 needs even sides): --size 321x241 gives 322x242.\n"
    "The recording has round(S x F) frames (at least 1) and lasts S seconds: a GIF's last\n"
    "delay is cut or stretched to fit (to the hundredth), a video plays at frames / S a\n"
    "second. A GIF plays at most 50 frames a second (its delays are hundredths, and players\n"
    "show 10 ms as 100 ms): above that it is written at 50, lasting S all the same.\n"
    "  --seconds S         length (default 4)\n"
    "  --fps F             frames a second (default 25)\n"
    "  --turntable         the camera turns 360 degrees about the up axis over the recording\n";

constexpr int kMaxFrames = 100000;

struct RecordOptions {
    double seconds = 4.0;
    double fps = 25.0;
    bool turntable = false;
};

double parsePositive(const std::string& text, const std::string& option, double limit) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !(value > 0.0) ||
        value > limit) {
        throw UsageError(option + " takes a number above 0 and at most " +
                         std::to_string(static_cast<int>(limit)) + ", not '" + text + "'");
    }
    return value;
}

// Takes record's own options out of `args`, leaving the STATE options.
RecordOptions takeRecordOptions(std::vector<std::string>& args) {
    RecordOptions record;
    std::vector<std::string> rest;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const auto value = [&]() -> const std::string& { return optionValue(args, i); };
        if (arg == "--seconds") {
            record.seconds = parsePositive(value(), "--seconds", 3600.0);
        } else if (arg == "--fps") {
            record.fps = parsePositive(value(), "--fps", 240.0);
        } else if (arg == "--turntable") {
            record.turntable = true;
        } else {
            rest.push_back(arg);
        }
    }
    args = std::move(rest);
    return record;
}

// One line rewritten in place, only for a person watching a terminal.
class Progress {
  public:
    explicit Progress(int total) : total_(total), shown_(isatty(STDERR_FILENO) == 1) {}
    ~Progress() {
        if (shown_) {
            std::fputs("\n", stderr);
        }
    }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void frameDone(int done) const {
        if (shown_) {
            std::fprintf(stderr, "\rigstudio: recording frame %d of %d", done, total_);
            std::fflush(stderr);
        }
    }

  private:
    int total_;
    bool shown_;
};

}  // namespace

int runRecordCommand(const std::vector<std::string>& args) {
    std::vector<std::string> stateArgs = args;
    RecordOptions record;
    StateOptions options;
    try {
        record = takeRecordOptions(stateArgs);
    } catch (const UsageError& error) {
        std::cerr << "igstudio: " << error.what() << "\n" << kRecordUsage;
        return 2;
    }
    if (const auto done = parseCommandOptions(stateArgs, false, false, kRecordUsage,
                                              "record needs -o OUT (.mp4, .webm, .gif or a PNG "
                                              "sequence such as frames-%04d.png)",
                                              options)) {
        return *done;
    }
    const std::optional<VideoFormat> format = videoFormatOf(*options.output);
    const double frameCount = std::round(record.seconds * record.fps);  // checked before an int
    std::string usageError;
    if (!format) {
        usageError =
            "record writes .mp4, .webm, .gif or a PNG sequence (a name holding %04d "
            "and ending in .png), not '" +
            *options.output + "'";
    } else if (options.transparentBackground && format != VideoFormat::PngSequence) {
        usageError = "--no-background needs a PNG sequence: videos have no transparency";
    } else if (frameCount > kMaxFrames) {
        usageError = "--seconds x --fps makes more than " + std::to_string(kMaxFrames) + " frames";
    }
    if (!usageError.empty()) {
        std::cerr << "igstudio: " << usageError << "\n" << kRecordUsage;
        return 2;
    }
    const InterruptionWatch interruption;
    const int status = exitStatusOf([&] {
        HeadlessView view(options);
        Viewer& viewer = view.viewer();
        const ClipLength length = clipLengthOf(record.seconds, record.fps);
        const int frames = length.frames;
        VideoEncoder encoder(*options.output, options.width, options.height, record.fps, length);
        const Progress progress(frames);
        const double firstYaw = viewer.camera().yaw();
        for (int k = 0; k < frames; ++k) {
            if (k > 0) {
                // Frame k is the state at k / F seconds, as `wait:` would leave it.
                viewer.advanceTime(k / record.fps - (k - 1) / record.fps);
                if (record.turntable) {
                    // Each frame's angle from the first, not summed steps: no rounding drift.
                    viewer.setCameraYaw(firstYaw + 360.0 * k / frames);
                }
            }
            view.draw(viewer.buildFrame());
            interruption.throwIfRequested();
            encoder.addFrame(view.read());
            progress.frameDone(k + 1);
        }
        interruption.throwIfRequested();
        encoder.finish();
        view.reportGlErrors();
        return 0;
    });
    // The encoder is gone, and with it ffmpeg and every unfinished file.
    interruption.endIfRequested();
    return status;
}

}  // namespace igstudio
