#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

#include "render/image.hpp"

namespace igstudio {

// How two pictures of the same size differ, channel by channel (R, G, B), in 1/255 steps.
struct ImageDifference {
    std::array<int, 3> largest{};  // the largest difference per channel
    std::array<double, 3> mean{};  // the mean difference per channel over all pixels
    std::size_t pixels = 0;        // all pixels
    std::size_t pixelsOver = 0;    // pixels where some channel differs by more than the tolerance
    // The pixel where a channel differs most (the first such in reading order), origin
    // top-left, and its colour in both pictures.
    int worstX = 0;
    int worstY = 0;
    std::array<std::uint8_t, 3> worstFirst{};
    std::array<std::uint8_t, 3> worstSecond{};

    [[nodiscard]] int worst() const;
    [[nodiscard]] double fractionOver() const;
};

// `first` and `second` must have the same size. `tolerance` in 1/255 steps.
[[nodiscard]] ImageDifference differenceOf(const RgbaImage& first, const RgbaImage& second,
                                           int tolerance);

// The pixels (x, y, origin top-left) where some channel differs by more than `tolerance`, in
// reading order; pixelsWithin: the others.
[[nodiscard]] std::vector<glm::ivec2> pixelsOver(const RgbaImage& first, const RgbaImage& second,
                                                 int tolerance);
[[nodiscard]] std::vector<glm::ivec2> pixelsWithin(const RgbaImage& first, const RgbaImage& second,
                                                   int tolerance);

// The pixels drawn on (not `background`, which is 0..255 per channel) in one picture and not in
// the other: where the two draw different geometry.
[[nodiscard]] std::size_t pixelsCoveredInOne(const RgbaImage& first, const RgbaImage& second,
                                             const std::array<std::uint8_t, 3>& background);

// A heat map of the difference: where both agree, `reference` dimmed to a quarter of its grey,
// so that the object can still be told; where they differ, a colour on the way from blue (a
// difference of 0, never shown) to red at `tolerance`, so 1/255 at the default 2 is the purple
// half way (128, 38, 115), then to yellow (`tolerance` * 8 and more), and white where the
// difference is 64/255 or more. Opaque, the size of the pictures.
[[nodiscard]] RgbaImage differenceHeatMap(const RgbaImage& first, const RgbaImage& reference,
                                          int tolerance);

}  // namespace igstudio
