#pragma once

#include <array>
#include <cstdint>

#include "render/image.hpp"

namespace igstudio {

using Rgb = std::array<std::uint8_t, 3>;

// A 64 x 64 image whose quadrants have distinct colours, rows top-down as image files store them.
inline RgbaImage quadrants(const Rgb& topLeft, const Rgb& topRight, const Rgb& bottomLeft,
                           const Rgb& bottomRight) {
    RgbaImage image;
    image.width = 64;
    image.height = 64;
    image.pixels.resize(64U * 64U * 4U);
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const Rgb& colour =
                y < 32 ? (x < 32 ? topLeft : topRight) : (x < 32 ? bottomLeft : bottomRight);
            std::uint8_t* p = image.pixels.data() + (static_cast<std::size_t>(y) * 64U + x) * 4U;
            p[0] = colour[0];
            p[1] = colour[1];
            p[2] = colour[2];
            p[3] = 255;
        }
    }
    return image;
}

}  // namespace igstudio
