#include "scene/pick_colour.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstring>

namespace igstudio {
namespace {

TEST(PickColour, RoundTripsTheIdsAtEveryByteBoundary) {
    for (const std::uint32_t index : {0U, 1U, 255U, 256U, 65535U, 65536U, 16777214U}) {
        const std::optional<PickColour> colour = pickColourOf(index);
        ASSERT_TRUE(colour.has_value()) << index;
        EXPECT_EQ(pickIndexOf(*colour), index);
    }
}

TEST(PickColour, FillsBlueFirstThenGreenThenRed) {
    EXPECT_EQ(pickColourOf(0), (PickColour{0, 0, 0}));
    EXPECT_EQ(pickColourOf(1), (PickColour{0, 0, 1}));
    EXPECT_EQ(pickColourOf(255), (PickColour{0, 0, 255}));
    EXPECT_EQ(pickColourOf(256), (PickColour{0, 1, 0}));
    EXPECT_EQ(pickColourOf(65535), (PickColour{0, 255, 255}));
    EXPECT_EQ(pickColourOf(65536), (PickColour{1, 0, 0}));
    EXPECT_EQ(pickColourOf(0x123456), (PickColour{0x12, 0x34, 0x56}));
    EXPECT_EQ(pickColourOf(16777214), (PickColour{255, 255, 254}));
}

TEST(PickColour, WhiteIsNothingAndNoIdBecomesWhite) {
    EXPECT_FALSE(pickIndexOf(kNothingPickColour).has_value());
    EXPECT_FALSE(pickColourOf(16777215).has_value());
    EXPECT_FALSE(pickColourOf(0xFFFFFFFFU).has_value());
    const std::array<std::uint8_t, 4> white = {255, 255, 255, 255};
    EXPECT_FALSE(pickIndexOfPixel(white).has_value());
}

TEST(PickColour, FloatsAreBytesOver255) {
    const glm::vec3 colour = pickColourToFloat(PickColour{255, 51, 0});
    EXPECT_FLOAT_EQ(colour.x, 1.0F);
    EXPECT_FLOAT_EQ(colour.y, 0.2F);
    EXPECT_FLOAT_EQ(colour.z, 0.0F);
}

TEST(PickColour, PixelBytesDecodeInMemoryOrder) {
    const std::array<std::uint8_t, 4> rgba = {0x12, 0x34, 0x56, 0xFF};
    EXPECT_EQ(pickIndexOfPixel(rgba), 0x123456U);
}

TEST(PickColour, PackedPixelOnThisLittleEndianMachine) {
    ASSERT_EQ(std::endian::native, std::endian::little);
    // The bytes glReadPixels writes for id 0x123456, seen as one word: the seed's 0x12345678
    // example, stored lowest byte first.
    const std::array<std::uint8_t, 4> rgba = {0x12, 0x34, 0x56, 0xFF};
    std::uint32_t packed = 0;
    std::memcpy(&packed, rgba.data(), sizeof(packed));
    EXPECT_EQ(packed, 0xFF563412U);
    EXPECT_EQ(pickIndexOfPackedPixel(packed), 0x123456U);
    // Reading the word as if red were its high byte would give the wrong id.
    EXPECT_NE((packed >> 8) & 0xFFFFFFU, 0x123456U);
    EXPECT_FALSE(pickIndexOfPackedPixel(0xFFFFFFFFU).has_value());
    EXPECT_FALSE(pickIndexOfPackedPixel(0x00FFFFFFU).has_value());
    EXPECT_EQ(pickIndexOfPackedPixel(0xFF000001U), 65536U);
}

}  // namespace
}  // namespace igstudio
