#pragma once

#include "render/image.hpp"

namespace igstudio {

// The help overlay: helpText() (every key of the key table, grouped by practical) laid out in
// columns on a translucent panel, as a width x height RGBA image for Renderer::setOverlay. The
// window and `igstudio render` both draw it with this one function, so they show the same
// pixels. `pixelRatio` scales the text for HiDPI screens. Needs a QGuiApplication (fonts).
[[nodiscard]] RgbaImage drawHelpOverlay(int width, int height, double pixelRatio = 1.0);

// The same without a running Qt application (withGuiApplication), for `igstudio render`.
[[nodiscard]] RgbaImage drawHelpOverlayHeadless(int width, int height);

}  // namespace igstudio
