#include "app/io/clip_length.hpp"

#include <algorithm>
#include <cmath>

namespace igstudio {

namespace {

// Faster GIFs are written at 50 frames a second, 20 ms each (see GifTiming).
constexpr double kFastestGifRate = 50.0;
// The shortest delay players show as written, in hundredths.
constexpr long kShortestGifDelay = 2;

// A product a hair under a half in binary (25 x 2.3 is 57.49999999999999) counts as the half
// it is written as, so that counts are the ones a person works out.
constexpr double kDecimalHalf = 1e-9;

// `frames` rounded to the nearest whole number, halves up.
int roundedCount(double frames) {
    return static_cast<int>(std::lround(frames + kDecimalHalf));
}

// Where ffmpeg puts GIF frame `frame` at `rate`, in hundredths: its time rounded.
long gifTimeOf(int frame, double rate) {
    return std::lround(frame * 100.0 / rate);
}

}  // namespace

ClipLength clipLengthOf(double seconds, double fps) {
    return {std::max(1, roundedCount(seconds * fps)), seconds};
}

GifTiming::GifTiming(double fps, std::optional<ClipLength> length)
    : fps_(fps), rate_(std::min(fps, kFastestGifRate)) {
    if (!length) {
        finalDelay_ = static_cast<int>(std::max(1L, gifTimeOf(1, rate_)));
        return;
    }
    recordedFrames_ = length->frames;
    const long total = std::lround(length->seconds * 100.0);
    int frames =
        fps > kFastestGifRate ? std::max(1, roundedCount(length->seconds * rate_)) : length->frames;
    if (frames > 1 && total - gifTimeOf(frames - 1, rate_) < kShortestGifDelay) {
        --frames;
    }
    gifFrames_ = frames;
    finalDelay_ = static_cast<int>(std::max(1L, total - gifTimeOf(frames - 1, rate_)));
}

int GifTiming::recordedFrameOf(int gifFrame) const {
    const int nearest = static_cast<int>(std::lround(gifFrame * fps_ / rate_));
    return recordedFrames_ ? std::min(nearest, *recordedFrames_ - 1) : nearest;
}

bool GifTiming::hasFrame(int gifFrame) const {
    return !gifFrames_ || gifFrame < *gifFrames_;
}

}  // namespace igstudio
