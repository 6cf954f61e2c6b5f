#pragma once

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/ply/ply_header.hpp"

namespace igstudio::test {

// Composes PLY files of any format value by value, so tests state their data once and get it
// as ascii, little or big endian.
class TestPly {
  public:
    explicit TestPly(PlyFormat format) : format_(format) {
        text_ = "ply\nformat " + formatName(format) + " 1.0\n";
    }

    TestPly& line(const std::string& headerLine) {
        text_ += headerLine + "\n";
        return *this;
    }
    TestPly& endHeader() { return line("end_header"); }

    TestPly& value(PlyScalarType type, double number) {
        if (format_ == PlyFormat::Ascii) {
            if (!atLineStart_) {
                text_ += ' ';
            }
            atLineStart_ = false;
            char digits[64];
            const auto result =
                isIntegerType(type)
                    ? std::to_chars(digits, digits + sizeof(digits), static_cast<long long>(number))
                : type == PlyScalarType::Float32
                    ? std::to_chars(digits, digits + sizeof(digits), static_cast<float>(number))
                    : std::to_chars(digits, digits + sizeof(digits), number);
            text_.append(digits, result.ptr);
            return *this;
        }
        switch (type) {
            case PlyScalarType::Int8:
                return bytes(static_cast<std::int8_t>(number));
            case PlyScalarType::UInt8:
                return bytes(static_cast<std::uint8_t>(number));
            case PlyScalarType::Int16:
                return bytes(static_cast<std::int16_t>(number));
            case PlyScalarType::UInt16:
                return bytes(static_cast<std::uint16_t>(number));
            case PlyScalarType::Int32:
                return bytes(static_cast<std::int32_t>(number));
            case PlyScalarType::UInt32:
                return bytes(static_cast<std::uint32_t>(number));
            case PlyScalarType::Float32:
                return bytes(static_cast<float>(number));
            case PlyScalarType::Float64:
                return bytes(number);
        }
        return *this;
    }

    TestPly& endLine() {
        if (format_ == PlyFormat::Ascii) {
            text_ += '\n';
            atLineStart_ = true;
        }
        return *this;
    }

    TestPly& raw(const std::string& text) {
        text_ += text;
        return *this;
    }

    [[nodiscard]] const std::string& str() const { return text_; }

  private:
    template <class T>
    TestPly& bytes(T number) {
        char data[sizeof(T)];
        std::memcpy(data, &number, sizeof(T));
        if ((format_ == PlyFormat::BinaryBigEndian) != (std::endian::native == std::endian::big)) {
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) {
                std::swap(data[i], data[sizeof(T) - 1 - i]);
            }
        }
        text_.append(data, sizeof(T));
        return *this;
    }

    PlyFormat format_;
    std::string text_;
    bool atLineStart_ = true;
};

inline constexpr PlyFormat kAllFormats[] = {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian,
                                            PlyFormat::BinaryBigEndian};
inline constexpr PlyScalarType kAllTypes[] = {
    PlyScalarType::Int8,  PlyScalarType::UInt8,  PlyScalarType::Int16,   PlyScalarType::UInt16,
    PlyScalarType::Int32, PlyScalarType::UInt32, PlyScalarType::Float32, PlyScalarType::Float64};
inline constexpr PlyScalarType kIntegerTypes[] = {PlyScalarType::Int8,  PlyScalarType::UInt8,
                                                  PlyScalarType::Int16, PlyScalarType::UInt16,
                                                  PlyScalarType::Int32, PlyScalarType::UInt32};

}  // namespace igstudio::test
