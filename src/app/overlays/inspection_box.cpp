#include "app/overlays/inspection_box.hpp"

#include <QFont>
#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QPen>
#include <QRect>
#include <QStringList>
#include <algorithm>
#include <initializer_list>

#include "app/io/image_io.hpp"
#include "app/overlays/offscreen_gui.hpp"
#include "app/overlays/overlay_palette.hpp"

namespace igstudio {

namespace {

// Between the inspected pixel and the box, so the pixel stays visible.
constexpr int kGapPixels = 12;
const QColor kEquationColour(150, 200, 250);
const QColor kMarkerColour = kOverlayHeadingColour;
constexpr int kLabelWidth = 8;  // characters of the column of labels
constexpr int kTermWidth = 9;   // of "ambient ", "diffuse ", "specular "
// The seed's reflection model, summed over the lights that are on (section 4.2.2).
constexpr const char* kEquation =
    "\u03a3 Ia\u00b7Ka + Id\u00b7Kd\u00b7cos \u03b1 + Is\u00b7Ks\u00b7cos\u207f \u03b2";
// The ring drawn around the inspected pixel (leaving the pixel itself as it was drawn).
constexpr int kMarkerRadius = 5;

bool isOneOf(const QString& word, std::initializer_list<const char*> names) {
    return std::any_of(names.begin(), names.end(), [&](const char* name) { return word == name; });
}

// The line laid out for reading: the triangle and how it is shaded, the seed's equation (lit
// styles), then one part a line, each light's three terms under one another.
QStringList boxLines(const std::string& line) {
    const QStringList words = QString::fromStdString(line).split(' ', Qt::SkipEmptyParts);
    QStringList lines{QString()};
    bool lit = false;
    bool gouraud = false;
    for (const QString& word : words) {
        if (isOneOf(word, {"point", "normal", "light0", "light1", "total", "shown", "yours",
                           "difference"})) {
            lines.append(word.leftJustified(kLabelWidth));
        } else if (word == "times-texel-at") {
            lines.append(QString("times the texel at").leftJustified(kLabelWidth));
        } else if (isOneOf(word, {"ambient", "diffuse", "specular"})) {
            // The first term goes beside its light's label, the others under it.
            if (lines.back().size() != kLabelWidth) {
                lines.append(QString(kLabelWidth, ' '));
            }
            lines.back() += word.leftJustified(kTermWidth);
        } else if (isOneOf(word, {"flat", "phong", "gouraud-interpolated", "unlit", "back-face"})) {
            lines.front() += " (" + word + ")";
            lit = lit || isOneOf(word, {"flat", "phong", "gouraud-interpolated"});
            gouraud = gouraud || word == "gouraud-interpolated";
        } else {
            QString& current = lines.back();
            current += (current.isEmpty() || current.endsWith(' ') ? "" : " ") + word;
        }
    }
    if (lit) {
        lines.insert(1, "I = " + QString(kEquation) + (gouraud ? " at each vertex" : ""));
    }
    return lines;
}

// Beside the pixel on the side where the box fits (right and below first), else against the
// view's edge.
int placeBeside(int pixel, int size, int limit, int gap) {
    if (pixel + gap + size <= limit) {
        return pixel + gap;
    }
    if (pixel - gap - size >= 0) {
        return pixel - gap - size;
    }
    return std::max(0, limit - size);
}

}  // namespace

InspectionBox drawInspectionBox(const std::string& line, int x, int y, int width, int height,
                                double pixelRatio) {
    const QStringList lines = boxLines(line);
    const int pixels = std::max(1, static_cast<int>(kOverlayBoxFontPixels * pixelRatio));
    const QFont font = overlayFont(pixels);
    const QFontMetrics metrics(font);
    int widest = 0;
    for (const QString& text : lines) {
        widest = std::max(widest, metrics.horizontalAdvance(text));
    }
    const int margin = pixels / 2 + 1;
    const QSize panelSize(
        std::min(std::max(width, 1), widest + 2 * margin),
        std::min(std::max(height, 1),
                 static_cast<int>(lines.size()) * metrics.lineSpacing() + 2 * margin));
    const int gap = static_cast<int>(kGapPixels * pixelRatio);
    const QRect panel(QPoint(placeBeside(x, panelSize.width(), width, gap),
                             placeBeside(y, panelSize.height(), height, gap)),
                      panelSize);
    const int radius = static_cast<int>(kMarkerRadius * pixelRatio) + 1;
    const QRect marker(x - radius - 1, y - radius - 1, 2 * radius + 3, 2 * radius + 3);
    // One image holds the panel and the ring around the pixel, transparent between them.
    const QRect whole = (panel | marker) & QRect(0, 0, std::max(width, 1), std::max(height, 1));

    QImage image(whole.size(), QImage::Format_RGBA8888);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.translate(-whole.topLeft());
        // Yellow on a dark outline: visible on light and dark surfaces alike.
        painter.setBrush(Qt::NoBrush);
        const QPointF centre(x + 0.5, y + 0.5);
        painter.setPen(QPen(kOverlayBoxColour, 3.0 * pixelRatio));
        painter.drawEllipse(centre, radius - 1.0, radius - 1.0);
        painter.setPen(QPen(kMarkerColour, 1.5 * pixelRatio));
        painter.drawEllipse(centre, radius - 1.0, radius - 1.0);
        painter.setPen(Qt::NoPen);
        painter.setBrush(kOverlayBoxColour);
        painter.drawRoundedRect(QRectF(panel), margin, margin);
        painter.setFont(font);
        for (int i = 0; i < lines.size(); ++i) {
            const bool equation = lines[i].startsWith("I ");
            painter.setPen(i == 0     ? kOverlayHeadingColour
                           : equation ? kEquationColour
                                      : kOverlayTextColour);
            painter.drawText(panel.left() + margin,
                             panel.top() + margin + i * metrics.lineSpacing() + metrics.ascent(),
                             lines[i]);
        }
    }
    return {toRgbaImage(image), whole.left(), whole.top()};
}

InspectionBox drawInspectionBoxHeadless(const std::string& line, int x, int y, int width,
                                        int height) {
    InspectionBox box;
    withGuiApplication([&] { box = drawInspectionBox(line, x, y, width, height); });
    return box;
}

}  // namespace igstudio
