#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio [FILE.ply]`: the interactive viewer window. Needs a display; without one it says so
// and returns 2 before Qt is started.
int runViewerApp(int argc, char** argv, const std::vector<std::string>& args);

// Whether a display server is reachable for a window (DISPLAY or WAYLAND_DISPLAY is set and the
// Qt platform, if forced, is one that can show an OpenGL window).
[[nodiscard]] bool displayAvailable();

// The OpenGL 3.3 core format every window asks for; must be set before the QApplication exists.
void requestCoreProfile();

}  // namespace igstudio
