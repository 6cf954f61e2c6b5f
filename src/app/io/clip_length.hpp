#pragma once

#include <optional>

namespace igstudio {

// How long a recording is, and in how many frames. `record --seconds S --fps F` makes
// round(S x F) frames, at least one, frame k the state at k / F seconds; every format lasts S:
// a GIF's last delay is cut or stretched to fit, a video plays its frames at frames / S a
// second (MP4 and WebM hold one rate, so this is the nearest to F that ends at S).
struct ClipLength {
    int frames = 1;
    double seconds = 1.0;
};

[[nodiscard]] ClipLength clipLengthOf(double seconds, double fps);

// When each recorded frame is shown in a GIF. GIF delays are whole hundredths of a second, and
// players show 10 ms as 100 ms, so a GIF plays at most 50 frames a second: above that, GIF
// frame j shows the recorded frame nearest its time j / 50. ffmpeg gives frame j the delay
// round(100 (j + 1) / rate) - round(100 j / rate); the last one's is set here so that the
// delays add up to the clip's seconds to the hundredth. A last frame that would be left
// under 20 ms is left out, the one before lasting its time instead. Without a length (the
// window records until stopped) frames come as they are recorded and the last lasts 1 / rate.
class GifTiming {
  public:
    GifTiming(double fps, std::optional<ClipLength> length);

    // The GIF's frames a second: the recording's, at most 50.
    [[nodiscard]] double rate() const { return rate_; }
    // The recorded frame GIF frame `gifFrame` shows.
    [[nodiscard]] int recordedFrameOf(int gifFrame) const;
    // Whether the GIF has a frame `gifFrame` (always, without a length).
    [[nodiscard]] bool hasFrame(int gifFrame) const;
    // The delay after the last frame, in hundredths of a second.
    [[nodiscard]] int finalDelay() const { return finalDelay_; }

  private:
    double fps_;
    double rate_;
    std::optional<int> recordedFrames_;
    std::optional<int> gifFrames_;
    int finalDelay_;
};

}  // namespace igstudio
