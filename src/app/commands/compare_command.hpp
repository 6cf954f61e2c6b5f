#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio compare --shader F.frag [STATE] [--tolerance N] [-o DIFF.png]`: the state drawn
// with the user's shader and with the built-in lighting, and how the two pictures differ.
// Exit status 0 within the tolerance, 1 beyond it (or on bad input), 2 on a usage error.
int runCompareCommand(const std::vector<std::string>& args);

}  // namespace igstudio
