#pragma once

#include <QColor>
#include <QFont>

namespace igstudio {

// The colours and the font of the panels drawn over the view (the help overlay, the
// inspect-a-pixel box, the message panel), so that they read alike: light monospaced text and
// amber headings on a dark panel.
inline const QColor kOverlayTextColour(235, 235, 235);
inline const QColor kOverlayHeadingColour(250, 205, 90);
// The panel, `alpha` opaque (0-255).
[[nodiscard]] inline QColor overlayPanelColour(int alpha) {
    return {20, 22, 28, alpha};
}

// The inspect box and the message panel: opaque enough to read over a bright model,
// translucent enough to see the model through them; their text is this many pixels high.
inline const QColor kOverlayBoxColour = overlayPanelColour(210);
inline constexpr int kOverlayBoxFontPixels = 12;

// Their text, `pixels` high.
[[nodiscard]] inline QFont overlayFont(int pixels, bool bold = false) {
    QFont font("DejaVu Sans Mono");
    font.setStyleHint(QFont::Monospace);
    font.setPixelSize(pixels);
    font.setBold(bold);
    return font;
}

}  // namespace igstudio
