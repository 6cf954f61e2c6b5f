#include "app/commands/export_formats.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace igstudio {

std::span<const std::string_view> exportSuffixes() {
    static constexpr std::array<std::string_view, 3> kSuffixes = {".ply", ".obj", ".stl"};
    return kSuffixes;
}

std::optional<std::string_view> exportSuffixOf(std::string_view path) {
    for (const std::string_view suffix : exportSuffixes()) {
        if (path.size() > suffix.size() &&
            std::equal(
                suffix.begin(), suffix.end(), path.end() - suffix.size(),
                [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); })) {
            return suffix;
        }
    }
    return std::nullopt;
}

std::string unknownExportSuffixMessage(std::string_view path) {
    std::string known;
    for (const std::string_view suffix : exportSuffixes()) {
        known += (known.empty() ? "" : ", ") + std::string(suffix);
    }
    return "cannot export to '" + std::string(path) +
           "': its suffix is not one igstudio writes (known: " + known + ")";
}

}  // namespace igstudio
