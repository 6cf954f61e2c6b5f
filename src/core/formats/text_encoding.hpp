#pragma once

#include <span>
#include <string>
#include <vector>

namespace igstudio {

// What a text file's first bytes say of its encoding. Windows editors save UTF-8 with a mark
// (EF BB BF), and "Unicode" as UTF-16 with one (FF FE little endian, FE FF big endian).
enum class ByteOrderMark { None, Utf8, Utf16LittleEndian, Utf16BigEndian };

[[nodiscard]] ByteOrderMark byteOrderMarkOf(std::span<const char> bytes);

// "UTF-8", "UTF-16 little endian", "UTF-16 big endian" (empty for None).
[[nodiscard]] std::string encodingName(ByteOrderMark mark);

// Whether `bytes` hold a byte no text file has (NUL, a control character but the blanks and
// line ends): binary data.
[[nodiscard]] bool holdsControlBytes(std::span<const char> bytes);

// "binary data (its first bytes: 00 05 16 07 00 02 00 00)": the first 8 bytes in hex.
[[nodiscard]] std::string describeBinaryStart(std::span<const char> bytes);

// A text file's bytes as UTF-8 without its byte-order mark, for the text readers, which read
// ascii keywords and numbers: the bytes after a UTF-8 mark as they are, UTF-16 converted (the
// line ends stay where they were, so the readers' line numbers are the file's). Throws LoadError
// "SOURCE: byte N: ..." where UTF-16 is broken (an odd byte at the end, a lone surrogate).
class Utf8Text {
  public:
    Utf8Text(std::span<const char> bytes, const std::string& source);
    Utf8Text(const Utf8Text&) = delete;
    Utf8Text& operator=(const Utf8Text&) = delete;

    [[nodiscard]] std::span<const char> bytes() const { return text_; }

  private:
    std::vector<char> converted_;
    std::span<const char> text_;
};

}  // namespace igstudio
