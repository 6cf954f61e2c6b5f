#include <iostream>
#include <string>
#include <vector>

#include "app/app_module.hpp"
#include "app/info_command.hpp"

namespace {

constexpr const char* kUsage =
    "igstudio: an interactive computer-graphics teaching viewer\n"
    "\n"
    "usage:\n"
    "  igstudio [FILE]                      open the viewer; FILE (PLY, OBJ, STL, OFF, glTF)\n"
    "                                       becomes object 6\n"
    "  igstudio render [STATE] -o OUT.png   draw one frame off-screen (no window, no X)\n"
    "  igstudio export [STATE] -o OUT.ply|OUT.obj|OUT.stl [--ascii]\n"
    "                                       write the current object's mesh by suffix\n"
    "  igstudio info FILE                   describe a model file and time its loading\n"
    "  igstudio graph -o OUT.dot|OUT.svg|OUT.pdf\n"
    "                                       the hierarchical model's graph\n"
    "  igstudio --help | -h                 this text; igstudio COMMAND --help for one command\n"
    "  igstudio --version                   the version\n";

}  // namespace

// The launcher (app_module.hpp): what needs neither Qt nor OpenGL runs here.
int main(int argc, char** argv) {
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
    if (command == "info") {
        return igstudio::runInfoCommand(std::vector<std::string>(args.begin() + 1, args.end()));
    }
    return igstudio::runAppModule(argc, argv);
}
