#pragma once

#include <string>

#include "render/image.hpp"

namespace igstudio {

// The inspect-a-pixel box: an "inspect:" line (scene/pixel_inspection.hpp) laid out one part a
// line (the triangle, the point, the normal, each light, the total) on a translucent panel,
// and where it goes in the view.
struct InspectionBox {
    RgbaImage image;
    int left = 0;  // of its top-left corner, pixels from the view's top-left corner
    int top = 0;
};

// The box for `line` inspected at pixel (x, y) of a width x height view: beside the pixel (below
// and to the right, or on the other side where that does not fit), never over it.
// `pixelRatio` scales the text for HiDPI screens. Needs a QGuiApplication (fonts).
[[nodiscard]] InspectionBox drawInspectionBox(const std::string& line, int x, int y, int width,
                                              int height, double pixelRatio = 1.0);

// The same without a running Qt application (`igstudio render`), as drawHelpOverlayHeadless.
[[nodiscard]] InspectionBox drawInspectionBoxHeadless(const std::string& line, int x, int y,
                                                      int width, int height);

}  // namespace igstudio
