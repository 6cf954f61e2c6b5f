#include "core/formats/output_formats.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace igstudio {

std::optional<OutputFormat> outputFormatOf(std::string_view path, OutputCommand command) {
    for (const OutputFormat& format : kOutputFormats) {
        const std::string_view suffix = format.suffix;
        if (format.command == command && path.size() > suffix.size() &&
            std::equal(
                suffix.begin(), suffix.end(), path.end() - suffix.size(),
                [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); })) {
            return format;
        }
    }
    return std::nullopt;
}

std::string outputSuffixList(OutputCommand command, std::string_view last) {
    std::vector<std::string_view> suffixes;
    for (const OutputFormat& format : kOutputFormats) {
        if (format.command == command &&
            std::find(suffixes.begin(), suffixes.end(), format.suffix) == suffixes.end()) {
            suffixes.push_back(format.suffix);
        }
    }
    std::string list;
    for (std::size_t i = 0; i < suffixes.size(); ++i) {
        if (i > 0) {
            list += i + 1 == suffixes.size() ? last : std::string_view(", ");
        }
        list += suffixes[i];
    }
    return list;
}

}  // namespace igstudio
