#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace igstudio {

// The suffixes `igstudio export` writes are those of kOutputFormats
// (core/formats/output_formats.hpp), whose writers writeMeshFile picks from.

// The known suffix `path` ends with, in either case; nullopt for any other file name.
[[nodiscard]] std::optional<std::string_view> exportSuffixOf(std::string_view path);

// "'out.png' has no suffix igstudio can export: use .ply" (or the list of them).
[[nodiscard]] std::string unknownExportSuffixMessage(std::string_view path);

}  // namespace igstudio
