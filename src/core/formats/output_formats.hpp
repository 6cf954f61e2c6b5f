#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace igstudio {

// The command line's command that writes a format.
enum class OutputCommand { Export, Render, Record, Graph, Compare };

// Which writer makes the file: each command switches over its own.
enum class OutputWriter {
    Ply,
    Obj,
    Stl,
    Png,
    Mp4,
    Webm,
    Gif,
    PngSequence,
    DotText,
    GraphvizSvg,
    GraphvizPdf,
    GraphvizPng
};

struct OutputFormat {
    std::string_view suffix;  // lower case, with the dot
    OutputCommand command;
    OutputWriter writer;
};

// Every file format igstudio writes, by suffix: the one list `export`, `record` and `graph`
// pick their writer from (`render` and `compare` write what Qt's image writers know; .png is
// the one they are made for), and that the fault tests go through, so that a format is fault-tested
// the day it is added. A PNG sequence is a name holding %d (or %0Nd) and ending in .png.
inline constexpr std::array<OutputFormat, 14> kOutputFormats = {{
    {".ply", OutputCommand::Export, OutputWriter::Ply},
    {".obj", OutputCommand::Export, OutputWriter::Obj},
    {".stl", OutputCommand::Export, OutputWriter::Stl},
    {".png", OutputCommand::Render, OutputWriter::Png},
    {".mp4", OutputCommand::Record, OutputWriter::Mp4},
    {".webm", OutputCommand::Record, OutputWriter::Webm},
    {".gif", OutputCommand::Record, OutputWriter::Gif},
    {".png", OutputCommand::Record, OutputWriter::PngSequence},
    {".dot", OutputCommand::Graph, OutputWriter::DotText},
    {".gv", OutputCommand::Graph, OutputWriter::DotText},
    {".svg", OutputCommand::Graph, OutputWriter::GraphvizSvg},
    {".pdf", OutputCommand::Graph, OutputWriter::GraphvizPdf},
    {".png", OutputCommand::Graph, OutputWriter::GraphvizPng},
    {".png", OutputCommand::Compare, OutputWriter::Png},  // the heat map
}};

// The format `command` writes for `path`, by its suffix in either case; nullopt for a suffix
// the command does not write.
[[nodiscard]] std::optional<OutputFormat> outputFormatOf(std::string_view path,
                                                         OutputCommand command);

// The suffixes `command` writes, in the table's order, each once: ".ply, .obj, .stl", or with
// `last` before the last one: ".ply, .obj or .stl".
[[nodiscard]] std::string outputSuffixList(OutputCommand command, std::string_view last = ", ");

}  // namespace igstudio
