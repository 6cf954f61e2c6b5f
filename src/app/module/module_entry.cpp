// The one symbol of the igstudio-app module, looked up by the igstudio program by this name
// (kAppModuleEntry in launcher/app_module.hpp).
#include "app/module/commands.hpp"

extern "C" __attribute__((visibility("default"))) int igstudio_run_qt_commands(int argc,
                                                                               char** argv) {
    return igstudio::runQtCommands(argc, argv);
}
