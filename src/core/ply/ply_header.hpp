#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace igstudio {

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

enum class PlyScalarType : std::uint8_t {
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Float32,
    Float64
};

struct PlyProperty {
    std::string name;
    PlyScalarType type = PlyScalarType::Float32;  // the value type, or a list's item type
    bool isList = false;
    PlyScalarType countType = PlyScalarType::UInt8;  // only meaningful for lists
};

struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<PlyProperty> properties;
    std::size_t headerLine = 0;  // 1-based line of its "element" declaration, for messages
};

struct PlyHeaderLine {
    std::size_t number = 0;  // 1-based
    std::string text;
};

struct PlyHeader {
    PlyFormat format = PlyFormat::Ascii;
    std::string version;
    std::vector<PlyElement> elements;
    std::vector<std::string> comments;
    std::vector<std::string> objInfo;
    std::size_t dataOffset = 0;   // first byte after the end_header line
    std::size_t headerLines = 0;  // lines up to and including end_header
    bool byteOrderMark = false;   // the file began with a UTF-8 BOM, which was skipped
    // Lines before the first element that are no PLY keyword, which were skipped: Blender 2.4x
    // writes "Created by Blender3D 247 - www.blender.org, source file: ..." without 'comment'.
    std::vector<PlyHeaderLine> skippedLines;

    // Index into `elements`, or npos.
    [[nodiscard]] std::size_t findElement(std::string_view name) const;
};

inline constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

[[nodiscard]] std::string formatName(PlyFormat format);
[[nodiscard]] std::string scalarTypeName(PlyScalarType type);  // canonical: int8 ... float64
[[nodiscard]] std::size_t scalarSize(PlyScalarType type);
[[nodiscard]] bool isIntegerType(PlyScalarType type);

// Parses and checks the header. Throws LoadError "SOURCE: line N: ..." on anything malformed.
[[nodiscard]] PlyHeader parsePlyHeader(std::span<const char> bytes, const std::string& sourceName);

}  // namespace igstudio
