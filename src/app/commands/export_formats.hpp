#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace igstudio {

// The file suffixes `igstudio export` writes, lower case with the dot, in the order messages
// list them. A new format adds its suffix here and its writer where export picks one.
[[nodiscard]] std::span<const std::string_view> exportSuffixes();

// The known suffix `path` ends with, in either case; nullopt for any other file name.
[[nodiscard]] std::optional<std::string_view> exportSuffixOf(std::string_view path);

// "'out.png' has no suffix igstudio can export: use .ply" (or the list of them).
[[nodiscard]] std::string unknownExportSuffixMessage(std::string_view path);

}  // namespace igstudio
