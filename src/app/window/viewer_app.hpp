#pragma once

#include <QString>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "app/io/model_loading.hpp"
#include "render/gl_api.hpp"

namespace igstudio {

class MainWindow;

// `igstudio [FILE.ply]`: the interactive viewer window. Needs a display; without one it says so
// and returns 2 before Qt is started.
int runViewerApp(int argc, char** argv, const std::vector<std::string>& args);

// Whether a display server is reachable for a window (DISPLAY or WAYLAND_DISPLAY is set and the
// Qt platform, if forced, is one that can show an OpenGL window).
[[nodiscard]] bool displayAvailable();

// Shows `window` on `modelFile`, whose `loading` (loadViewerModelInBackground) was started
// before Qt so that the file is read while the window and its GL context start; without a
// file, on the model opened last (not shown). Returns what openModel returns.
QString showWithModel(MainWindow& window, const std::optional<std::string>& modelFile,
                      std::future<LoadedModel> loading);

// The format every window asks for, OpenGL 3.3 core or OpenGL ES 3.0 (--gles); must be set
// before the QApplication exists.
void requestContext(GlApi api);

}  // namespace igstudio
