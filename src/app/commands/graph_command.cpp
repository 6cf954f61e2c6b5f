#include "app/commands/graph_command.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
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
#include <iostream>
#include <optional>
#include <string_view>
#include <system_error>

#include "core/atomic_file.hpp"
#include "core/load_error.hpp"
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

// A pipe's two ends, closed when it goes out of scope.
class Pipe {
  public:
    Pipe() {
        if (::pipe2(ends_, O_CLOEXEC) != 0) {
            throw GraphFailure{std::string("cannot make a pipe for Graphviz: ") +
                               std::strerror(errno)};
        }
    }
    ~Pipe() {
        closeRead();
        closeWrite();
    }
    Pipe(const Pipe&) = delete;
    Pipe& operator=(const Pipe&) = delete;

    [[nodiscard]] int read() const { return ends_[0]; }
    [[nodiscard]] int write() const { return ends_[1]; }
    void closeRead() { closeEnd(0); }
    void closeWrite() { closeEnd(1); }

  private:
    void closeEnd(int which) {
        if (ends_[which] >= 0) {
            ::close(ends_[which]);
            ends_[which] = -1;
        }
    }
    int ends_[2] = {-1, -1};
};

// SIGPIPE ignored while it lives: a 'dot' that dies early makes write() fail with EPIPE
// instead of killing igstudio.
class IgnoredSigpipe {
  public:
    IgnoredSigpipe() {
        struct sigaction ignore {};
        ignore.sa_handler = SIG_IGN;
        ::sigaction(SIGPIPE, &ignore, &previous_);
    }
    ~IgnoredSigpipe() { ::sigaction(SIGPIPE, &previous_, nullptr); }
    IgnoredSigpipe(const IgnoredSigpipe&) = delete;
    IgnoredSigpipe& operator=(const IgnoredSigpipe&) = delete;

  private:
    struct sigaction previous_ {};
};

void writeAll(int fd, const std::string& bytes) {
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (wrote < 0 && errno == EINTR) {
            continue;
        }
        if (wrote < 0) {
            return;  // dot stopped reading; its exit status says why
        }
        done += static_cast<std::size_t>(wrote);
    }
}

std::string readAll(int fd) {
    std::string bytes;
    char block[65536];
    for (;;) {
        const ssize_t got = ::read(fd, block, sizeof(block));
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            return bytes;
        }
        bytes.append(block, static_cast<std::size_t>(got));
    }
}

// Runs Graphviz without a shell and without files of its own: the DOT text goes in on its
// standard input and the drawing comes back on its standard output, so the only file written
// is the destination, through writeFileAtomically.
std::string runDot(Format format, const std::string& dotText, const std::string& output) {
    std::string program = "dot";
    std::string type = graphvizType(format);
    char* argv[] = {program.data(), type.data(), nullptr};
    Pipe input;
    Pipe drawing;
    posix_spawn_file_actions_t actions;
    ::posix_spawn_file_actions_init(&actions);
    ::posix_spawn_file_actions_adddup2(&actions, input.read(), STDIN_FILENO);
    ::posix_spawn_file_actions_adddup2(&actions, drawing.write(), STDOUT_FILENO);
    posix_spawnattr_t attributes;
    ::posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGPIPE);
    ::posix_spawnattr_setsigdefault(&attributes, &defaults);
    ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    const IgnoredSigpipe ignored;
    pid_t pid = 0;
    const int spawned = ::posix_spawnp(&pid, "dot", &actions, &attributes, argv, environ);
    ::posix_spawn_file_actions_destroy(&actions);
    ::posix_spawnattr_destroy(&attributes);
    if (spawned != 0) {
        throw GraphFailure{std::string("cannot run Graphviz 'dot' (is graphviz installed?): ") +
                           std::strerror(spawned)};
    }
    input.closeRead();
    drawing.closeWrite();
    // dot reads the whole graph before it draws, so writing all of it first cannot deadlock.
    writeAll(input.write(), dotText);
    input.closeWrite();
    std::string drawn = readAll(drawing.read());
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
    if (options.format == Format::dot) {
        writeFileAtomically(options.output, dot);
        return;
    }
    writeFileAtomically(options.output, runDot(options.format, dot, options.output));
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
    } catch (const LoadError& error) {
        std::cerr << "igstudio: " << error.what() << "\n";
        return 1;
    } catch (const std::exception& error) {
        std::cerr << "igstudio: graph: " << error.what() << "\n";
        return 1;
    }
}

}  // namespace igstudio
