#pragma once

#include <QImage>
#include <cstdlib>

namespace igstudio::test {

// How many pixels of two images of the same size differ at all.
inline int differingPixels(const QImage& a, const QImage& b) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            count += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
        }
    }
    return count;
}

// How many pixels differ by more than `tolerance` in some channel (alpha included): for
// frames that went through lossy encoding or an independent draw.
inline int differingPixels(const QImage& a, const QImage& b, int tolerance) {
    int count = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            const bool differs = std::abs(qRed(p) - qRed(q)) > tolerance ||
                                 std::abs(qGreen(p) - qGreen(q)) > tolerance ||
                                 std::abs(qBlue(p) - qBlue(q)) > tolerance ||
                                 std::abs(qAlpha(p) - qAlpha(q)) > tolerance;
            count += differs ? 1 : 0;
        }
    }
    return count;
}

}  // namespace igstudio::test
