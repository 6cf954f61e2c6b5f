#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace igstudio {

// One replayable user event, as the viewer receives it from the window or from `--keys`.
struct InputEvent {
    enum class Kind { Key, Drag, Pan, Wheel, Pick, Inspect, Wait };
    Kind kind = Kind::Key;
    std::string key;      // Kind::Key: canonical key name
    double x = 0.0;       // Drag, Pan: dx in pixels; Pick, Inspect: pixel x (top-left)
    double y = 0.0;       // Drag, Pan: dy in pixels; Pick, Inspect: pixel y
    double amount = 0.0;  // Wheel: notches (positive = closer); Wait: seconds
};

// Parses the `--keys` token list ("p F2 drag:10,-4 pan:5,8 wheel:2 pick:400,300
// inspect:400,300 wait:1.5").
// Throws std::invalid_argument naming the first token it cannot read.
[[nodiscard]] std::vector<InputEvent> parseInputEvents(std::string_view tokens);

}  // namespace igstudio
