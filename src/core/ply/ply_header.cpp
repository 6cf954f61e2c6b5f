#include "core/ply/ply_header.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>
#include <utility>

#include "core/formats/text_encoding.hpp"
#include "core/formats/text_scanner.hpp"
#include "core/load_error.hpp"

namespace igstudio {
namespace {

// Real headers are a few hundred bytes; a longer line means this is not a PLY header.
constexpr std::size_t kMaxHeaderLine = 8192;
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::vector<std::string_view> splitWords(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) {
            ++i;
        }
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i])) {
            ++i;
        }
        if (i > start) {
            words.push_back(line.substr(start, i - start));
        }
    }
    return words;
}

// The text after the keyword, without the separating blanks and the line end.
std::string restOfLine(std::string_view line, std::string_view keyword) {
    std::size_t start = line.find(keyword) + keyword.size();
    while (start < line.size() && isSpace(line[start])) {
        ++start;
    }
    std::size_t end = line.size();
    while (end > start && isSpace(line[end - 1])) {
        --end;
    }
    return std::string(line.substr(start, end - start));
}

std::optional<PlyScalarType> parseTypeName(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, PlyScalarType>, 16> kNames{{
        {"char", PlyScalarType::Int8},
        {"int8", PlyScalarType::Int8},
        {"uchar", PlyScalarType::UInt8},
        {"uint8", PlyScalarType::UInt8},
        {"short", PlyScalarType::Int16},
        {"int16", PlyScalarType::Int16},
        {"ushort", PlyScalarType::UInt16},
        {"uint16", PlyScalarType::UInt16},
        {"int", PlyScalarType::Int32},
        {"int32", PlyScalarType::Int32},
        {"uint", PlyScalarType::UInt32},
        {"uint32", PlyScalarType::UInt32},
        {"float", PlyScalarType::Float32},
        {"float32", PlyScalarType::Float32},
        {"double", PlyScalarType::Float64},
        {"float64", PlyScalarType::Float64},
    }};
    for (const auto& [text, type] : kNames) {
        if (text == name) {
            return type;
        }
    }
    return std::nullopt;
}

class HeaderParser {
  public:
    HeaderParser(std::span<const char> bytes, const std::string& sourceName)
        : bytes_(bytes), source_(sourceName) {}

    PlyHeader parse() {
        // Some editors start a text file with a UTF-8 byte order mark; the header is still ascii.
        constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
        if (std::string_view(bytes_.data(), bytes_.size()).starts_with(kByteOrderMark)) {
            position_ = kByteOrderMark.size();
            header_.byteOrderMark = true;
        }
        bool sawFormat = false;
        bool sawEnd = false;
        while (!sawEnd) {
            const std::string_view line = nextLine();
            const std::vector<std::string_view> words = splitWords(line);
            if (lineNumber_ == 1) {
                if (words.size() != 1 || words[0] != "ply") {
                    fail(notPly());
                }
                continue;
            }
            if (words.empty()) {
                continue;  // harmless, and some writers emit one
            }
            const std::string_view keyword = words[0];
            if (keyword == "comment") {
                header_.comments.push_back(restOfLine(line, keyword));
            } else if (keyword == "obj_info") {
                header_.objInfo.push_back(restOfLine(line, keyword));
            } else if (keyword == "format") {
                if (sawFormat) {
                    fail("a second 'format' line");
                }
                parseFormat(words);
                sawFormat = true;
            } else if (keyword == "element") {
                if (!sawFormat) {
                    fail("'element' before the 'format' line");
                }
                parseElement(words);
            } else if (keyword == "property") {
                parseProperty(words);
            } else if (keyword == "end_header") {
                if (words.size() != 1) {
                    fail("unexpected words after 'end_header'");
                }
                if (!sawFormat) {
                    fail("'end_header' without a 'format' line");
                }
                sawEnd = true;
            } else if (header_.elements.empty()) {
                header_.skippedLines.push_back({lineNumber_, restOfLine(line, "")});
            } else {
                fail("unknown header keyword '" + std::string(keyword) + "'");
            }
        }
        header_.dataOffset = position_;
        header_.headerLines = lineNumber_;
        return std::move(header_);
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw LoadError(source_ + ": line " + std::to_string(lineNumber_) + ": " + what);
    }

    // What the first line holds instead of 'ply' (its start: a binary file has no line end).
    [[nodiscard]] std::string notPly() const {
        const std::size_t start = header_.byteOrderMark ? 3 : 0;
        std::string_view line(bytes_.data() + start,
                              std::min<std::size_t>(bytes_.size() - start, 64));
        line = line.substr(0, line.find('\n'));
        if (line.ends_with('\r')) {
            line.remove_suffix(1);
        }
        return "not a PLY file: the first line must be 'ply', not " +
               (line.empty()              ? std::string("an empty line")
                : holdsControlBytes(line) ? describeBinaryStart(bytes_.subspan(start))
                                          : describeWord(line));
    }

    std::string_view nextLine() {
        ++lineNumber_;
        const std::size_t start = position_;
        if (start >= bytes_.size()) {
            fail(lineNumber_ == 1 ? "not a PLY file: it is empty"
                                  : "the header ends without 'end_header'");
        }
        std::size_t end = start;
        while (end < bytes_.size() && bytes_[end] != '\n') {
            if (bytes_[end] == '\0') {
                fail(lineNumber_ == 1 ? notPly() : "NUL byte in the header");
            }
            if (end - start >= kMaxHeaderLine) {
                fail(lineNumber_ == 1
                         ? notPly()
                         : "header line longer than " + std::to_string(kMaxHeaderLine) + " bytes");
            }
            ++end;
        }
        if (end >= bytes_.size()) {
            fail(lineNumber_ == 1 ? notPly() : "the header ends without 'end_header'");
        }
        if (end + 1 > kMaxHeaderBytes) {
            fail("header longer than " + std::to_string(kMaxHeaderBytes) + " bytes");
        }
        position_ = end + 1;
        return {bytes_.data() + start, end - start};
    }

    void parseFormat(const std::vector<std::string_view>& words) {
        if (words.size() != 3) {
            fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
        }
        if (words[1] == "ascii") {
            header_.format = PlyFormat::Ascii;
        } else if (words[1] == "binary_little_endian") {
            header_.format = PlyFormat::BinaryLittleEndian;
        } else if (words[1] == "binary_big_endian") {
            header_.format = PlyFormat::BinaryBigEndian;
        } else {
            fail("unknown format '" + std::string(words[1]) + "'");
        }
        if (words[2] != "1.0" && words[2] != "1") {
            fail("unsupported PLY version '" + std::string(words[2]) + "' (expected 1.0)");
        }
        header_.version = std::string(words[2]);
    }

    void parseElement(const std::vector<std::string_view>& words) {
        if (words.size() != 3) {
            fail("expected 'element NAME COUNT'");
        }
        const std::string_view countText = words[2];
        std::uint64_t count = 0;
        const auto [end, error] =
            std::from_chars(countText.data(), countText.data() + countText.size(), count);
        if (error != std::errc() || end != countText.data() + countText.size()) {
            fail("element count '" + std::string(countText) + "' is not a non-negative integer");
        }
        for (const PlyElement& element : header_.elements) {
            if (element.name == words[1]) {
                fail("a second element '" + element.name + "'");
            }
        }
        PlyElement element;
        element.name = std::string(words[1]);
        element.count = count;
        element.headerLine = lineNumber_;
        header_.elements.push_back(std::move(element));
    }

    PlyScalarType typeOrFail(std::string_view name) const {
        const std::optional<PlyScalarType> type = parseTypeName(name);
        if (!type) {
            fail("unknown property type '" + std::string(name) + "'");
        }
        return *type;
    }

    void parseProperty(const std::vector<std::string_view>& words) {
        if (header_.elements.empty()) {
            fail("'property' before any 'element'");
        }
        PlyProperty property;
        if (words.size() >= 2 && words[1] == "list") {
            if (words.size() != 5) {
                fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
            }
            property.isList = true;
            property.countType = typeOrFail(words[2]);
            property.type = typeOrFail(words[3]);
            property.name = std::string(words[4]);
            if (!isIntegerType(property.countType)) {
                fail("list count type '" + std::string(words[2]) + "' is not an integer type");
            }
        } else {
            if (words.size() != 3) {
                fail("expected 'property TYPE NAME'");
            }
            property.type = typeOrFail(words[1]);
            property.name = std::string(words[2]);
        }
        PlyElement& element = header_.elements.back();
        for (const PlyProperty& existing : element.properties) {
            if (existing.name == property.name) {
                fail("a second property '" + property.name + "' in element '" + element.name + "'");
            }
        }
        element.properties.push_back(std::move(property));
    }

    std::span<const char> bytes_;
    const std::string& source_;
    std::size_t position_ = 0;
    std::size_t lineNumber_ = 0;
    PlyHeader header_;
};

}  // namespace

std::size_t PlyHeader::findElement(std::string_view name) const {
    for (std::size_t i = 0; i < elements.size(); ++i) {
        if (elements[i].name == name) {
            return i;
        }
    }
    return kNoIndex;
}

std::string formatName(PlyFormat format) {
    switch (format) {
        case PlyFormat::Ascii:
            return "ascii";
        case PlyFormat::BinaryLittleEndian:
            return "binary_little_endian";
        case PlyFormat::BinaryBigEndian:
            return "binary_big_endian";
    }
    return "unknown";
}

std::string scalarTypeName(PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Int8:
            return "int8";
        case PlyScalarType::UInt8:
            return "uint8";
        case PlyScalarType::Int16:
            return "int16";
        case PlyScalarType::UInt16:
            return "uint16";
        case PlyScalarType::Int32:
            return "int32";
        case PlyScalarType::UInt32:
            return "uint32";
        case PlyScalarType::Float32:
            return "float32";
        case PlyScalarType::Float64:
            return "float64";
    }
    return "unknown";
}

std::size_t scalarSize(PlyScalarType type) {
    switch (type) {
        case PlyScalarType::Int8:
        case PlyScalarType::UInt8:
            return 1;
        case PlyScalarType::Int16:
        case PlyScalarType::UInt16:
            return 2;
        case PlyScalarType::Int32:
        case PlyScalarType::UInt32:
        case PlyScalarType::Float32:
            return 4;
        case PlyScalarType::Float64:
            return 8;
    }
    return 0;
}

bool isIntegerType(PlyScalarType type) {
    return type != PlyScalarType::Float32 && type != PlyScalarType::Float64;
}

PlyHeader parsePlyHeader(std::span<const char> bytes, const std::string& sourceName) {
    return HeaderParser(bytes, sourceName).parse();
}

}  // namespace igstudio
