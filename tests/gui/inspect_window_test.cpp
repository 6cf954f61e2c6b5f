// Inspect a pixel in the real window: Ctrl + right click, the line it reports, the status line
// and the box drawn beside the pixel until Escape.
#include <QCoreApplication>
#include <QImage>
#include <QSignalSpy>
#include <QTest>

#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

class InspectWindowTest : public WindowTest {
    Q_OBJECT

  private:
    QImage stillFrame() {
        return view()->grabStillFrame().convertToFormat(QImage::Format_RGBA8888);
    }

  private slots:
    void init() { QVERIFY(openWindow()); }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    void ctrlRightClickInspectsAndEscapeHidesTheBox() {
        QTest::keyClick(view(), Qt::Key_5);
        QTest::keyClick(view(), Qt::Key_F8);
        const QImage before = stillFrame();
        const qreal ratio = view()->devicePixelRatioF();
        const QPoint centre(view()->width() / 2, view()->height() / 2);
        QSignalSpy reported(view(), &ViewerWidget::inspectReported);
        QTest::mouseClick(view(), Qt::RightButton, Qt::ControlModifier, centre);
        QCOMPARE(reported.count(), 1);
        const QString line = reported.front().front().toString();
        QVERIFY2(line.startsWith("inspect: object 0 triangle "), qPrintable(line));
        QVERIFY2(line.contains(" phong light0 ambient "), qPrintable(line));
        QVERIFY2(line.contains(" light1 ambient "), qPrintable(line));
        QVERIFY2(line.contains(" total "), qPrintable(line));
        QCOMPARE(window_->message(), line);
        // Inspecting is not picking: nothing is selected.
        QVERIFY(!viewer().selection().has_value());

        // The box sits below and to the right of the pixel and leaves the pixel itself alone.
        const QImage boxed = stillFrame();
        const QPoint pixel(static_cast<int>(centre.x() * ratio),
                           static_cast<int>(centre.y() * ratio));
        const QRect besidePixel(
            pixel + QPoint(static_cast<int>(14 * ratio), static_cast<int>(14 * ratio)),
            QSize(static_cast<int>(60 * ratio), static_cast<int>(40 * ratio)));
        QVERIFY(differing(before, boxed, besidePixel) >
                besidePixel.width() * besidePixel.height() / 2);
        QCOMPARE(boxed.pixel(pixel), before.pixel(pixel));

        QTest::keyClick(view(), Qt::Key_Escape);
        QVERIFY(!viewer().inspectedPixel().has_value());
        QVERIFY(stillFrame() == before);
    }

    // The inspect line is long: shown in the status bar, it must not grow the bar (a view that
    // changes size hides the box, which described the old picture).
    void theLongLineInTheStatusBarLeavesTheViewAndTheBox() {
        QTest::keyClick(view(), Qt::Key_5);
        const QSize viewSize = view()->size();
        QTest::mouseClick(view(), Qt::RightButton, Qt::ControlModifier,
                          QPoint(view()->width() / 2, view()->height() / 2));
        QVERIFY(window_->message().startsWith("inspect: object 0 triangle "));
        // The new text asks for a new layout of the bar: posted, so done here.
        QCoreApplication::sendPostedEvents();
        QCoreApplication::processEvents();
        QCOMPARE(view()->size(), viewSize);
        QVERIFY(viewer().inspectedPixel().has_value());
    }

    void aMissSaysNoneAndAPickHidesTheBox() {
        QTest::keyClick(view(), Qt::Key_5);
        const QImage before = stillFrame();
        QSignalSpy reported(view(), &ViewerWidget::inspectReported);
        QTest::mouseClick(view(), Qt::RightButton, Qt::ControlModifier, QPoint(2, 2));
        QCOMPARE(reported.count(), 1);
        QCOMPARE(reported.front().front().toString(), QString("inspect: none"));
        QVERIFY(stillFrame() != before);  // the box says so
        // A right click off the model picks nothing, and the box goes.
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, QPoint(2, 2));
        QVERIFY(!viewer().inspectedPixel().has_value());
        QVERIFY(stillFrame() == before);
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::InspectWindowTest>(argc, argv);
}

#include "inspect_window_test.moc"
