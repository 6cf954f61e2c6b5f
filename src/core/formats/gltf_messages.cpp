#include "core/formats/gltf_messages.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

#include "core/formats/text_scanner.hpp"

namespace igstudio {
namespace {

std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) {
        line.pop_back();
    }
    return line;
}

// The number after `label` in `text` ("line 3" in "... at line 3, column 7: ..."), or 0.
std::size_t numberAfter(std::string_view text, std::string_view label) {
    const std::size_t at = text.find(label);
    std::size_t value = 0;
    if (at != std::string_view::npos) {
        const char* begin = text.data() + at + label.size();
        std::from_chars(begin, text.data() + text.size(), value);
    }
    return value;
}

// tinygltf's JSON parser (nlohmann's) says "[json.exception.parse_error.101] parse error at line
// L, column C: syntax error while parsing value - ...", C being the column of the last
// character it read: the one that is wrong, or the end of the text (a NUL byte is an end to it,
// not to the file).
std::optional<std::string> syntaxError(const GltfJson& json, const std::string& error) {
    if (json.text.empty()) {
        return "the file is empty";
    }
    if (error.find("parse_error") == std::string::npos) {
        return std::nullopt;
    }
    const std::size_t line = numberAfter(error, "at line ");
    const std::size_t column = numberAfter(error, ", column ");
    const std::string_view text(json.text.data(), json.text.size());
    std::size_t lineStart = 0;
    for (std::size_t l = 1; l < line && lineStart != std::string_view::npos; ++l) {
        lineStart = text.find('\n', lineStart);
        lineStart = lineStart == std::string_view::npos ? lineStart : lineStart + 1;
    }
    if (line == 0 || column == 0 || lineStart == std::string_view::npos) {
        return std::nullopt;
    }
    const std::size_t at = std::min(lineStart + column - 1, text.size());
    std::string where = "line " + std::to_string(line) + ", column " + std::to_string(column);
    if (json.inGlb) {
        where = "byte " + std::to_string(20 + at) + " (" + where + " of the JSON chunk)";
    }
    if (at >= text.size()) {
        return where + ": the JSON ends before it is complete";
    }
    const std::size_t lineEnd = std::min(text.find('\n', lineStart), text.size());
    return where + ": not valid JSON at " + describeWord(text.substr(at, 1)) + " (the line reads " +
           describeWord(text.substr(lineStart, lineEnd - lineStart)) + ")";
}

// tinygltf's words for a buffer file ("File not found : NAME", "File size mismatch : PATH,
// requestedBytes N, but got M", "File is empty : PATH") about the buffer it failed on.
std::optional<std::string> bufferFileError(const std::string& error,
                                           const std::filesystem::path& folder,
                                           std::size_t buffer) {
    const std::string line = firstLine(error);
    const std::string what = "buffers[" + std::to_string(buffer) + "]: its file ";
    constexpr std::string_view kNotFound = "File not found : ";
    constexpr std::string_view kEmpty = "File is empty : ";
    constexpr std::string_view kSize = "File size mismatch : ";
    if (line.starts_with(kNotFound)) {
        const std::string name = line.substr(kNotFound.size());
        return what + "'" + name + "' is not there (looked for at " + (folder / name).string() +
               ")";
    }
    if (line.starts_with(kEmpty)) {
        return what + line.substr(kEmpty.size()) + " is empty";
    }
    if (line.starts_with(kSize)) {
        const std::string rest = line.substr(kSize.size());
        return what + rest.substr(0, rest.find(", requestedBytes")) + " is " +
               std::to_string(numberAfter(rest, "but got ")) + " bytes, but its byteLength is " +
               std::to_string(numberAfter(rest, "requestedBytes "));
    }
    return std::nullopt;
}

}  // namespace

std::string gltfFailure(const GltfJson& json, const std::filesystem::path& folder,
                        const std::string& source, const std::string& loaderError,
                        std::size_t buffersRead) {
    if (const std::optional<std::string> syntax = syntaxError(json, loaderError)) {
        return source + ": " + *syntax;
    }
    if (const std::optional<std::string> buffer =
            bufferFileError(loaderError, folder, buffersRead)) {
        return source + ": " + *buffer;
    }
    return source + ": not a glTF 2.0 file igstudio can read: " +
           (loaderError.empty() ? std::string("the loader gave no reason")
                                : firstLine(loaderError));
}

std::string gltfWarning(const std::string& loaderWarning, const std::filesystem::path& folder,
                        const std::string& source) {
    const std::string line = firstLine(loaderWarning);
    constexpr std::string_view kNotFound = "File not found : ";
    if (line.starts_with(kNotFound)) {
        const std::string name = line.substr(kNotFound.size());
        return source + ": the image file '" + name + "' is not there (looked for at " +
               (folder / name).string() + ")";
    }
    return source + ": " + line;
}

}  // namespace igstudio
