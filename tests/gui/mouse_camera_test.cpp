#include <QAction>
#include <QApplication>
#include <QImage>
#include <QKeyEvent>
#include <QSet>
#include <QSpinBox>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <glm/geometric.hpp>

#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "core/normals.hpp"
#include "core/solids.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

namespace {

int colourCount(const QImage& image) {
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            colours.insert(image.pixel(x, y));
        }
    }
    return static_cast<int>(colours.size());
}

}  // namespace

// Real mouse events on the real view: drags turn the camera, the wheel moves it, right clicks
// pick. Run once at the screen's own pixel ratio and once at twice that (QT_SCALE_FACTOR=2),
// where widget coordinates are half the device pixels the pick pass works in.
class MouseCameraTest : public WindowTest {
    Q_OBJECT

  private:
    // The widget position (logical pixels) over the centre of copy `object` of the array.
    QPoint positionOfCopy(std::uint32_t object) {
        const Frame frame = viewer().buildFrame();
        for (const DrawItem& item : frame.items) {
            if (item.pickObject != object) {
                continue;
            }
            const glm::vec3 centre(item.model * glm::vec4(0.0F, 0.0F, 0.0F, 1.0F));
            const glm::vec4 clip = frame.projection * frame.view * glm::vec4(centre, 1.0F);
            const double ratio = view()->devicePixelRatioF();
            const double x = (clip.x / clip.w + 1.0) * 0.5 * viewer().viewportWidth() / ratio;
            const double y = (1.0 - clip.y / clip.w) * 0.5 * viewer().viewportHeight() / ratio;
            return {static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y))};
        }
        return {-1, -1};
    }

    void sendWheel(int angle) {
        const QPointF centre(view()->rect().center());
        QWheelEvent wheel(centre, view()->mapToGlobal(centre), QPoint(), QPoint(0, angle),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view(), &wheel);
    }

  private slots:
    void init() {
        QVERIFY(openWindow(QSize(480, 400)));
        // The viewer learns the view's device size when the first frame is drawn.
        QTRY_VERIFY(view()->framesDrawn() > 0);
    }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    void pixelRatioIsTheOneAskedFor() {
        const QByteArray expected = qgetenv("IGSTUDIO_EXPECT_PIXEL_RATIO");
        if (!expected.isEmpty()) {
            QCOMPARE(view()->devicePixelRatioF(), expected.toDouble());
        }
        QCOMPARE(viewer().viewportWidth(),
                 static_cast<int>(view()->width() * view()->devicePixelRatioF()));
        QCOMPARE(viewer().viewportHeight(),
                 static_cast<int>(view()->height() * view()->devicePixelRatioF()));
    }

    void dragWithTheButtonHeldTurnsTheCamera() {
        QTest::keyClick(view(), Qt::Key_2);
        const QImage before = frame();
        const float yaw = viewer().camera().yawDegrees();
        const float pitch = viewer().camera().pitchDegrees();
        const QPoint start = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(view(), start + QPoint(20, 5));
        QTest::mouseMove(view(), start + QPoint(40, 10));
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, start + QPoint(40, 10));
        // 180 degrees per view height, in device pixels on both sides.
        const double degreesPerLogicalPixel =
            180.0 * view()->devicePixelRatioF() / viewer().viewportHeight();
        QVERIFY(std::abs(viewer().camera().yawDegrees() - (yaw - 40.0 * degreesPerLogicalPixel)) <
                1e-3);
        QVERIFY(std::abs(viewer().camera().pitchDegrees() -
                         (pitch + 10.0 * degreesPerLogicalPixel)) < 1e-3);
        QVERIFY(frame() != before);
        // Moving with no button held does nothing.
        const float turned = viewer().camera().yawDegrees();
        QMouseEvent move(QEvent::MouseMove, QPointF(start), view()->mapToGlobal(QPointF(start)),
                         Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view(), &move);
        QCOMPARE(viewer().camera().yawDegrees(), turned);
    }

    // Anti-aliasing costs several frames' time on llvmpipe: frames of a moving view are drawn
    // without it, and the still view is redrawn with it.
    void aMovingViewIsDrawnAliasedAndTheStillViewAntiAliased() {
        QTest::keyClick(view(), Qt::Key_2);
        const QImage still = frame();
        QVERIFY(view()->lastFrameAntialiased());
        const QPoint start = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(view(), start + QPoint(20, 5));
        QVERIFY(!view()->viewStill());
        const QImage moving = frame();
        QVERIFY(!view()->lastFrameAntialiased());
        // A screenshot is anti-aliased even mid-drag.
        QVERIFY(colourCount(view()->grabStillFrame()) > colourCount(moving) + 4);
        QVERIFY(view()->lastFrameAntialiased());
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, start + QPoint(20, 5));
        QVERIFY(view()->viewStill());
        const QImage released = frame();
        QVERIFY(view()->lastFrameAntialiased());
        // Aliased: the background, the cube's one colour and the axes' few; anti-aliased, their
        // blends along every edge as well.
        QVERIFY2(colourCount(moving) <= 8, qPrintable(QString::number(colourCount(moving))));
        QVERIFY(colourCount(released) > colourCount(moving) + 4);
        QVERIFY(colourCount(still) > colourCount(moving) + 4);
        // The wheel: aliased while notches come, redrawn anti-aliased once they stop.
        const int drawn = view()->framesDrawn();
        sendWheel(120);
        QVERIFY(!view()->viewStill());
        QTRY_VERIFY(view()->framesDrawn() > drawn + 1 && view()->lastFrameAntialiased());
    }

    // A key held down repeats: the view moves until 150 ms after the last repeat.
    void aHeldKeyMovesTheViewUntilItsRepeatsStop() {
        QKeyEvent press(QEvent::KeyPress, Qt::Key_Left, Qt::NoModifier, QString(), false);
        QApplication::sendEvent(view(), &press);
        QVERIFY(view()->viewStill());  // one press is a step, not a motion
        const float yaw = viewer().camera().yawDegrees();
        QKeyEvent repeat(QEvent::KeyPress, Qt::Key_Left, Qt::NoModifier, QString(), true);
        QApplication::sendEvent(view(), &repeat);
        QVERIFY(viewer().camera().yawDegrees() != yaw);
        QVERIFY(!view()->viewStill());
        QTRY_VERIFY(view()->viewStill());
    }

    // A model over 200k triangles gets a stand-in, built on a worker thread; a drag draws it
    // (here whatever the full frame costs: the budget is 0) and the still view the full mesh.
    void aBigModelIsDrawnFromItsStandInWhileDraggedAndInFullWhenStill() {
        Mesh sphere = makeSphere(500, 250);  // 249,000 triangles
        ensureVertexNormals(sphere);
        viewer().setLoadedModel(std::make_shared<const Mesh>(std::move(sphere)), "big sphere");
        view()->setFrameBudgetMilliseconds(0.0);
        QTest::keyClick(view(), Qt::Key_6);
        static_cast<void>(frame());  // the first frame asks for the stand-in
        QVERIFY(view()->lastFrameAntialiased() && !view()->lastFrameUsedStandIn());
        QTRY_VERIFY_WITH_TIMEOUT(viewer().buildFrame().items.front().standIn != nullptr, 60000);
        const QPoint start = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(view(), start + QPoint(20, 5));
        const QImage moving = frame();
        QVERIFY(view()->lastFrameUsedStandIn());
        QVERIFY(!view()->lastFrameAntialiased());
        // The same moving view with a budget no frame exceeds: the full mesh, also aliased.
        view()->setFrameBudgetMilliseconds(1e9);
        const QImage movingInFull = frame();
        QVERIFY(!view()->lastFrameUsedStandIn() && !view()->lastFrameAntialiased());
        QVERIFY(moving != movingInFull);
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, start + QPoint(20, 5));
        const QImage still = frame();
        QVERIFY(!view()->lastFrameUsedStandIn());
        QVERIFY(view()->lastFrameAntialiased());
        // The same view of the same sphere, drawn from fewer triangles: close, not equal.
        QVERIFY(moving != still);
        int differing = 0;
        for (int y = 0; y < still.height(); ++y) {
            for (int x = 0; x < still.width(); ++x) {
                const bool background = still.pixel(x, y) == still.pixel(0, 0);
                differing += background != (moving.pixel(x, y) == moving.pixel(0, 0)) ? 1 : 0;
            }
        }
        QVERIFY2(differing < still.width() * still.height() / 50,
                 qPrintable(QString::number(differing)));
    }

    // Where the viewer's frame puts a world point, in device pixels (origin top-left).
    QPointF devicePixelOf(const glm::vec3& point) {
        const Frame frame = viewer().buildFrame();
        const glm::vec4 clip = frame.projection * frame.view * glm::vec4(point, 1.0F);
        return {(clip.x / clip.w + 1.0) * 0.5 * viewer().viewportWidth(),
                (1.0 - clip.y / clip.w) * 0.5 * viewer().viewportHeight()};
    }

    // A drag of (40, 10) logical pixels with `button` and `modifiers` held.
    void dragBy(Qt::MouseButton button, Qt::KeyboardModifiers modifiers) {
        const QPoint start = view()->rect().center();
        QTest::mousePress(view(), button, modifiers, start);
        QTest::mouseMove(view(), start + QPoint(20, 5));
        QTest::mouseMove(view(), start + QPoint(40, 10));
        QTest::mouseRelease(view(), button, modifiers, start + QPoint(40, 10));
    }

    void shiftDragAndMiddleDragPanWithTheCursor() {
        for (const bool middle : {false, true}) {
            for (const char key : {'c', 'v'}) {
                QTest::keyClick(view(), Qt::Key_2);
                QTest::keyClick(view(), Qt::Key_Home);
                QTest::keyClick(view(), key == 'c' ? Qt::Key_C : Qt::Key_V);
                const QImage before = frame();
                const glm::vec3 target = viewer().camera().target();
                const float yaw = viewer().camera().yawDegrees();
                const QPointF was = devicePixelOf(target);
                if (middle) {
                    dragBy(Qt::MiddleButton, Qt::NoModifier);
                } else {
                    dragBy(Qt::LeftButton, Qt::ShiftModifier);
                }
                // The old target, at the target's depth, followed the cursor; nothing turned.
                const QPointF moved = devicePixelOf(target) - was;
                const double ratio = view()->devicePixelRatioF();
                QVERIFY2(std::abs(moved.x() - 40.0 * ratio) < 1e-2 &&
                             std::abs(moved.y() - 10.0 * ratio) < 1e-2,
                         qPrintable(QString("moved %1,%2").arg(moved.x()).arg(moved.y())));
                QCOMPARE(viewer().camera().yawDegrees(), yaw);
                QVERIFY(frame() != before);
            }
        }
    }

    void homeAndResetViewGiveBackTheFirstFrame() {
        QTest::keyClick(view(), Qt::Key_5);
        const QImage first = frame();
        dragBy(Qt::LeftButton, Qt::NoModifier);
        dragBy(Qt::MiddleButton, Qt::NoModifier);
        sendWheel(240);
        QVERIFY(frame() != first);
        QTest::keyClick(view(), Qt::Key_Home);
        // Right after a wheel notch frames are drawn without anti-aliasing: compare the still one.
        QTRY_VERIFY(view()->viewStill());
        QCOMPARE(frame(), first);
        dragBy(Qt::LeftButton, Qt::ShiftModifier);
        QVERIFY(frame() != first);
        auto* reset = window_->findChild<QAction*>("resetView");
        QVERIFY(reset != nullptr);
        reset->trigger();
        QCOMPARE(frame(), first);
    }

    void wheelMovesCloserAndFarther() {
        QTest::keyClick(view(), Qt::Key_2);
        const float distance = viewer().camera().distance();
        sendWheel(240);
        QCOMPARE(viewer().camera().distance(), distance * 0.9F * 0.9F);
        sendWheel(-120);
        QVERIFY(std::abs(viewer().camera().distance() - distance * 0.9F) < 1e-5F * distance);
        // In parallel projection too, and the view grows with it.
        QTest::keyClick(view(), Qt::Key_V);
        const QImage far = frame();
        sendWheel(360);
        const auto covered = [](const QImage& image) {
            int count = 0;
            for (int y = 0; y < image.height(); ++y) {
                for (int x = 0; x < image.width(); ++x) {
                    count += image.pixel(x, y) != image.pixel(0, 0) ? 1 : 0;
                }
            }
            return count;
        };
        QVERIFY(covered(frame()) > covered(far) * 1.3);
    }

    void arraySizeOnlyChangesInArrayMode() {
        auto* size = window_->findChild<QSpinBox*>("arraySize");
        QVERIFY(size != nullptr);
        QVERIFY(!size->isEnabled());
        QTest::keyClick(view(), Qt::Key_Plus);
        QCOMPARE(viewer().arraySize(), 3);
        QTest::keyClick(view(), Qt::Key_9);
        QVERIFY(size->isEnabled());
        QTest::keyClick(view(), Qt::Key_Plus);
        QCOMPARE(viewer().arraySize(), 4);
        QCOMPARE(size->value(), 4);
    }

    void rightClickPicksTheCopyUnderTheCursor() {
        QTest::keyClick(view(), Qt::Key_2);
        QTest::keyClick(view(), Qt::Key_9);
        QTest::keyClick(view(), Qt::Key_Plus);
        for (const std::uint32_t object : {0U, 5U, 10U, 15U, 3U}) {
            const QPoint position = positionOfCopy(object);
            QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, position);
            QVERIFY2(viewer().selection().has_value(), qPrintable(QString::number(object)));
            QCOMPARE(viewer().selection()->object, object);
        }
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, QPoint(2, 2));
        QVERIFY(!viewer().selection().has_value());
    }

    void pickedCopyBecomesTheCentreAndTheViewRedrawsWithoutInput() {
        QTest::keyClick(view(), Qt::Key_5);
        QTest::keyClick(view(), Qt::Key_9);
        QVERIFY(!viewer().animating());
        QVERIFY(!view()->clockRunning());
        const QPoint position = positionOfCopy(2);
        const Frame frame = viewer().buildFrame();
        glm::vec3 goal(0.0F);
        for (const DrawItem& item : frame.items) {
            if (item.pickObject == 2) {
                goal = glm::vec3(item.model[3]);
            }
        }
        const glm::vec3 start = viewer().camera().target();
        // Frames drawn with the target at the goal. How many frames the glide gets depends on
        // the machine's speed; that the window redraws it at all, with no input and animation
        // off, does not.
        int framesAtGoal = 0;
        const QMetaObject::Connection counting =
            connect(view(), &QOpenGLWidget::frameSwapped, this, [&] {
                framesAtGoal += glm::length(viewer().camera().target() - goal) < 1e-5F ? 1 : 0;
            });
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, position);
        QCOMPARE(viewer().selection()->object, 2U);
        QVERIFY(viewer().camera().target() == start);
        QVERIFY(view()->clockRunning());
        QTRY_VERIFY_WITH_TIMEOUT(!view()->clockRunning(), 20000);
        QVERIFY(glm::length(viewer().camera().target() - goal) < 1e-5F);
        QTRY_VERIFY_WITH_TIMEOUT(framesAtGoal > 0, 20000);
        disconnect(counting);
        // The picked copy now sits in the middle of the view.
        const QPoint middle = positionOfCopy(2);
        const QPoint centre(view()->width() / 2, view()->height() / 2);
        QVERIFY((middle - centre).manhattanLength() <= 2);
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::MouseCameraTest>(argc, argv);
}

#include "mouse_camera_test.moc"
