#pragma once

#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <ostream>
#include <vector>

#include "scene/input_event.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// Runs the pick pass for a frame at a pixel (origin top-left); supplied by whoever owns a GPU.
using PickFunction = std::function<std::optional<PickHit>(const Frame&, int x, int y)>;

// The colour the user's shader drew at a pixel of a frame (origin top-left), 0..1, read back by
// whoever owns the GPU; none where the frame does not draw the user's shader (none given, the
// built-in lighting chosen with F9, a style that is not lit).
using UserPixelFunction = std::function<std::optional<glm::vec3>(const Frame&, int x, int y)>;

// Replays events in order exactly as the window handles them. Each pick prints its line
// ("pick: object I triangle T" or "pick: none") to `pickLog`, each inspection its "inspect:"
// line (scene/pixel_inspection.hpp), with the user's colour there from `userPixel` if given.
void replayEvents(Viewer& viewer, const std::vector<InputEvent>& events, const PickFunction& pick,
                  std::ostream& pickLog, const UserPixelFunction& userPixel = {});

// Handles one event; picks go through `pick` and are logged.
void handleEvent(Viewer& viewer, const InputEvent& event, const PickFunction& pick,
                 std::ostream& pickLog, const UserPixelFunction& userPixel = {});

// The line a pick prints, from the viewer's selection after the pick.
[[nodiscard]] std::string describeSelection(const std::optional<Selection>& selection);

}  // namespace igstudio
