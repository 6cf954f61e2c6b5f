#include "app/graph_command.hpp"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string_view>
#include <system_error>

#include "core/primitives.hpp"
#include "scene/crane/crane.hpp"
#include "scene/primitive_meshes.hpp"

extern char** environ;

namespace igstudio {
namespace {

namespace fs = std::filesystem;

constexpr const char* kUsage =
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

enum class Format { dot, svg, pdf, png };

struct Options {
    std::string output;
    Format format = Format::dot;
};

// Thrown for a bad command line (exit 2) and for a failure to do the work (exit 1).
struct BadCommandLine {
    std::string message;
};
struct GraphFailure {
    std::string message;
};

std::optional<Format> formatOf(const std::string& path) {
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".dot" || extension == ".gv") {
        return Format::dot;
    }
    if (extension == ".svg") {
        return Format::svg;
    }
    if (extension == ".pdf") {
        return Format::pdf;
    }
    if (extension == ".png") {
        return Format::png;
    }
    return std::nullopt;
}

const char* graphvizType(Format format) {
    switch (format) {
        case Format::svg:
            return "-Tsvg";
        case Format::pdf:
            return "-Tpdf";
        case Format::png:
            return "-Tpng";
        case Format::dot:
            break;
    }
    return "-Tdot";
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
        return {*output, Format::dot};
    }
    const std::optional<Format> format = formatOf(*output);
    if (!format) {
        throw BadCommandLine{"cannot tell the format of '" + *output +
                             "': use .dot, .gv, .svg, .pdf or .png"};
    }
    return {*output, *format};
}

// A file made with mkstemps and removed again unless it was renamed into place.
class TempFile {
  public:
    // `purpose` names the file the caller is making, for the error message.
    TempFile(const fs::path& directory, const std::string& stem, const std::string& suffix,
             const std::string& purpose) {
        std::string pattern = (directory / (stem + "XXXXXX" + suffix)).string();
        const int fd = ::mkstemps(pattern.data(), static_cast<int>(suffix.size()));
        if (fd < 0) {
            throw GraphFailure{"cannot write " + purpose + ": " + std::strerror(errno)};
        }
        ::close(fd);
        path_ = pattern;
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() {
        if (!path_.empty()) {
            std::error_code ignored;
            fs::remove(path_, ignored);
        }
    }

    [[nodiscard]] const std::string& path() const { return path_; }

    // mkstemps makes the file private; a finished output gets the usual umask-based mode.
    void renameTo(const std::string& destination) {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::chmod(path_.c_str(), 0666 & ~mask);
        std::error_code error;
        fs::rename(path_, destination, error);
        if (error) {
            throw GraphFailure{"cannot write " + destination + ": " + error.message()};
        }
        path_.clear();
    }

  private:
    std::string path_;
};

void writeText(const std::string& path, const std::string& text) {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << text;
    file.close();
    if (!file) {
        throw GraphFailure{"cannot write " + path};
    }
}

// Runs Graphviz without a shell: the file names travel as separate argv entries.
void runDot(Format format, const std::string& input, const std::string& output) {
    std::string program = "dot";
    std::string type = graphvizType(format);
    std::string outputOption = "-o" + output;
    std::string inputCopy = input;
    char* argv[] = {program.data(), type.data(), outputOption.data(), inputCopy.data(), nullptr};
    pid_t pid = 0;
    const int spawned = ::posix_spawnp(&pid, "dot", nullptr, nullptr, argv, environ);
    if (spawned != 0) {
        throw GraphFailure{std::string("cannot run Graphviz 'dot' (is graphviz installed?): ") +
                           std::strerror(spawned)};
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            throw GraphFailure{std::string("lost track of Graphviz 'dot': ") +
                               std::strerror(errno)};
        }
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
        throw GraphFailure{"cannot run Graphviz 'dot' (is graphviz installed?)"};
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw GraphFailure{"Graphviz 'dot' failed while making " + output};
    }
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
    std::error_code error;
    const fs::path destination = fs::absolute(options.output, error);
    if (error) {
        throw GraphFailure{"cannot write " + options.output + ": " + error.message()};
    }
    const fs::path directory = destination.parent_path();
    std::string hidden(".");
    hidden += destination.filename().string();
    hidden += '.';
    // Written next to the destination and renamed over it, so a failure never leaves a
    // half-written file behind.
    TempFile staged(directory, hidden, destination.extension().string(), options.output);
    if (options.format == Format::dot) {
        writeText(staged.path(), dot);
    } else {
        TempFile source(fs::absolute(fs::temp_directory_path(error), error), "igstudio-graph-",
                        ".dot", "a temporary file");
        writeText(source.path(), dot);
        runDot(options.format, source.path(), staged.path());
    }
    staged.renameTo(destination.string());
}

}  // namespace

int runGraphCommand(const std::vector<std::string>& args) {
    if (std::any_of(args.begin(), args.end(),
                    [](const std::string& arg) { return arg == "-h" || arg == "--help"; })) {
        std::cout << kUsage;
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
    } catch (const std::exception& error) {
        std::cerr << "igstudio: graph: " << error.what() << "\n";
        return 1;
    }
}

}  // namespace igstudio
