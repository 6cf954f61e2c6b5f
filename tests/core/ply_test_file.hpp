#pragma once

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "core/ply/ply_header.hpp"
#include "core/ply/ply_reader.hpp"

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

// A file of float x, y, z `vertices` and one element `listElement` (face, tristrips) of
// vertex_indices `lists`, each counted by `countType` and holding `indexType` items. With an
// `extraProperty`, the list element has that uchar property first, 7 in every row.
inline std::string verticesAndLists(PlyFormat format, const std::vector<glm::vec3>& vertices,
                                    const std::string& listElement,
                                    const std::vector<std::vector<double>>& lists,
                                    PlyScalarType countType, PlyScalarType indexType,
                                    const std::string& extraProperty = "") {
    TestPly ply(format);
    ply.line("element vertex " + std::to_string(vertices.size()))
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element " + listElement + " " + std::to_string(lists.size()));
    if (!extraProperty.empty()) {
        ply.line("property uchar " + extraProperty);
    }
    ply.line("property list " + scalarTypeName(countType) + " " + scalarTypeName(indexType) +
             " vertex_indices")
        .endHeader();
    for (const glm::vec3& vertex : vertices) {
        ply.value(PlyScalarType::Float32, vertex.x).value(PlyScalarType::Float32, vertex.y);
        ply.value(PlyScalarType::Float32, vertex.z).endLine();
    }
    for (const std::vector<double>& list : lists) {
        if (!extraProperty.empty()) {
            ply.value(PlyScalarType::UInt8, 7);
        }
        ply.value(countType, static_cast<double>(list.size()));
        for (double index : list) {
            ply.value(indexType, index);
        }
        ply.endLine();
    }
    return ply.str();
}

// Reads `text` as the file `name` on `threads` threads, splitting even a tiny file among them.
inline PlyReadResult readSplitPly(const std::string& text, const std::string& name,
                                  unsigned threads) {
    PlyReadOptions options;
    options.threads = threads;
    options.minBytesPerThread = 1;
    return readPlyFromMemory({text.data(), text.size()}, name, options);
}

inline constexpr PlyFormat kAllFormats[] = {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian,
                                            PlyFormat::BinaryBigEndian};
inline constexpr PlyScalarType kAllTypes[] = {
    PlyScalarType::Int8,  PlyScalarType::UInt8,  PlyScalarType::Int16,   PlyScalarType::UInt16,
    PlyScalarType::Int32, PlyScalarType::UInt32, PlyScalarType::Float32, PlyScalarType::Float64};
inline constexpr PlyScalarType kIntegerTypes[] = {PlyScalarType::Int8,  PlyScalarType::UInt8,
                                                  PlyScalarType::Int16, PlyScalarType::UInt16,
                                                  PlyScalarType::Int32, PlyScalarType::UInt32};

}  // namespace igstudio::test
