#pragma once

namespace igstudio {

// Every command that needs Qt or OpenGL (render, export, graph, the viewer), dispatched on
// argv[1] as main() would. It lives in the igstudio-app module that the igstudio program
// loads only for them (launcher/app_module.hpp).
int runQtCommands(int argc, char** argv);

}  // namespace igstudio
