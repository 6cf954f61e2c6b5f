#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/load_error.hpp"

namespace igstudio {

// Whitespace-separated words of a text file with the line each is on, for the small text
// readers (STL ascii, OFF); '#' starts a comment to the end of the line when `hashComments`.
// "'word'", or "the end of the file" for an empty word: what a message says was found.
[[nodiscard]] std::string describeWord(std::string_view word);

class TextScanner {
  public:
    TextScanner(std::span<const char> bytes, std::string source, bool hashComments)
        : bytes_(bytes), source_(std::move(source)), hashComments_(hashComments) {}

    // The next word, or an empty view at the end of the text.
    std::string_view next();
    // The next word, which must be on the same line as the previous one; empty at a line end.
    std::string_view nextOnLine();
    // The next word as a number; throws LoadError naming `what` and the line.
    float nextFloat(const char* what);
    std::int64_t nextInteger(const char* what);

    [[nodiscard]] std::uint64_t line() const { return line_; }
    [[nodiscard]] std::size_t remainingBytes() const { return bytes_.size() - position_; }
    [[noreturn]] void fail(const std::string& message) const;

  private:
    void skipSpace(bool stopAtLineEnd);

    std::span<const char> bytes_;
    std::string source_;
    bool hashComments_;
    std::size_t position_ = 0;
    std::uint64_t line_ = 1;
};

}  // namespace igstudio
