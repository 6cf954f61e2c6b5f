#include "app/inspection_box.hpp"

#include <QFont>
#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QStringList>
#include <algorithm>

#include "app/image_io.hpp"
#include "app/offscreen_gui.hpp"

namespace igstudio {

namespace {

constexpr int kFontPixels = 12;
// Between the inspected pixel and the box, so the pixel stays visible.
constexpr int kGapPixels = 12;
const QColor kPanelColour(20, 22, 28, 210);
const QColor kTextColour(235, 235, 235);
const QColor kHeadingColour(250, 205, 90);

// The words of the line that start a part of the equation on a line of their own.
QStringList boxLines(const std::string& line) {
    QString text = QString::fromStdString(line);
    for (const char* word : {" point ", " normal ", " light0 ", " light1 ", " total "}) {
        text.replace(QString(word), QString('\n') + QString(word).trimmed() + ' ');
    }
    return text.split('\n');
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
    const int pixels = std::max(1, static_cast<int>(kFontPixels * pixelRatio));
    QFont font("DejaVu Sans Mono");
    font.setStyleHint(QFont::Monospace);
    font.setPixelSize(pixels);
    const QFontMetrics metrics(font);
    int widest = 0;
    for (const QString& text : lines) {
        widest = std::max(widest, metrics.horizontalAdvance(text));
    }
    const int margin = pixels / 2 + 1;
    const int boxWidth = std::min(std::max(width, 1), widest + 2 * margin);
    const int boxHeight = std::min(
        std::max(height, 1), static_cast<int>(lines.size()) * metrics.lineSpacing() + 2 * margin);

    QImage image(boxWidth, boxHeight, QImage::Format_RGBA8888);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(Qt::NoPen);
        painter.setBrush(kPanelColour);
        painter.drawRoundedRect(QRectF(0, 0, boxWidth, boxHeight), margin, margin);
        painter.setFont(font);
        for (int i = 0; i < lines.size(); ++i) {
            painter.setPen(i == 0 ? kHeadingColour : kTextColour);
            painter.drawText(margin, margin + i * metrics.lineSpacing() + metrics.ascent(),
                             lines[i]);
        }
    }
    const int gap = static_cast<int>(kGapPixels * pixelRatio);
    return {toRgbaImage(image), placeBeside(x, boxWidth, width, gap),
            placeBeside(y, boxHeight, height, gap)};
}

InspectionBox drawInspectionBoxHeadless(const std::string& line, int x, int y, int width,
                                        int height) {
    InspectionBox box;
    withGuiApplication([&] { box = drawInspectionBox(line, x, y, width, height); });
    return box;
}

}  // namespace igstudio
