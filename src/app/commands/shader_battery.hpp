#pragma once

#include <string>
#include <vector>

#include "app/commands/state_options.hpp"

namespace igstudio {

// One state of compare's battery: the line that describes it (STATE options and --keys, as on
// the command line) and the options it parses into.
struct BatteryState {
    std::string line;
    StateOptions options;
};

// The states `compare --shader F.frag` draws when the command line gives no STATE: chosen so
// that every input of the shader's header changes some picture (see docs/your-own-shader.md).
// `commandLine` gives what every state shares: the size, the API, the texture and the shaders,
// and --no-axes, --background-color, --up and --crease where a state line does not set them.
// The course model's state is left out, with a warning on stderr, where its file is missing.
[[nodiscard]] std::vector<BatteryState> defaultBattery(const StateOptions& commandLine);

// The states of a --states FILE: one line each, blank lines and lines starting with '#'
// skipped. Throws UsageError naming the file and line for a line that does not parse or sets
// what the command line gives (--size, --gles, --texture, --shader, -o...), and for a file
// that cannot be read or holds no state.
[[nodiscard]] std::vector<BatteryState> readBattery(const std::string& file,
                                                    const StateOptions& commandLine);

// The words of a state line: split at spaces, a double-quoted part being one word without its
// quotes (--keys "5 F8 j"). Throws UsageError for an unclosed quote.
[[nodiscard]] std::vector<std::string> stateLineWords(const std::string& line);

}  // namespace igstudio
