#include "app/io/video_encoder.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <system_error>
#include <vector>

#include "app/io/child_process.hpp"
#include "app/io/image_io.hpp"
#include "core/formats/output_formats.hpp"
#include "core/write_error.hpp"

namespace igstudio {

namespace {

// Where the single %d, %Nd or %0Nd of a pattern is: its start, length and width.
struct Conversion {
    std::size_t at = 0;
    std::size_t length = 0;
    int width = 0;
};

std::optional<Conversion> findConversion(const std::string& pattern) {
    std::optional<Conversion> found;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            continue;
        }
        std::size_t j = i + 1;
        int width = 0;
        while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100) {
            width = width * 10 + (pattern[j] - '0');
            ++j;
        }
        if (j >= pattern.size() || pattern[j] != 'd' || found) {
            return std::nullopt;  // another '%', or a second number: not a pattern we write
        }
        found = Conversion{i, j + 1 - i, width};
        i = j;
    }
    return found;
}

// What ffmpeg wrote to `log`, an unlinked temporary file.
std::string messagesIn(int log) {
    std::string text;
    char block[4096];
    for (off_t at = 0;;) {
        const ssize_t got = pread(log, block, sizeof(block), at);
        if (got <= 0) {
            return text;
        }
        text.append(block, static_cast<std::size_t>(got));
        at += got;
    }
}

// The last non-empty line ffmpeg wrote to `log`.
std::string lastLine(int log) {
    std::istringstream lines(messagesIn(log));
    std::string line;
    std::string last;
    while (std::getline(lines, line)) {
        if (!line.empty()) {
            last = line;
        }
    }
    return last.empty() ? std::string("ffmpeg gave no reason") : last;
}

// A file for ffmpeg's messages that is unlinked at once: nothing to remove afterwards, even
// when igstudio is killed.
int anonymousLogFile() {
    char name[] = "/tmp/igstudio-ffmpeg-XXXXXX";
    const int fd = mkostemp(name, O_CLOEXEC);
    if (fd >= 0) {
        unlink(name);
    }
    return fd;
}

// `value` in the fewest digits that read back as it (2.3, not 2.299999).
std::string shortestText(double value) {
    std::array<char, 32> text{};
    const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
    return std::string(text.data(), result.ptr);
}

// The rate ffmpeg is told the frames come at, a number or a ratio it reads.
std::string inputRate(VideoFormat format, double fps, const std::optional<ClipLength>& length,
                      const GifTiming& gif) {
    if (format == VideoFormat::Gif) {
        return shortestText(gif.rate());
    }
    if (length) {
        // MP4 and WebM hold one rate for the whole video: frames / seconds ends it at its
        // seconds, where frames at `fps` would end up to half a frame off.
        return std::to_string(length->frames) + "/" + shortestText(length->seconds);
    }
    return shortestText(fps);
}

std::vector<std::string> encoderArguments(VideoFormat format, const GifTiming& gif) {
    switch (format) {
        case VideoFormat::Mp4:
            // yuv420p plays everywhere; its sides are even (addFrame pads odd ones).
            return {"-c:v",     "libx264", "-preset",   "medium",     "-crf", "18",
                    "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f",   "mp4"};
        case VideoFormat::Webm:
            return {"-c:v",      "libvpx-vp9", "-b:v",      "0",   "-crf",    "32",
                    "-deadline", "good",       "-cpu-used", "4",   "-row-mt", "1",
                    "-pix_fmt",  "yuv420p",    "-f",        "webm"};
        case VideoFormat::Gif:
            // One palette made from the whole clip, then used for every frame; loops forever.
            return {"-filter_complex",
                    "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse",
                    "-loop",
                    "0",
                    "-final_delay",
                    std::to_string(gif.finalDelay()),
                    "-f",
                    "gif"};
        case VideoFormat::PngSequence:
            break;
    }
    return {};
}

// H.264 in yuv420p has even sides: one more column or row, a copy of the last (the
// background wherever nothing is drawn at the edge), rather than black.
int evenSide(VideoFormat format, int side) {
    return format == VideoFormat::Mp4 && side % 2 == 1 ? side + 1 : side;
}

}  // namespace

std::optional<VideoFormat> videoFormatOf(const std::string& output) {
    const std::optional<OutputFormat> format = outputFormatOf(output, OutputCommand::Record);
    if (!format) {
        return std::nullopt;
    }
    const bool pattern = output.find('%') != std::string::npos;
    if (format->writer == OutputWriter::PngSequence) {
        return pattern && findConversion(output) ? std::optional(VideoFormat::PngSequence)
                                                 : std::nullopt;
    }
    if (pattern) {
        return std::nullopt;
    }
    switch (format->writer) {
        case OutputWriter::Mp4:
            return VideoFormat::Mp4;
        case OutputWriter::Webm:
            return VideoFormat::Webm;
        case OutputWriter::Gif:
            return VideoFormat::Gif;
        default:
            return std::nullopt;
    }
}

std::string sequenceFrameName(const std::string& pattern, int index) {
    const std::optional<Conversion> conversion = findConversion(pattern);
    if (!conversion) {
        return pattern;
    }
    std::string number = std::to_string(index);
    if (number.size() < static_cast<std::size_t>(conversion->width)) {
        number.insert(0, static_cast<std::size_t>(conversion->width) - number.size(), '0');
    }
    return pattern.substr(0, conversion->at) + number +
           pattern.substr(conversion->at + conversion->length);
}

VideoEncoder::VideoEncoder(std::string output, int width, int height, double fps,
                           std::optional<ClipLength> length)
    : output_(std::move(output)),
      width_(width),
      height_(height),
      fps_(fps),
      length_(length),
      gif_(fps, length) {
    const std::optional<VideoFormat> format = videoFormatOf(output_);
    if (!format) {
        throw WriteError(output_ +
                         ": cannot write: the name must end in .mp4, .webm or .gif, or be a PNG "
                         "sequence pattern such as frames-%04d.png");
    }
    format_ = *format;
    if (format_ != VideoFormat::PngSequence) {
        startFfmpeg();
    }
}

VideoEncoder::~VideoEncoder() {
    if (log_ >= 0) {
        close(log_);
    }
}

void VideoEncoder::startFfmpeg() {
    // ffmpeg writes into the one writer's temporary file (beside the output, so the rename
    // stays on one filesystem), which replaces the output only once ffmpeg has finished it.
    file_ = std::make_unique<AtomicFileWriter>(output_);
    log_ = anonymousLogFile();
    if (log_ < 0) {
        throw WriteError(output_ + ": cannot write: no temporary file for ffmpeg's messages: " +
                         std::strerror(errno));
    }
    const std::string size = std::to_string(evenSide(format_, width_)) + "x" +
                             std::to_string(evenSide(format_, height_));
    std::vector<std::string> words = {"ffmpeg",       "-nostdin",
                                      "-hide_banner", "-loglevel",
                                      "error",        "-y",
                                      "-f",           "rawvideo",
                                      "-pix_fmt",     "rgba",
                                      "-s",           size,
                                      "-framerate",   inputRate(format_, fps_, length_, gif_),
                                      "-i",           "-"};
    for (std::string& word : encoderArguments(format_, gif_)) {
        words.push_back(std::move(word));
    }
    words.push_back(file_->writablePath().string());
    try {
        ffmpeg_ = std::make_unique<ChildProcess>(std::move(words), false, log_);
    } catch (const std::system_error& error) {
        throw WriteError(output_ + ": cannot write: recording a video needs the ffmpeg program " +
                         "(Debian package ffmpeg), and it " +
                         (error.code().value() == ENOENT
                              ? std::string("is not on the PATH")
                              : "could not be started: " + error.code().message()));
    }
}

void VideoEncoder::addFrame(const RgbaImage& frame) {
    if (frame.width != width_ || frame.height != height_) {
        throw WriteError(output_ + ": cannot write: frame " + std::to_string(frames_) + " is " +
                         std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                         ", the recording " + std::to_string(width_) + "x" +
                         std::to_string(height_));
    }
    if (format_ == VideoFormat::PngSequence) {
        // Every frame waits, complete, in its temporary file: the old frames are replaced
        // only when the whole sequence is there.
        auto file = std::make_unique<AtomicFileWriter>(sequenceFrameName(output_, frames_));
        file->write(encodeImage(frame, file->target().string()));
        file->complete();
        sequence_.push_back(std::move(file));
        ++frames_;
        return;
    }
    if (format_ == VideoFormat::Gif) {
        // A GIF shows each recorded frame as many times as GifTiming says: once, or not at
        // all when it is faster than a GIF plays.
        while (gif_.hasFrame(gifFramesSent_) && gif_.recordedFrameOf(gifFramesSent_) == frames_) {
            send(frame);
            ++gifFramesSent_;
        }
    } else {
        send(frame);
    }
    ++frames_;
}

void VideoEncoder::send(const RgbaImage& frame) {
    const RgbaImage& sent = padded(frame);
    if (!ffmpeg_->write(sent.pixels.data(), sent.pixels.size())) {
        const std::string reason = std::strerror(errno);
        static_cast<void>(ffmpeg_->wait());
        throw WriteError(output_ + ": cannot write: ffmpeg stopped at frame " +
                         std::to_string(frames_) + " (" + reason + "): " + lastLine(log_));
    }
}

const RgbaImage& VideoEncoder::padded(const RgbaImage& frame) {
    const int width = evenSide(format_, width_);
    const int height = evenSide(format_, height_);
    if (width == width_ && height == height_) {
        return frame;
    }
    padded_.width = width;
    padded_.height = height;
    padded_.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U);
    const std::size_t row = static_cast<std::size_t>(width_) * 4U;
    const std::size_t paddedRow = static_cast<std::size_t>(width) * 4U;
    for (int y = 0; y < height; ++y) {
        std::uint8_t* to = padded_.pixels.data() + static_cast<std::size_t>(y) * paddedRow;
        std::memcpy(to, frame.at(0, std::min(y, height_ - 1)), row);
        if (width > width_) {
            std::memcpy(to + row, to + row - 4, 4);
        }
    }
    return padded_;
}

void VideoEncoder::finish() {
    if (format_ == VideoFormat::PngSequence) {
        for (const auto& file : sequence_) {
            file->commit();
        }
        sequence_.clear();
        return;
    }
    const int status = ffmpeg_->wait();
    // ffmpeg runs at -loglevel error, so anything it says is an error; and it says some without
    // failing: a full disk or a size limit while it writes the trailer still exits 0.
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !messagesIn(log_).empty()) {
        throw WriteError(output_ + ": cannot write: ffmpeg failed: " + lastLine(log_));
    }
    file_->commit();
}

}  // namespace igstudio
