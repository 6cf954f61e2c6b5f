#include "app/commands/image_difference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace igstudio {

namespace {

int channelDifference(const std::uint8_t* a, const std::uint8_t* b, int channel) {
    return std::abs(static_cast<int>(a[channel]) - static_cast<int>(b[channel]));
}

int pixelDifference(const std::uint8_t* a, const std::uint8_t* b) {
    return std::max(
        {channelDifference(a, b, 0), channelDifference(a, b, 1), channelDifference(a, b, 2)});
}

// The heat map's colour for a difference of `steps` / 255.
glm::vec3 heatColour(int steps, int tolerance) {
    constexpr int kWhiteFrom = 64;
    if (steps >= kWhiteFrom) {
        return glm::vec3(1.0F);
    }
    const glm::vec3 blue(0.1F, 0.2F, 0.8F);
    const glm::vec3 red(0.9F, 0.1F, 0.1F);
    const glm::vec3 yellow(1.0F, 0.9F, 0.1F);
    const float scale = static_cast<float>(std::max(tolerance, 1));
    const float t = std::min(static_cast<float>(steps) / scale, 8.0F);
    if (t <= 1.0F) {
        return glm::mix(blue, red, t);
    }
    return glm::mix(red, yellow, (t - 1.0F) / 7.0F);
}

template <class Test>
std::vector<glm::ivec2> pixelsWhere(const RgbaImage& first, const RgbaImage& second,
                                    const Test& differenceIs) {
    std::vector<glm::ivec2> pixels;
    for (int y = 0; y < first.height; ++y) {
        for (int x = 0; x < first.width; ++x) {
            if (differenceIs(pixelDifference(first.at(x, y), second.at(x, y)))) {
                pixels.emplace_back(x, y);
            }
        }
    }
    return pixels;
}

}  // namespace

int ImageDifference::worst() const {
    return std::max({largest[0], largest[1], largest[2]});
}

double ImageDifference::fractionOver() const {
    return pixels == 0 ? 0.0 : static_cast<double>(pixelsOver) / static_cast<double>(pixels);
}

ImageDifference differenceOf(const RgbaImage& first, const RgbaImage& second, int tolerance) {
    ImageDifference difference;
    std::array<double, 3> sums{};
    int worst = -1;
    for (int y = 0; y < first.height; ++y) {
        for (int x = 0; x < first.width; ++x) {
            const std::uint8_t* a = first.at(x, y);
            const std::uint8_t* b = second.at(x, y);
            for (int c = 0; c < 3; ++c) {
                const int d = channelDifference(a, b, c);
                sums[static_cast<std::size_t>(c)] += d;
                difference.largest[static_cast<std::size_t>(c)] =
                    std::max(difference.largest[static_cast<std::size_t>(c)], d);
            }
            const int d = pixelDifference(a, b);
            difference.pixelsOver += d > tolerance ? 1U : 0U;
            if (d > worst) {
                worst = d;
                difference.worstX = x;
                difference.worstY = y;
                difference.worstFirst = {a[0], a[1], a[2]};
                difference.worstSecond = {b[0], b[1], b[2]};
            }
        }
    }
    difference.pixels =
        static_cast<std::size_t>(first.width) * static_cast<std::size_t>(first.height);
    for (std::size_t c = 0; c < 3; ++c) {
        difference.mean[c] =
            difference.pixels == 0 ? 0.0 : sums[c] / static_cast<double>(difference.pixels);
    }
    return difference;
}

std::vector<glm::ivec2> pixelsOver(const RgbaImage& first, const RgbaImage& second, int tolerance) {
    return pixelsWhere(first, second, [&](int d) { return d > tolerance; });
}

std::vector<glm::ivec2> pixelsWithin(const RgbaImage& first, const RgbaImage& second,
                                     int tolerance) {
    return pixelsWhere(first, second, [&](int d) { return d <= tolerance; });
}

std::size_t pixelsCoveredInOne(const RgbaImage& first, const RgbaImage& second,
                               const std::array<std::uint8_t, 3>& background) {
    const auto covered = [&](const std::uint8_t* pixel) {
        return pixel[0] != background[0] || pixel[1] != background[1] || pixel[2] != background[2];
    };
    std::size_t count = 0;
    for (int y = 0; y < first.height; ++y) {
        for (int x = 0; x < first.width; ++x) {
            count += covered(first.at(x, y)) != covered(second.at(x, y)) ? 1U : 0U;
        }
    }
    return count;
}

RgbaImage differenceHeatMap(const RgbaImage& first, const RgbaImage& reference, int tolerance) {
    RgbaImage map{first.width, first.height, std::vector<std::uint8_t>(first.pixels.size())};
    for (int y = 0; y < first.height; ++y) {
        for (int x = 0; x < first.width; ++x) {
            const std::uint8_t* a = first.at(x, y);
            const std::uint8_t* b = reference.at(x, y);
            const int d = pixelDifference(a, b);
            glm::vec3 colour;
            if (d == 0) {
                const float grey = (0.3F * b[0] + 0.59F * b[1] + 0.11F * b[2]) / 255.0F;
                colour = glm::vec3(0.25F * grey);
            } else {
                colour = heatColour(d, tolerance);
            }
            std::uint8_t* out = map.pixels.data() + (static_cast<std::size_t>(y) *
                                                         static_cast<std::size_t>(first.width) +
                                                     static_cast<std::size_t>(x)) *
                                                        4U;
            for (int c = 0; c < 3; ++c) {
                out[c] = static_cast<std::uint8_t>(std::lround(colour[c] * 255.0F));
            }
            out[3] = 255;
        }
    }
    return map;
}

}  // namespace igstudio
