#include "core/formats/text_scanner.hpp"

#include <charconv>
#include <cmath>

namespace igstudio {

std::string describeWord(std::string_view word) {
    if (word.empty()) {
        return "the end of the file";
    }
    // Appended piece by piece: operator+ on short literals trips a GCC 12 -Wrestrict false
    // positive. Bytes that are no printable ascii are shown as \xNN (a binary file's start would
    // otherwise write control characters to the terminal), and a long word is cut.
    constexpr std::size_t kShown = 40;
    constexpr char kDigits[] = "0123456789abcdef";
    std::string text = "'";
    for (const char c : word.substr(0, kShown)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte >= 0x7F) {
            text.append("\\x").append(1, kDigits[byte >> 4U]).append(1, kDigits[byte & 0xFU]);
        } else {
            text.append(1, c);
        }
    }
    text.append(word.size() > kShown ? "'..." : "'");
    return text;
}

void TextScanner::skipSpace(bool stopAtLineEnd) {
    while (position_ < bytes_.size()) {
        const char c = bytes_[position_];
        if (c == '\n') {
            if (stopAtLineEnd) {
                return;
            }
            ++line_;
        } else if (hashComments_ && c == '#') {
            while (position_ < bytes_.size() && bytes_[position_] != '\n') {
                ++position_;
            }
            continue;
        } else if (c != ' ' && c != '\t' && c != '\r' && c != '\f' && c != '\v') {
            return;
        }
        ++position_;
    }
}

std::string_view TextScanner::next() {
    skipSpace(false);
    return nextOnLine();
}

std::string_view TextScanner::nextOnLine() {
    skipSpace(true);
    const std::size_t start = position_;
    while (position_ < bytes_.size()) {
        const char c = bytes_[position_];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' ||
            (hashComments_ && c == '#')) {
            break;
        }
        ++position_;
    }
    return {bytes_.data() + start, position_ - start};
}

float TextScanner::nextFloat(const char* what) {
    const std::string_view word = next();
    float value = 0.0F;
    const char* begin = word.data();
    if (!word.empty() && *begin == '+') {
        ++begin;
    }
    const auto [end, error] = std::from_chars(begin, word.data() + word.size(), value);
    if (word.empty() || error != std::errc() || end != word.data() + word.size() ||
        !std::isfinite(value)) {
        fail(std::string("expected ") + what + " (a finite number), found " + describeWord(word));
    }
    return value;
}

std::int64_t TextScanner::nextInteger(const char* what) {
    const std::string_view word = next();
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (word.empty() || error != std::errc() || end != word.data() + word.size()) {
        fail(std::string("expected ") + what + " (a whole number), found " + describeWord(word));
    }
    return value;
}

void TextScanner::fail(const std::string& message) const {
    throw LoadError(source_ + ": line " + std::to_string(line_) + ": " + message);
}

}  // namespace igstudio
