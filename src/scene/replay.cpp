#include "scene/replay.hpp"

#include <cmath>
#include <string>

#include "scene/pixel_inspection.hpp"

namespace igstudio {

namespace {

bool insideViewport(const Viewer& viewer, const InputEvent& event) {
    return event.x >= 0.0 && event.y >= 0.0 && event.x < viewer.viewportWidth() &&
           event.y < viewer.viewportHeight();
}

// Inspect a pixel: the pick pass finds the triangle, the reflection model the rest; the user's
// colour is asked for where the pixel shows the lit surface.
void inspect(Viewer& viewer, const InputEvent& event, const PickFunction& pick,
             const UserPixelFunction& userPixel, std::ostream& log) {
    const Frame frame = viewer.buildFrame();
    std::optional<PickHit> hit;
    const bool inside = insideViewport(viewer, event);
    const int x = inside ? static_cast<int>(std::floor(event.x)) : 0;
    const int y = inside ? static_cast<int>(std::floor(event.y)) : 0;
    if (pick && inside) {
        hit = pick(frame, x, y);
    }
    std::optional<Inspection> inspection =
        inspectPixel(frame, hit, x, y, viewer.viewportWidth(), viewer.viewportHeight());
    if (userPixel && inspection && !inspection->axis && inspection->filled &&
        inspection->shading != InspectedShading::Unlit) {
        inspection->yours = userPixel(frame, x, y);
    }
    std::string line = describeInspection(inspection);
    log << line << '\n';
    viewer.setInspectedPixel({x, y, std::move(line)});
}

}  // namespace

std::string describeSelection(const std::optional<Selection>& selection) {
    if (!selection) {
        return "pick: none";
    }
    return "pick: object " + std::to_string(selection->object) + " triangle " +
           std::to_string(selection->triangle);
}

void handleEvent(Viewer& viewer, const InputEvent& event, const PickFunction& pick,
                 std::ostream& pickLog, const UserPixelFunction& userPixel) {
    switch (event.kind) {
        case InputEvent::Kind::Key:
            viewer.pressKey(event.key);
            break;
        case InputEvent::Kind::Drag:
            viewer.drag(event.x, event.y);
            break;
        case InputEvent::Kind::Pan:
            viewer.pan(event.x, event.y);
            break;
        case InputEvent::Kind::Wheel:
            viewer.wheel(event.amount);
            break;
        case InputEvent::Kind::Inspect:
            inspect(viewer, event, pick, userPixel, pickLog);
            break;
        case InputEvent::Kind::Wait:
            viewer.advanceTime(event.amount);
            break;
        case InputEvent::Kind::Pick: {
            const Frame frame = viewer.buildFrame();
            std::optional<PickHit> hit;
            const bool inside = insideViewport(viewer, event);
            if (pick && inside) {
                hit = pick(frame, static_cast<int>(std::floor(event.x)),
                           static_cast<int>(std::floor(event.y)));
            }
            viewer.applyPick(hit, frame);
            pickLog << describeSelection(viewer.selection()) << '\n';
            break;
        }
    }
}

void replayEvents(Viewer& viewer, const std::vector<InputEvent>& events, const PickFunction& pick,
                  std::ostream& pickLog, const UserPixelFunction& userPixel) {
    for (const InputEvent& event : events) {
        handleEvent(viewer, event, pick, pickLog, userPixel);
    }
}

}  // namespace igstudio
