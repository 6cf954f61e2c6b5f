#pragma once

#include <optional>
#include <string>

#include "render/image.hpp"

namespace igstudio {

// How `record` writes its frames, chosen by the output name.
enum class VideoFormat { Mp4, Webm, Gif, PngSequence };

// The format of an output name: a `%d`-style pattern (`frames-%04d.png`) is a PNG sequence,
// otherwise the suffix decides. Empty for anything else.
[[nodiscard]] std::optional<VideoFormat> videoFormatOf(const std::string& output);

// The name of frame `index` of a PNG sequence pattern (one %d, %Nd or %0Nd).
[[nodiscard]] std::string sequenceFrameName(const std::string& pattern, int index);

// Writes frames of one size as a video through the ffmpeg program (raw RGBA on a pipe, no
// temporary images) or as PNG files. A video goes to a temporary file beside the output and
// is renamed over it only once ffmpeg has finished it, so a failed recording leaves an
// existing file as it was. Errors throw LoadError naming the output and the reason.
// An MP4 of an odd width or height gets one more column or row repeating the last (H.264 in
// yuv420p has even sides). A GIF over 50 frames a second is written at 50 (its delays are
// hundredths, and players show 10 ms as 100 ms); `frames`, the count to come when known,
// makes a GIF's length the nearest hundredth to frames / fps.
class VideoEncoder {
  public:
    VideoEncoder(std::string output, int width, int height, double fps,
                 std::optional<int> frames = std::nullopt);
    ~VideoEncoder();  // without finish(): stops ffmpeg and removes the unfinished file
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    void addFrame(const RgbaImage& frame);
    // Closes the video and puts it in place.
    void finish();

    [[nodiscard]] int framesWritten() const { return frames_; }
    [[nodiscard]] VideoFormat format() const { return format_; }

  private:
    void startFfmpeg();
    void abandon();
    // `frame`, or a copy with the sides the format needs.
    const RgbaImage& padded(const RgbaImage& frame);

    std::string output_;
    std::string partial_;
    std::string log_;
    VideoFormat format_;
    int width_;
    int height_;
    double fps_;
    std::optional<int> expected_;
    RgbaImage padded_;
    int frames_ = 0;
    int pipe_ = -1;
    int pid_ = -1;
};

}  // namespace igstudio
