#include "app/overlays/help_overlay.hpp"

#include <QFont>
#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QStringList>
#include <algorithm>
#include <cstring>

#include "app/overlays/offscreen_gui.hpp"
#include "app/overlays/overlay_palette.hpp"
#include "scene/status_text.hpp"

namespace igstudio {

namespace {

constexpr int kLargestFontPixels = 14;
constexpr int kSmallestFontPixels = 7;
const QColor kPanelColour = overlayPanelColour(200);

// helpText()'s blocks: a heading line, then its entries (indented), blank lines between.
std::vector<QStringList> helpBlocks() {
    std::vector<QStringList> blocks(1);
    blocks.front().append("igstudio keys (H hides this)");
    blocks.emplace_back();
    for (const QString& line : QString::fromStdString(helpText()).split('\n')) {
        if (line.trimmed().isEmpty()) {
            if (!blocks.back().isEmpty()) {
                blocks.emplace_back();
            }
            continue;
        }
        blocks.back().append(line);
    }
    if (blocks.back().isEmpty()) {
        blocks.pop_back();
    }
    return blocks;
}

struct Layout {
    int lineHeight = 0;
    int columnWidth = 0;
    int margin = 0;
    // Each block's column and first line.
    std::vector<std::pair<int, int>> places;
    int columns = 0;
    int lines = 0;  // of the tallest column
};

// Blocks flow down a column and on to the next one when the height is used up.
Layout layOut(const std::vector<QStringList>& blocks, int pixels, int height) {
    Layout layout;
    const QFontMetrics metrics(overlayFont(pixels, true));
    layout.lineHeight = metrics.lineSpacing();
    layout.margin = pixels;
    int widest = 0;
    for (const QStringList& block : blocks) {
        for (const QString& line : block) {
            widest = std::max(widest, metrics.horizontalAdvance(line));
        }
    }
    layout.columnWidth = widest + 2 * pixels;
    const int linesPerColumn =
        std::max(1, (height - 2 * layout.margin) / std::max(layout.lineHeight, 1));
    int column = 0;
    int line = 0;
    for (const QStringList& block : blocks) {
        const auto size = static_cast<int>(block.size());
        if (line > 0 && line + size > linesPerColumn) {
            ++column;
            line = 0;
        }
        layout.places.emplace_back(column, line);
        line += size + 1;
        layout.lines = std::max(layout.lines, line - 1);
    }
    layout.columns = column + 1;
    return layout;
}

bool fits(const Layout& layout, int width, int height) {
    return layout.columns * layout.columnWidth + 2 * layout.margin <= width &&
           layout.lines * layout.lineHeight + 2 * layout.margin <= height;
}

}  // namespace

RgbaImage drawHelpOverlay(int width, int height, double pixelRatio) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    const std::vector<QStringList> blocks = helpBlocks();
    // The largest text that fits; the smallest one if none does (then the panel is clipped).
    const int largest = std::max(1, static_cast<int>(kLargestFontPixels * pixelRatio));
    const int smallest = std::max(1, static_cast<int>(kSmallestFontPixels * pixelRatio));
    int pixels = largest;
    Layout layout = layOut(blocks, pixels, height);
    while (pixels > smallest && !fits(layout, width, height)) {
        --pixels;
        layout = layOut(blocks, pixels, height);
    }

    QImage image(width, height, QImage::Format_RGBA8888);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        const int panelWidth = layout.columns * layout.columnWidth + 2 * layout.margin;
        const int panelHeight = layout.lines * layout.lineHeight + 2 * layout.margin;
        painter.setPen(Qt::NoPen);
        painter.setBrush(kPanelColour);
        painter.drawRoundedRect(QRectF(layout.margin / 2.0, layout.margin / 2.0,
                                       std::min(panelWidth, width - layout.margin),
                                       std::min(panelHeight, height - layout.margin)),
                                layout.margin / 2.0, layout.margin / 2.0);
        const QFont heading = overlayFont(pixels, true);
        const QFont entry = overlayFont(pixels, false);
        const int ascent = QFontMetrics(heading).ascent();
        for (std::size_t b = 0; b < blocks.size(); ++b) {
            const auto [column, firstLine] = layout.places[b];
            const int x = layout.margin + column * layout.columnWidth + pixels / 2;
            for (int i = 0; i < blocks[b].size(); ++i) {
                const bool isHeading = !blocks[b][i].startsWith(' ');
                painter.setFont(isHeading ? heading : entry);
                painter.setPen(isHeading ? kOverlayHeadingColour : kOverlayTextColour);
                const int y = layout.margin + (firstLine + i) * layout.lineHeight + ascent;
                painter.drawText(x, y, blocks[b][i]);
            }
        }
    }
    RgbaImage result;
    result.width = width;
    result.height = height;
    result.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4U);
    for (int y = 0; y < height; ++y) {
        std::memcpy(result.pixels.data() + static_cast<std::size_t>(y) * width * 4U,
                    image.constScanLine(y), static_cast<std::size_t>(width) * 4U);
    }
    return result;
}

RgbaImage drawHelpOverlayHeadless(int width, int height) {
    RgbaImage image;
    withGuiApplication([&] { image = drawHelpOverlay(width, height); });
    return image;
}

}  // namespace igstudio
