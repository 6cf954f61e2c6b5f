#pragma once

#include <string>

#include "app/overlays/placed_image.hpp"

namespace igstudio {

// The inspect-a-pixel box: an "inspect:" line (scene/pixel_inspection.hpp) laid out for reading
// (the triangle and its shading, the seed's equation, the point, the normal, each light's
// terms, the total; with the user's shader, its colour and the difference) on a translucent
// panel, with a ring around the inspected pixel; and where the image goes in the view.
using InspectionBox = PlacedImage;

// The box for `line` inspected at pixel (x, y) of a width x height view: the panel beside the
// pixel (below and to the right, else on the other side, else against the view's edge), the
// ring around it; the pixel itself keeps its colour.
// `pixelRatio` scales the text for HiDPI screens. Needs a QGuiApplication (fonts).
[[nodiscard]] InspectionBox drawInspectionBox(const std::string& line, int x, int y, int width,
                                              int height, double pixelRatio = 1.0);

// The same without a running Qt application (`igstudio render`), as drawHelpOverlayHeadless.
[[nodiscard]] InspectionBox drawInspectionBoxHeadless(const std::string& line, int x, int y,
                                                      int width, int height);

}  // namespace igstudio
