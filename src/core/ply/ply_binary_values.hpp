#pragma once

// Scalars read from unaligned bytes of either byte order.

#include <bit>
#include <cstdint>
#include <cstring>

#include "core/ply/ply_header.hpp"

namespace igstudio {

template <class T, bool Swap>
inline T load(const char* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    if constexpr (Swap && sizeof(T) == 2) {
        value = std::bit_cast<T>(__builtin_bswap16(std::bit_cast<std::uint16_t>(value)));
    } else if constexpr (Swap && sizeof(T) == 4) {
        value = std::bit_cast<T>(__builtin_bswap32(std::bit_cast<std::uint32_t>(value)));
    } else if constexpr (Swap && sizeof(T) == 8) {
        value = std::bit_cast<T>(__builtin_bswap64(std::bit_cast<std::uint64_t>(value)));
    }
    return value;
}

template <bool Swap>
inline std::int64_t loadInteger(const char* p, PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Int8:
            return load<std::int8_t, Swap>(p);
        case PlyScalarType::UInt8:
            return load<std::uint8_t, Swap>(p);
        case PlyScalarType::Int16:
            return load<std::int16_t, Swap>(p);
        case PlyScalarType::UInt16:
            return load<std::uint16_t, Swap>(p);
        case PlyScalarType::Int32:
            return load<std::int32_t, Swap>(p);
        case PlyScalarType::UInt32:
            return load<std::uint32_t, Swap>(p);
        case PlyScalarType::Float32:
        case PlyScalarType::Float64:
            break;
    }
    return 0;
}

template <bool Swap>
inline float loadAsFloat(const char* p, PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Float32:
            return load<float, Swap>(p);
        case PlyScalarType::Float64:
            return static_cast<float>(load<double, Swap>(p));
        default:
            return static_cast<float>(loadInteger<Swap>(p, type));
    }
}

}  // namespace igstudio
