#include "app/commands/graph_command.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "app/io/child_process.hpp"
#include "core/atomic_file.hpp"
#include "core/formats/output_formats.hpp"
#include "core/primitives.hpp"
#include "core/write_error.hpp"
#include "scene/crane/crane.hpp"
#include "scene/primitive_meshes.hpp"

namespace igstudio {
namespace {

constexpr const char* kGraphUsage =
    "usage: igstudio graph -o OUT.dot|OUT.svg|OUT.pdf\n"
    "\n"
    "Writes the graph of the hierarchical model (object 7, the tower crane), made from the\n"
    "model itself: every node, its transforms in order, its mesh, and which degree of freedom\n"
    "(DOF 1..3) drives which transform.\n"
    "\n"
    "  -o, --output FILE  the format follows the extension: .dot or .gv (Graphviz text),\n"
    "                     .svg, .pdf or .png (rendered by Graphviz 'dot', found on PATH);\n"
    "                     '-' writes the DOT text to standard output\n"
    "  -h, --help         show this help\n";

struct Options {
    std::string output;
    // One of the graph's writers in kOutputFormats: the DOT text, or a drawing by Graphviz.
    OutputWriter writer = OutputWriter::DotText;
};

// Thrown for a bad command line (exit 2) and for a failure to do the work (exit 1).
struct BadCommandLine {
    std::string message;
};
struct GraphFailure {
    std::string message;
};

// dot's output format option for a drawing writer.
const char* graphvizType(OutputWriter writer) {
    switch (writer) {
        case OutputWriter::GraphvizSvg:
            return "-Tsvg";
        case OutputWriter::GraphvizPdf:
            return "-Tpdf";
        case OutputWriter::GraphvizPng:
            return "-Tpng";
        default:
            return "-Tdot";
    }
}

Options parse(const std::vector<std::string>& args) {
    std::optional<std::string> output;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "-o" || arg == "--output") {
            if (i + 1 >= args.size()) {
                throw BadCommandLine{"option " + arg + " needs a file name"};
            }
            if (output) {
                throw BadCommandLine{"only one output file, please"};
            }
            output = args[++i];
        } else if (arg.size() > 1 && arg[0] == '-') {
            throw BadCommandLine{"unknown option '" + arg + "'"};
        } else {
            throw BadCommandLine{"unexpected argument '" + arg + "'"};
        }
    }
    if (!output || output->empty()) {
        throw BadCommandLine{"missing -o OUT.dot|OUT.svg|OUT.pdf"};
    }
    if (*output == "-") {
        return {*output, OutputWriter::DotText};
    }
    const std::optional<OutputFormat> format = outputFormatOf(*output, OutputCommand::Graph);
    if (!format) {
        throw BadCommandLine{"cannot tell the format of '" + *output + "': use " +
                             outputSuffixList(OutputCommand::Graph, " or ")};
    }
    return {*output, format->writer};
}

// Runs Graphviz without a shell and without files of its own: the DOT text goes in on its
// standard input and the drawing comes back on its standard output, so the only file written
// is the destination, through writeFileAtomically.
std::string runDot(OutputWriter writer, const std::string& dotText, const std::string& output) {
    std::optional<ChildProcess> dot;
    try {
        dot.emplace(std::vector<std::string>{"dot", graphvizType(writer)}, true);
    } catch (const std::system_error& error) {
        throw GraphFailure{std::string("cannot run Graphviz 'dot' (is graphviz installed?): ") +
                           error.code().message()};
    }
    // dot reads the whole graph before it draws, so writing all of it first cannot deadlock;
    // a dot that stopped reading says why through its exit status.
    static_cast<void>(dot->write(dotText.data(), dotText.size()));
    dot->closeInput();
    std::string drawn = dot->readOutput();
    const int status = dot->wait();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
        throw GraphFailure{"cannot run Graphviz 'dot' (is graphviz installed?)"};
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw GraphFailure{"Graphviz 'dot' failed while making " + output};
    }
    return drawn;
}

void writeGraph(const Options& options) {
    const Crane crane(makePrimitiveMeshes());
    const std::string dot = crane.toDot();
    if (options.output == "-") {
        std::cout << dot << std::flush;
        if (!std::cout) {
            throw GraphFailure{"cannot write to standard output"};
        }
        return;
    }
    if (options.writer == OutputWriter::DotText) {
        writeFileAtomically(options.output, dot);
        return;
    }
    writeFileAtomically(options.output, runDot(options.writer, dot, options.output));
}

}  // namespace

int runGraphCommand(const std::vector<std::string>& args) {
    if (std::any_of(args.begin(), args.end(),
                    [](const std::string& arg) { return arg == "-h" || arg == "--help"; })) {
        std::cout << kGraphUsage;
        return 0;
    }
    try {
        writeGraph(parse(args));
        return 0;
    } catch (const BadCommandLine& error) {
        std::cerr << "igstudio: graph: " << error.message << "\n"
                  << "Try 'igstudio graph --help'.\n";
        return 2;
    } catch (const GraphFailure& error) {
        std::cerr << "igstudio: " << error.message << "\n";
        return 1;
    } catch (const WriteError& error) {
        std::cerr << "igstudio: " << error.what() << "\n";
        return 1;
    } catch (const std::exception& error) {
        std::cerr << "igstudio: graph: " << error.what() << "\n";
        return 1;
    }
}

}  // namespace igstudio
