#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "app/launcher/app_module.hpp"
#include "app/launcher/huge_page_malloc.hpp"
#include "app/launcher/info_command.hpp"

namespace {

constexpr const char* kUsage =
    "igstudio: an interactive computer-graphics teaching viewer\n"
    "\n"
    "usage:\n"
    "  igstudio [FILE]                      open the viewer; FILE (PLY, OBJ, STL, OFF, glTF)\n"
    "                                       becomes object 6, shown lit, light 1 off;\n"
    "                                       --shader F.frag [--vertex-shader F.vert] your\n"
    "                                       GLSL for the lit styles, --watch reload on change,\n"
    "                                       --gles draw through OpenGL ES 3.0\n"
    "  igstudio render [STATE] -o OUT.png   draw one frame off-screen (no window, no X)\n"
    "  igstudio record [STATE] -o OUT       the state's animation as OUT.mp4|.webm|.gif or a PNG\n"
    "                                       sequence (OUT with %04d); --seconds S --fps F\n"
    "                                       --turntable\n"
    "  igstudio export [STATE] -o OUT.ply|OUT.obj|OUT.stl [--ascii]\n"
    "                                       write the current object's mesh by suffix\n"
    "  igstudio compare --shader F.frag [STATE | --states FILE] [--tolerance N] [-o DIFF.png]\n"
    "                                       your shader against the built-in lighting, in a\n"
    "                                       battery of states without a STATE: the first\n"
    "                                       failing state, its difference and worst pixel,\n"
    "                                       the mistake named; exit 0 within the tolerance\n"
    "  igstudio grade DIR [-o report.html] [--csv grades.csv]\n"
    "                                       compare every submission in DIR: a line each,\n"
    "                                       an HTML report with pictures, a CSV\n"
    "  igstudio shader-template             print the header your shader gets (its inputs)\n"
    "  igstudio info FILE                   describe a model file and time its loading\n"
    "  igstudio graph -o OUT.dot|OUT.svg|OUT.pdf\n"
    "                                       the hierarchical model's graph\n"
    "  igstudio --help | -h                 this text; igstudio COMMAND --help for one command\n"
    "  igstudio --version                   the version\n";

}  // namespace

// The launcher (app_module.hpp): what needs neither Qt nor OpenGL runs here.
int main(int argc, char** argv) {
    // A file size limit (ulimit -f) then makes write() fail with EFBIG, which every writer
    // reports as "FILE: cannot write: File too large", instead of killing the process.
    std::signal(SIGXFSZ, SIG_IGN);
    const std::vector<std::string> args(argv + 1, argv + argc);
    const std::string command = args.empty() ? std::string() : args.front();
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsage;
        return 0;
    }
    if (command == "--version") {
        std::cout << "igstudio " << IGSTUDIO_VERSION << "\n";
        return 0;
    }
    // The window's own options go on to the module.
    const bool windowOption = command == "--shader" || command == "--vertex-shader" ||
                              command == "--watch" || command == "--gles";
    if (command.starts_with("-") && !windowOption) {
        std::cerr << "igstudio: unknown option '" << command << "' (see igstudio --help)\n"
                  << kUsage;
        return 2;
    }
    if (command == "info") {
        return igstudio::runInfoCommand(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    // The commands that draw: before the module (Qt, Mesa) is loaded.
    igstudio::restartWithHugePageMalloc(argv);
    return igstudio::runAppModule(argc, argv);
}
