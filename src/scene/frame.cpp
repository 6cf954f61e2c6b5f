#include "scene/frame.hpp"

namespace igstudio {

namespace {

// The frame as far as it decides the picture under the overlays.
Frame pictureOf(Frame frame) {
    frame.helpOverlay = false;
    frame.inspectionBox = false;
    if (!frame.moving) {
        for (DrawItem& item : frame.items) {
            item.standIn.reset();
            item.standInCullsBackFaces = false;
        }
    }
    return frame;
}

}  // namespace

bool samePicture(const Frame& a, const Frame& b) {
    return pictureOf(a) == pictureOf(b);
}

}  // namespace igstudio
