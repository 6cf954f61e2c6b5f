#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio render [STATE] -o OUT.png`: one frame drawn off-screen (EGL, no display needed).
int runRenderCommand(const std::vector<std::string>& args);

}  // namespace igstudio
