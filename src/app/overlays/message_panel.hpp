#pragma once

#include <QStringList>

#include "app/overlays/placed_image.hpp"

namespace igstudio {

// A message drawn over the view (the user's shader that does not build, or that is too slow):
// its lines on a translucent panel in a band along the view's bottom edge, the first line as a
// heading, so that the model above stays in sight; and where the image goes in the view.
using MessagePanel = PlacedImage;

// At most `most` (at least 1) of `lines`: all of them when they are that few, else the first
// most - 1 and "... N more lines".
[[nodiscard]] QStringList cutLines(const QStringList& lines, int most);

// The panel for `lines` in a width x height view, against its bottom-left corner: as wide as its
// longest line, a line too long for the view broken between words, at most a third of the
// view's height (cutLines cuts what does not fit). `pixelRatio` scales the text for HiDPI screens.
// Needs a QGuiApplication.
[[nodiscard]] MessagePanel drawMessagePanel(const QStringList& lines, int width, int height,
                                            double pixelRatio = 1.0);

}  // namespace igstudio
