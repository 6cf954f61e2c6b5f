#pragma once

#include <cstdint>
#include <vector>

#include "core/texture_sampler.hpp"

namespace igstudio {

// 8-bit RGBA pixels, rows from the top of the image down.
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;

    [[nodiscard]] const std::uint8_t* at(int x, int y) const {
        return pixels.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                static_cast<std::size_t>(x)) *
                                   4U;
    }
};

// An image and how it is to be sampled as a texture.
struct SampledImage {
    RgbaImage image;
    TextureSampler sampler;
};

}  // namespace igstudio
