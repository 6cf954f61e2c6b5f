#include "core/formats/text_encoding.hpp"

#include <algorithm>
#include <cstdint>
#include <string_view>

#include "core/load_error.hpp"

namespace igstudio {
namespace {

std::uint32_t unitAt(std::span<const char> bytes, std::size_t at, bool bigEndian) {
    const auto first = static_cast<std::uint8_t>(bytes[at]);
    const auto second = static_cast<std::uint8_t>(bytes[at + 1]);
    return bigEndian ? (std::uint32_t{first} << 8U) | second
                     : (std::uint32_t{second} << 8U) | first;
}

void appendUtf8(std::vector<char>& out, std::uint32_t code) {
    const auto put = [&out](std::uint32_t byte) { out.push_back(static_cast<char>(byte)); };
    if (code < 0x80) {
        put(code);
    } else if (code < 0x800) {
        put(0xC0U | (code >> 6U));
        put(0x80U | (code & 0x3FU));
    } else if (code < 0x10000) {
        put(0xE0U | (code >> 12U));
        put(0x80U | ((code >> 6U) & 0x3FU));
        put(0x80U | (code & 0x3FU));
    } else {
        put(0xF0U | (code >> 18U));
        put(0x80U | ((code >> 12U) & 0x3FU));
        put(0x80U | ((code >> 6U) & 0x3FU));
        put(0x80U | (code & 0x3FU));
    }
}

std::vector<char> fromUtf16(std::span<const char> bytes, bool bigEndian,
                            const std::string& source) {
    const std::string encoding =
        encodingName(bigEndian ? ByteOrderMark::Utf16BigEndian : ByteOrderMark::Utf16LittleEndian);
    const auto fail = [&](std::size_t at, const std::string& what) {
        throw LoadError(source + ": byte " + std::to_string(at) + ": the file is " + encoding +
                        " text (by its byte order mark), but " + what);
    };
    if (bytes.size() % 2 != 0) {
        fail(bytes.size() - 1, "it ends in half a character (an odd number of bytes)");
    }
    std::vector<char> out;
    out.reserve(bytes.size() / 2);
    for (std::size_t at = 2; at < bytes.size(); at += 2) {
        std::uint32_t code = unitAt(bytes, at, bigEndian);
        if (code >= 0xDC00 && code < 0xE000) {
            fail(at, "a low surrogate comes without its high one");
        }
        if (code >= 0xD800 && code < 0xDC00) {
            const std::uint32_t low =
                at + 3 < bytes.size() ? unitAt(bytes, at + 2, bigEndian) : std::uint32_t{0};
            if (low < 0xDC00 || low >= 0xE000) {
                fail(at, "a high surrogate comes without its low one");
            }
            code = 0x10000 + ((code - 0xD800) << 10U) + (low - 0xDC00);
            at += 2;
        }
        appendUtf8(out, code);
    }
    return out;
}

}  // namespace

ByteOrderMark byteOrderMarkOf(std::span<const char> bytes) {
    const std::string_view start(bytes.data(), std::min<std::size_t>(bytes.size(), 3));
    if (start.starts_with("\xEF\xBB\xBF")) {
        return ByteOrderMark::Utf8;
    }
    if (start.starts_with("\xFF\xFE")) {
        return ByteOrderMark::Utf16LittleEndian;
    }
    if (start.starts_with("\xFE\xFF")) {
        return ByteOrderMark::Utf16BigEndian;
    }
    return ByteOrderMark::None;
}

std::string encodingName(ByteOrderMark mark) {
    switch (mark) {
        case ByteOrderMark::None:
            return "";
        case ByteOrderMark::Utf8:
            return "UTF-8";
        case ByteOrderMark::Utf16LittleEndian:
            return "UTF-16 little endian";
        case ByteOrderMark::Utf16BigEndian:
            return "UTF-16 big endian";
    }
    return "";
}

bool holdsControlBytes(std::span<const char> bytes) {
    return std::any_of(bytes.begin(), bytes.end(), [](char c) {
        const auto byte = static_cast<unsigned char>(c);
        return (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r' && byte != '\f' &&
                byte != '\v') ||
               byte == 0x7F;
    });
}

std::string describeBinaryStart(std::span<const char> bytes) {
    constexpr char kDigits[] = "0123456789abcdef";
    std::string hex;
    for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 8); ++i) {
        const auto byte = static_cast<unsigned char>(bytes[i]);
        hex += (i == 0 ? "" : " ");
        hex += kDigits[byte >> 4U];
        hex += kDigits[byte & 0xFU];
    }
    return "binary data (its first bytes: " + hex + ")";
}

Utf8Text::Utf8Text(std::span<const char> bytes, const std::string& source) {
    const ByteOrderMark mark = byteOrderMarkOf(bytes);
    switch (mark) {
        case ByteOrderMark::None:
            text_ = bytes;
            break;
        case ByteOrderMark::Utf8:
            text_ = bytes.subspan(3);
            break;
        case ByteOrderMark::Utf16LittleEndian:
        case ByteOrderMark::Utf16BigEndian:
            converted_ = fromUtf16(bytes, mark == ByteOrderMark::Utf16BigEndian, source);
            text_ = converted_;
            break;
    }
}

}  // namespace igstudio
