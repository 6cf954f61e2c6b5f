#pragma once

#include <QColor>

namespace igstudio {

// The colours of the panels drawn over the view (the help overlay, the inspect-a-pixel box), so
// that they read alike: light text and amber headings on a dark panel.
inline const QColor kOverlayTextColour(235, 235, 235);
inline const QColor kOverlayHeadingColour(250, 205, 90);
// The panel, `alpha` opaque (0-255).
[[nodiscard]] inline QColor overlayPanelColour(int alpha) {
    return {20, 22, 28, alpha};
}

}  // namespace igstudio
