#pragma once

#include <filesystem>

namespace igstudio {

// The igstudio program is a small launcher: `info`, `--help` and `--version` run in it, and
// everything that needs Qt or OpenGL lives in the igstudio-app module, loaded only when one of
// those commands runs. Loading Qt's fifty libraries costs about 40 ms of CPU here, half of what
// reading a 76 MB binary PLY takes, and `igstudio info` is timed as a whole process.
inline constexpr const char* kAppModuleName = "igstudio-app.so";
inline constexpr const char* kAppModuleEntry = "igstudio_run_qt_commands";

// Where the module is looked for: next to the program (the build tree), then in
// ../lib/igstudio/ from it (an installed tree).
[[nodiscard]] std::filesystem::path findAppModule(const std::filesystem::path& program);

// Loads the module and runs its entry on argc/argv; without it, says which files were tried
// and returns 2.
int runAppModule(int argc, char** argv);

}  // namespace igstudio
