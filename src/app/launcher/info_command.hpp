#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio info FILE.ply`: describes a PLY file and times its loading. `args` are the words
// after "info". Returns the process exit status: 0 done, 1 bad input, 2 usage error.
int runInfoCommand(const std::vector<std::string>& args);

}  // namespace igstudio
