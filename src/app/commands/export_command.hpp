#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio export [STATE] -o OUT.ply [--ascii]`: the current object's mesh in world space.
int runExportCommand(const std::vector<std::string>& args);

}  // namespace igstudio
