#include "app/commands/export_formats.hpp"

#include "core/formats/output_formats.hpp"

namespace igstudio {

std::optional<std::string_view> exportSuffixOf(std::string_view path) {
    const std::optional<OutputFormat> format = outputFormatOf(path, OutputCommand::Export);
    return format ? std::optional(format->suffix) : std::nullopt;
}

std::string unknownExportSuffixMessage(std::string_view path) {
    return "cannot export to '" + std::string(path) +
           "': its suffix is not one igstudio writes (known: " +
           outputSuffixList(OutputCommand::Export) + ")";
}

}  // namespace igstudio
