#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <span>

namespace igstudio {

// The seed's colour-ID scheme for picking (practice 5, section 5.2.2). An id's low three bytes
// become a colour: bits 16..23 -> red, 8..15 -> green, 0..7 -> blue (the seed's Y -> R, Z -> G,
// W -> B for an int stored as bytes XYZW, most significant first), so small ids fill blue first.
// White means "nothing", which leaves 16777215 ids: 0 .. 16777214.
//
// igstudio's own pick pass writes 32-bit integers into an RG32UI target instead (item + 1,
// triangle), so that an array of big meshes never runs out of ids; these functions are the
// seed's 8-bit-per-channel variant, for a plain RGBA8 target.
struct PickColour {
    std::uint8_t red = 0;
    std::uint8_t green = 0;
    std::uint8_t blue = 0;
    friend bool operator==(const PickColour&, const PickColour&) = default;
};

inline constexpr std::uint32_t kPickColourIdCount = 0xFFFFFFU;
inline constexpr PickColour kNothingPickColour{255, 255, 255};

// The colour of id `index`; none for an id that 24 bits cannot carry (>= kPickColourIdCount).
[[nodiscard]] std::optional<PickColour> pickColourOf(std::uint32_t index);

// The colour as the normalised floats OpenGL takes: each byte / 255.
[[nodiscard]] glm::vec3 pickColourToFloat(PickColour colour);

// The id a colour stands for; none for white.
[[nodiscard]] std::optional<std::uint32_t> pickIndexOf(PickColour colour);

// The id in one pixel read back with glReadPixels(GL_RGBA, GL_UNSIGNED_BYTE): the bytes in
// memory order R, G, B, A, whatever the machine's byte order.
[[nodiscard]] std::optional<std::uint32_t> pickIndexOfPixel(std::span<const std::uint8_t, 4> rgba);

// The same pixel read as one 32-bit word (the four bytes copied into a uint32). Its value depends
// on the machine's byte order, the seed's caveat: on a little-endian machine the red byte is the
// least significant one (0xAABBGGRR), on a big-endian one the most significant (0xRRGGBBAA).
[[nodiscard]] std::optional<std::uint32_t> pickIndexOfPackedPixel(std::uint32_t packed);

}  // namespace igstudio
