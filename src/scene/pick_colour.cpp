#include "scene/pick_colour.hpp"

#include <bit>

namespace igstudio {

namespace {

constexpr std::uint32_t kByteMask = 0xFFU;

std::uint8_t byteAt(std::uint32_t word, int shift) {
    return static_cast<std::uint8_t>((word >> shift) & kByteMask);
}

}  // namespace

std::optional<PickColour> pickColourOf(std::uint32_t index) {
    if (index >= kPickColourIdCount) {
        return std::nullopt;
    }
    // Red = (index & 0x00FF0000) >> 16, as the seed writes it; green and blue likewise.
    return PickColour{byteAt(index, 16), byteAt(index, 8), byteAt(index, 0)};
}

glm::vec3 pickColourToFloat(PickColour colour) {
    return glm::vec3(colour.red, colour.green, colour.blue) / 255.0F;
}

std::optional<std::uint32_t> pickIndexOf(PickColour colour) {
    if (colour == kNothingPickColour) {
        return std::nullopt;
    }
    return (std::uint32_t{colour.red} << 16) | (std::uint32_t{colour.green} << 8) |
           std::uint32_t{colour.blue};
}

std::optional<std::uint32_t> pickIndexOfPixel(std::span<const std::uint8_t, 4> rgba) {
    return pickIndexOf(PickColour{rgba[0], rgba[1], rgba[2]});
}

std::optional<std::uint32_t> pickIndexOfPackedPixel(std::uint32_t packed) {
    // The byte at the lowest address (red) is the word's lowest byte only on little-endian.
    static_assert(
        std::endian::native == std::endian::little || std::endian::native == std::endian::big,
        "mixed-endian machines are not supported");
    if constexpr (std::endian::native == std::endian::little) {
        return pickIndexOf(PickColour{byteAt(packed, 0), byteAt(packed, 8), byteAt(packed, 16)});
    } else {
        return pickIndexOf(PickColour{byteAt(packed, 24), byteAt(packed, 16), byteAt(packed, 8)});
    }
}

}  // namespace igstudio
