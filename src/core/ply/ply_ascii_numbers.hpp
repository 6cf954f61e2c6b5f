#pragma once

// Number scanning for ascii bodies, kept apart from the line logic so the tricks stay small.

#include <fast_float/fast_float.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "core/ply/ply_header.hpp"

namespace igstudio {

// The range an integer property's value must lie in.
inline std::int64_t minimumOf(PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Int8:
            return std::numeric_limits<std::int8_t>::min();
        case PlyScalarType::Int16:
            return std::numeric_limits<std::int16_t>::min();
        case PlyScalarType::Int32:
            return std::numeric_limits<std::int32_t>::min();
        default:
            return 0;
    }
}

inline std::int64_t maximumOf(PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Int8:
            return std::numeric_limits<std::int8_t>::max();
        case PlyScalarType::UInt8:
            return std::numeric_limits<std::uint8_t>::max();
        case PlyScalarType::Int16:
            return std::numeric_limits<std::int16_t>::max();
        case PlyScalarType::UInt16:
            return std::numeric_limits<std::uint16_t>::max();
        case PlyScalarType::Int32:
            return std::numeric_limits<std::int32_t>::max();
        default:
            return std::numeric_limits<std::uint32_t>::max();
    }
}

inline constexpr std::uint64_t kPowersOfTen[9] = {1,      10,      100,      1000,     10000,
                                                  100000, 1000000, 10000000, 100000000};

// How many of the eight bytes (first in the lowest byte) are digits before the first
// non-digit. Per-byte arithmetic that cannot carry between bytes.
inline std::size_t leadingDigits(std::uint64_t word) {
    const std::uint64_t t = word ^ 0x3030303030303030ULL;
    const std::uint64_t highNibble = t & 0xF0F0F0F0F0F0F0F0ULL;
    const std::uint64_t atLeastTen =
        ((t & 0x0F0F0F0F0F0F0F0FULL) + 0x0606060606060606ULL) & 0x1010101010101010ULL;
    const std::uint64_t bad = highNibble | atLeastTen;
    const std::uint64_t badBytes =
        (((bad & 0x7F7F7F7F7F7F7F7FULL) + 0x7F7F7F7F7F7F7F7FULL) | bad) & 0x8080808080808080ULL;
    return badBytes == 0 ? 8 : static_cast<std::size_t>(std::countr_zero(badBytes)) / 8;
}

// The value of the first `count` (1..8) digit bytes of `word`.
inline std::uint64_t digitValue(std::uint64_t word, std::size_t count) {
    // Move the digits to the top so that the bytes below them read as leading zeros.
    std::uint64_t v = (word & 0x0F0F0F0F0F0F0F0FULL) << (8 * (8 - count));
    v = (v * 10 + (v >> 8)) & 0x00FF00FF00FF00FFULL;
    v = (v * 100 + (v >> 16)) & 0x0000FFFF0000FFFFULL;
    return (v * 10000 + (v >> 32)) & 0xFFFFFFFFULL;
}

// fast_float, like from_chars, refuses a leading '+' that some writers emit.
template <class Float>
fast_float::from_chars_result parseDecimal(const char* token, const char* end, Float& value) {
    if (*token == '+' && token + 1 < end && token[1] != '+' && token[1] != '-') {
        ++token;
    }
    return fast_float::from_chars(token, end, value);
}

}  // namespace igstudio
