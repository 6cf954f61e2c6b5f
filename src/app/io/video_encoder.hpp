#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/io/child_process.hpp"
#include "app/io/clip_length.hpp"
#include "core/atomic_file.hpp"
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
// temporary images) or as PNG files, through the one writer (core/atomic_file.hpp): ffmpeg
// writes into its temporary file, which replaces the output only once ffmpeg has finished it;
// a PNG sequence replaces its old frames only once every frame is complete. So a failed or
// abandoned recording leaves existing files as they were and nothing else. Errors throw
// WriteError naming the output and the reason.
// An MP4 of an odd width or height gets one more column or row repeating the last (H.264 in
// yuv420p has even sides). `length`, when the recording's is known, makes every format last
// its seconds (see ClipLength and GifTiming); without it frames come at `fps` until finish().
class VideoEncoder {
  public:
    VideoEncoder(std::string output, int width, int height, double fps,
                 std::optional<ClipLength> length = std::nullopt);
    ~VideoEncoder();  // without finish(): stops ffmpeg and removes the unfinished files
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    void addFrame(const RgbaImage& frame);
    // Closes the video and puts it in place.
    void finish();

    [[nodiscard]] int framesWritten() const { return frames_; }
    [[nodiscard]] VideoFormat format() const { return format_; }

  private:
    void startFfmpeg();
    // `frame` to ffmpeg, padded to the sides the format needs.
    void send(const RgbaImage& frame);
    // `frame`, or a copy with the sides the format needs.
    const RgbaImage& padded(const RgbaImage& frame);

    std::string output_;
    VideoFormat format_;
    int width_;
    int height_;
    double fps_;
    std::optional<ClipLength> length_;
    GifTiming gif_;
    int gifFramesSent_ = 0;
    RgbaImage padded_;
    int frames_ = 0;
    std::unique_ptr<AtomicFileWriter> file_;  // the video; ffmpeg writes into it
    std::unique_ptr<ChildProcess> ffmpeg_;    // destroyed (stopped) before file_
    int log_ = -1;                            // ffmpeg's standard error, an unlinked file
    std::vector<std::unique_ptr<AtomicFileWriter>> sequence_;  // complete PNG frames
};

}  // namespace igstudio
