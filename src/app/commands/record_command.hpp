#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio record [STATE] -o OUT [--seconds S] [--fps F] [--turntable]`: the state's
// animation as a video or a PNG sequence. Returns the exit status.
int runRecordCommand(const std::vector<std::string>& args);

}  // namespace igstudio
