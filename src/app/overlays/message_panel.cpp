#include "app/overlays/message_panel.hpp"

#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QRect>
#include <algorithm>

#include "app/io/image_io.hpp"
#include "app/overlays/overlay_palette.hpp"

namespace igstudio {

namespace {

// The panel takes at most this part of the view's height.
constexpr int kHeightFraction = 3;

// `line` in lines no wider than `widest` pixels, broken between words, the lines after the first
// indented; a word wider than that alone is cut short with "...".
QStringList wrapLine(const QString& line, const QFontMetrics& metrics, int widest) {
    QStringList wrapped;
    QString current;
    for (const QString& word : line.split(' ', Qt::SkipEmptyParts)) {
        const QString longer = current.isEmpty() ? word : current + ' ' + word;
        if (current.trimmed().isEmpty() || metrics.horizontalAdvance(longer) <= widest) {
            current = longer;
            continue;
        }
        wrapped.append(metrics.elidedText(current, Qt::ElideRight, widest));
        current = "  " + word;
    }
    wrapped.append(metrics.elidedText(current, Qt::ElideRight, widest));
    return wrapped;
}

}  // namespace

QStringList cutLines(const QStringList& lines, int most) {
    most = std::max(most, 1);
    if (lines.size() <= most) {
        return lines;
    }
    QStringList kept = lines.mid(0, most - 1);
    const auto left = lines.size() - kept.size();
    kept.append(QString("... %1 more line%2").arg(left).arg(left == 1 ? "" : "s"));
    return kept;
}

MessagePanel drawMessagePanel(const QStringList& lines, int width, int height, double pixelRatio) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    const int pixels = std::max(1, static_cast<int>(kOverlayBoxFontPixels * pixelRatio));
    const QFont heading = overlayFont(pixels, true);
    const QFont text = overlayFont(pixels);
    const QFontMetrics metrics(heading);
    const int margin = pixels / 2 + 1;
    const int lineHeight = std::max(metrics.lineSpacing(), 1);
    // The panel stands `margin` off the view's edges, its text `margin` inside it.
    const int widestText = std::max(width - 4 * margin, 1);
    QStringList wrapped;
    int headingLines = 0;
    for (int i = 0; i < lines.size(); ++i) {
        wrapped.append(wrapLine(lines[i], metrics, widestText));
        if (i == 0) {
            headingLines = static_cast<int>(wrapped.size());
        }
    }
    const QStringList shown =
        cutLines(wrapped, (height / kHeightFraction - 2 * margin) / lineHeight);
    int widest = 0;
    for (const QString& line : shown) {
        widest = std::max(widest, std::min(metrics.horizontalAdvance(line), widestText));
    }
    const QSize panelSize(
        std::min(width, widest + 2 * margin),
        std::min(height, static_cast<int>(shown.size()) * lineHeight + 2 * margin));
    const QPoint corner(std::min(margin, width - panelSize.width()),
                        std::max(0, height - margin - panelSize.height()));

    QImage image(panelSize, QImage::Format_RGBA8888);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(kOverlayBoxColour);
        painter.drawRoundedRect(QRectF(QPointF(0, 0), QSizeF(panelSize)), margin, margin);
        for (int i = 0; i < shown.size(); ++i) {
            const bool isHeading = i < headingLines;
            painter.setFont(isHeading ? heading : text);
            painter.setPen(isHeading ? kOverlayHeadingColour : kOverlayTextColour);
            painter.drawText(margin, margin + i * lineHeight + metrics.ascent(), shown[i]);
        }
    }
    return {toRgbaImage(image), corner.x(), corner.y()};
}

}  // namespace igstudio
