#include "app/io/video_encoder.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "app/io/image_io.hpp"
#include "core/load_error.hpp"

extern char** environ;  // NOLINT: POSIX gives the environment only this way

namespace igstudio {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
    if (text.size() < suffix.size()) {
        return false;
    }
    for (std::size_t i = 0; i < suffix.size(); ++i) {
        const char c = text[text.size() - suffix.size() + i];
        if (std::tolower(static_cast<unsigned char>(c)) != suffix[i]) {
            return false;
        }
    }
    return true;
}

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

std::string lastLines(const std::string& file) {
    std::ifstream in(file);
    std::string line;
    std::string last;
    while (std::getline(in, line)) {
        if (!line.empty()) {
            last = line;
        }
    }
    return last.empty() ? std::string("ffmpeg gave no reason") : last;
}

// SIGPIPE would kill the process when ffmpeg exits early; the failed write says so instead.
class IgnoredSigpipe {
  public:
    IgnoredSigpipe() {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        sigemptyset(&ignore.sa_mask);
        sigaction(SIGPIPE, &ignore, &previous_);
    }
    ~IgnoredSigpipe() { sigaction(SIGPIPE, &previous_, nullptr); }
    IgnoredSigpipe(const IgnoredSigpipe&) = delete;
    IgnoredSigpipe& operator=(const IgnoredSigpipe&) = delete;

  private:
    struct sigaction previous_ {};
};

// GIF delays are whole hundredths of a second, and browsers play a 10 ms delay as 100 ms:
// faster recordings are written at 50 frames a second, 20 ms each.
constexpr double kFastestGifRate = 50.0;

// The delay after the last of `frames` GIF frames at `fps`, in hundredths: ffmpeg rounds the
// time of every other frame to the nearest hundredth, and this makes the total the same
// rounding of frames / fps (ffmpeg's own, the last frame's duration rounded, was 10 ms off).
int finalGifDelay(int frames, double fps) {
    if (fps > kFastestGifRate) {
        return static_cast<int>(100.0 / kFastestGifRate);
    }
    const auto at = [fps](int frame) { return std::lround(frame * 100.0 / fps); };
    return static_cast<int>(std::max(1L, at(frames) - at(frames - 1)));
}

std::vector<std::string> encoderArguments(VideoFormat format, double fps, int frames) {
    switch (format) {
        case VideoFormat::Mp4:
            // yuv420p plays everywhere; its sides are even (addFrame pads odd ones).
            return {"-c:v",     "libx264", "-preset",   "medium",     "-crf", "18",
                    "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f",   "mp4"};
        case VideoFormat::Webm:
            return {"-c:v",      "libvpx-vp9", "-b:v",      "0",   "-crf",    "32",
                    "-deadline", "good",       "-cpu-used", "4",   "-row-mt", "1",
                    "-pix_fmt",  "yuv420p",    "-f",        "webm"};
        case VideoFormat::Gif: {
            // One palette made from the whole clip, then used for every frame; loops forever.
            const std::string resample =
                fps > kFastestGifRate
                    ? "fps=" + std::to_string(static_cast<int>(kFastestGifRate)) + ","
                    : std::string();
            const std::string graph =
                "[0:v]" + resample +
                "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse";
            return {"-filter_complex",
                    graph,
                    "-loop",
                    "0",
                    "-final_delay",
                    std::to_string(finalGifDelay(frames, fps)),
                    "-f",
                    "gif"};
        }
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
    if (output.find('%') != std::string::npos) {
        if (findConversion(output) && endsWith(output, ".png")) {
            return VideoFormat::PngSequence;
        }
        return std::nullopt;
    }
    if (endsWith(output, ".mp4")) {
        return VideoFormat::Mp4;
    }
    if (endsWith(output, ".webm")) {
        return VideoFormat::Webm;
    }
    if (endsWith(output, ".gif")) {
        return VideoFormat::Gif;
    }
    return std::nullopt;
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
                           std::optional<int> frames)
    : output_(std::move(output)), width_(width), height_(height), fps_(fps), expected_(frames) {
    const std::optional<VideoFormat> format = videoFormatOf(output_);
    if (!format) {
        throw LoadError(output_ +
                        ": cannot write: the name must end in .mp4, .webm or .gif, or be a PNG "
                        "sequence pattern such as frames-%04d.png");
    }
    format_ = *format;
    if (format_ != VideoFormat::PngSequence) {
        startFfmpeg();
    }
}

VideoEncoder::~VideoEncoder() {
    abandon();
}

void VideoEncoder::startFfmpeg() {
    const std::filesystem::path target(output_);
    // Hidden, beside the output (so the rename stays on one filesystem).
    std::string partialName(".");
    partialName += target.filename().string();
    partialName += ".partial-";
    partialName += std::to_string(getpid());
    partial_ = (target.parent_path() / partialName).string();
    char logName[] = "/tmp/igstudio-ffmpeg-XXXXXX";
    const int logFile = mkstemp(logName);
    if (logFile < 0) {
        throw LoadError(output_ + ": cannot write: no temporary file for ffmpeg's messages: " +
                        std::strerror(errno));
    }
    log_ = logName;
    int ends[2] = {-1, -1};
    if (pipe2(ends, O_CLOEXEC) != 0) {
        close(logFile);
        throw LoadError(output_ + ": cannot write: " + std::strerror(errno));
    }
    const std::string size = std::to_string(evenSide(format_, width_)) + "x" +
                             std::to_string(evenSide(format_, height_));
    std::ostringstream rate;
    rate << fps_;
    std::vector<std::string> words = {"ffmpeg",     "-nostdin", "-hide_banner", "-loglevel",
                                      "error",      "-y",       "-f",           "rawvideo",
                                      "-pix_fmt",   "rgba",     "-s",           size,
                                      "-framerate", rate.str(), "-i",           "-"};
    for (std::string& word : encoderArguments(format_, fps_, expected_.value_or(1))) {
        words.push_back(std::move(word));
    }
    words.push_back(partial_);
    std::vector<char*> argv;
    for (std::string& word : words) {
        argv.push_back(word.data());
    }
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, ends[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, logFile, STDERR_FILENO);
    pid_t pid = -1;
    const int spawned = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(ends[0]);
    close(logFile);
    if (spawned != 0) {
        close(ends[1]);
        std::remove(log_.c_str());
        log_.clear();
        throw LoadError(output_ + ": cannot write: recording a video needs the ffmpeg program " +
                        "(Debian package ffmpeg), and it " +
                        (spawned == ENOENT
                             ? std::string("is not on the PATH")
                             : "could not be started: " + std::string(std::strerror(spawned))));
    }
    pid_ = pid;
    pipe_ = ends[1];
}

void VideoEncoder::addFrame(const RgbaImage& frame) {
    if (frame.width != width_ || frame.height != height_) {
        throw LoadError(output_ + ": cannot write: frame " + std::to_string(frames_) + " is " +
                        std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                        ", the recording " + std::to_string(width_) + "x" +
                        std::to_string(height_));
    }
    if (format_ == VideoFormat::PngSequence) {
        saveImage(frame, sequenceFrameName(output_, frames_));
        ++frames_;
        return;
    }
    const IgnoredSigpipe quiet;
    const RgbaImage& sent = padded(frame);
    const auto* bytes = sent.pixels.data();
    std::size_t left = sent.pixels.size();
    while (left > 0) {
        const ssize_t written = write(pipe_, bytes, left);
        if (written < 0 && errno == EINTR) {
            continue;
        }
        if (written <= 0) {
            const std::string reason = std::strerror(errno);
            close(pipe_);
            pipe_ = -1;
            int status = 0;
            waitpid(pid_, &status, 0);
            pid_ = -1;
            throw LoadError(output_ + ": cannot write: ffmpeg stopped at frame " +
                            std::to_string(frames_) + " (" + reason + "): " + lastLines(log_));
        }
        bytes += written;
        left -= static_cast<std::size_t>(written);
    }
    ++frames_;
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
    if (format_ == VideoFormat::PngSequence || pid_ < 0) {
        return;
    }
    close(pipe_);
    pipe_ = -1;
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw LoadError(output_ + ": cannot write: ffmpeg failed: " + lastLines(log_));
    }
    std::error_code error;
    std::filesystem::rename(partial_, output_, error);
    if (error) {
        throw LoadError(output_ + ": cannot write: " + error.message());
    }
    partial_.clear();
}

void VideoEncoder::abandon() {
    if (pipe_ >= 0) {
        close(pipe_);
        pipe_ = -1;
    }
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        int status = 0;
        waitpid(pid_, &status, 0);
        pid_ = -1;
    }
    if (!partial_.empty()) {
        std::remove(partial_.c_str());
        partial_.clear();
    }
    if (!log_.empty()) {
        std::remove(log_.c_str());
        log_.clear();
    }
}

}  // namespace igstudio
