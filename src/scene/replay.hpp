#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <vector>

#include "scene/input_event.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// Runs the pick pass for a frame at a pixel (origin top-left); supplied by whoever owns a GPU.
using PickFunction = std::function<std::optional<PickHit>(const Frame&, int x, int y)>;

// Replays events in order exactly as the window handles them. Each pick prints its line
// ("pick: object I triangle T" or "pick: none") to `pickLog`, each inspection its "inspect:"
// line (scene/pixel_inspection.hpp).
void replayEvents(Viewer& viewer, const std::vector<InputEvent>& events, const PickFunction& pick,
                  std::ostream& pickLog);

// Handles one event; picks go through `pick` and are logged.
void handleEvent(Viewer& viewer, const InputEvent& event, const PickFunction& pick,
                 std::ostream& pickLog);

// The line a pick prints, from the viewer's selection after the pick.
[[nodiscard]] std::string describeSelection(const std::optional<Selection>& selection);

}  // namespace igstudio
