#pragma once

#include <QImage>
#include <QObject>
#include <QRect>
#include <QSize>
#include <QString>
#include <QTest>
#include <memory>

#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"

namespace igstudio {

// What the window tests share: the window under test with its view and viewer, and the steps
// their test functions start and end with.
class WindowTest : public QObject {
  protected:
    std::unique_ptr<MainWindow> window_;

    ViewerWidget* view() { return window_->view(); }
    Viewer& viewer() { return window_->viewer(); }
    // Pixels that differ between two frames of the same size, within a rectangle.
    static int differing(const QImage& a, const QImage& b, const QRect& area) {
        int count = 0;
        for (int y = area.top(); y <= area.bottom(); ++y) {
            for (int x = area.left(); x <= area.right(); ++x) {
                count += a.pixel(x, y) != b.pixel(x, y) ? 1 : 0;
            }
        }
        return count;
    }

    // The view drawn now, read back as RGBA.
    QImage frame() { return view()->grabFramebuffer().convertToFormat(QImage::Format_RGBA8888); }

    // A new window of `size`, shown; false when the window system never exposed it.
    [[nodiscard]] bool openWindow(const QSize& size = QSize(640, 520)) {
        window_ = std::make_unique<MainWindow>();
        window_->resize(size);
        window_->show();
        return QTest::qWaitForWindowExposed(window_.get());
    }

    // Closes the window; returns the GL errors its view met, joined ("" for none, or when no
    // window was open).
    [[nodiscard]] QString closeWindow() {
        if (!window_) {
            return {};
        }
        const QString errors = view()->glErrors().join("; ");
        window_.reset();
        return errors;
    }
};

}  // namespace igstudio
