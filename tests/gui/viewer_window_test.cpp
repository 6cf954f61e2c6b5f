#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QImage>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTest>
#include <QWheelEvent>
#include <thread>

#include "../common/differing_pixels.hpp"
#include "../common/tested_gl_api.hpp"
#include "app/window/control_panel.hpp"
#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "render/framebuffer.hpp"
#include "render/gl_api.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "scene/key_table.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

// Drives the real window with real key and mouse events, then checks the state and the frame.
class ViewerWindowTest : public WindowTest {
    Q_OBJECT

  private:
    // The window's frame equals the headless renderer's after the same keys.
    void expectHeadlessFrame(std::initializer_list<const char*> keys) {
        const QImage shown = frame();
        Viewer headless;
        for (const char* key : keys) {
            headless.pressKey(key);
        }
        headless.setViewportSize(shown.width(), shown.height());
        RgbaImage image;
        // glvnd allows one window-system API per thread, and this one has Qt's GLX context.
        std::thread([&] {
            HeadlessContext context;
            Renderer renderer;
            Framebuffer target(Framebuffer::Kind::Colour, shown.width(), shown.height());
            renderer.render(headless.buildFrame(), shown.width(), shown.height(), target.id());
            image = target.readColour();
        }).join();
        const QImage drawn(image.pixels.data(), image.width, image.height, image.width * 4,
                           QImage::Format_RGBA8888);
        QCOMPARE(test::differingPixels(shown, drawn.convertToFormat(QImage::Format_RGBA8888)), 0);
    }

  private slots:
    void init() { QVERIFY(openWindow()); }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    void titleStartsWithIgstudio() { QVERIFY(window_->windowTitle().startsWith("igstudio")); }

    // The *_gles runs draw the window through OpenGL ES 3.0, the others through 3.3 core.
    void theViewsContextIsTheKindAskedFor() {
        QVERIFY(view()->context() != nullptr);
        QCOMPARE(view()->context()->isOpenGLES(), testedGlApi() == GlApi::Es30);
        view()->makeCurrent();
        QCOMPARE(currentGlApi(), testedGlApi());
        view()->doneCurrent();
    }

    void defaultStateIsTheFoundationDefault() {
        QCOMPARE(viewer().object(), 1);
        QVERIFY(viewer().layers().fill);
        QVERIFY(!viewer().layers().points);
        QVERIFY(!viewer().layers().lines);
        QCOMPARE(viewer().fillStyle(), FillStyle::Solid);
        QCOMPARE(viewer().camera().projection(), Projection::Perspective);
        QVERIFY(!viewer().animating());
    }

    void everyP1KeyChangesTheState() {
        QTest::keyClick(view(), Qt::Key_2);
        QCOMPARE(viewer().object(), 2);
        QTest::keyClick(view(), Qt::Key_P);
        QVERIFY(viewer().layers().points);
        QTest::keyClick(view(), Qt::Key_L);
        QVERIFY(viewer().layers().lines);
        QTest::keyClick(view(), Qt::Key_F);
        QVERIFY(!viewer().layers().fill);
        QTest::keyClick(view(), Qt::Key_F);
        QTest::keyClick(view(), Qt::Key_F2);
        QCOMPARE(viewer().fillStyle(), FillStyle::Chess);
        QTest::keyClick(view(), Qt::Key_F1);
        QCOMPARE(viewer().fillStyle(), FillStyle::Solid);
        QTest::keyClick(view(), Qt::Key_1);
        QCOMPARE(viewer().object(), 1);
        const float yaw = viewer().camera().yawDegrees();
        QTest::keyClick(view(), Qt::Key_Left);
        QVERIFY(viewer().camera().yawDegrees() != yaw);
        const float pitch = viewer().camera().pitchDegrees();
        QTest::keyClick(view(), Qt::Key_Up);
        QVERIFY(viewer().camera().pitchDegrees() > pitch);
        const float distance = viewer().camera().distance();
        QTest::keyClick(view(), Qt::Key_PageUp);
        QVERIFY(viewer().camera().distance() < distance);
        QTest::keyClick(view(), Qt::Key_PageDown);
        QTest::keyClick(view(), Qt::Key_PageDown);
        QVERIFY(viewer().camera().distance() > distance);
    }

    void keysChangeTheFrame() {
        const QImage before = frame();
        QTest::keyClick(view(), Qt::Key_2);
        QTest::keyClick(view(), Qt::Key_F2);
        const QImage after = frame();
        QVERIFY(test::differingPixels(before, after) > 100);
    }

    void unknownKeysAreIgnored() {
        const QImage before = frame();
        QTest::keyClick(view(), Qt::Key_O);
        QTest::keyClick(view(), Qt::Key_End);
        QCOMPARE(test::differingPixels(before, frame()), 0);
    }

    void windowShowsTheSamePixelsAsTheHeadlessRenderer() {
        QTest::keyClick(view(), Qt::Key_2);
        QTest::keyClick(view(), Qt::Key_L);
        QTest::keyClick(view(), Qt::Key_F2);
        expectHeadlessFrame({"2", "l", "F2"});
    }

    // n, b and g reach the real widget, its menu items and panel boxes follow, and the window
    // shows what the headless renderer draws for the same keys (as `render --keys` does).
    void howItWorksViewsReachTheWidget() {
        QTest::keyClick(view(), Qt::Key_7);
        const QImage plain = frame();
        QTest::keyClick(view(), Qt::Key_N);
        QCOMPARE(viewer().normalsView(), NormalsView::Face);
        QVERIFY(window_->statusLine().contains("face normals"));
        auto* normalsBox = window_->panel()->findChild<QCheckBox*>("normals");
        QVERIFY(normalsBox != nullptr);
        QCOMPARE(normalsBox->checkState(), Qt::PartiallyChecked);
        QVERIFY(window_->findChild<QAction*>("normalsView")->text().contains("face"));
        QTest::keyClick(view(), Qt::Key_N);
        QCOMPARE(viewer().normalsView(), NormalsView::Vertex);
        QCOMPARE(normalsBox->checkState(), Qt::Checked);
        QTest::keyClick(view(), Qt::Key_G);
        QVERIFY(viewer().framesVisible());
        QVERIFY(window_->findChild<QAction*>("framesView")->isChecked());
        QVERIFY(window_->panel()->findChild<QCheckBox*>("frames")->isChecked());
        QVERIFY(test::differingPixels(plain, frame()) > 100);
        expectHeadlessFrame({"7", "n", "n", "g"});
        QTest::keyClick(view(), Qt::Key_B);
        QVERIFY(viewer().pickBufferVisible());
        QVERIFY(window_->findChild<QAction*>("pickBufferView")->isChecked());
        QVERIFY(window_->panel()->findChild<QCheckBox*>("pickBuffer")->isChecked());
        expectHeadlessFrame({"7", "n", "n", "g", "b"});
        // Picking still works in the pick buffer view.
        QTest::keyClick(view(), Qt::Key_2);
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, view()->rect().center());
        QVERIFY(viewer().selection().has_value());
        for (const Qt::Key key : {Qt::Key_N, Qt::Key_B, Qt::Key_G}) {
            QTest::keyClick(view(), key);
        }
        QCOMPARE(viewer().normalsView(), NormalsView::Off);
        QVERIFY(!viewer().pickBufferVisible());
        QVERIFY(!viewer().framesVisible());
    }

    void panelAndMenuTurnTheViewsOnAndOff() {
        auto* normalsBox = window_->panel()->findChild<QCheckBox*>("normals");
        normalsBox->click();
        QCOMPARE(viewer().normalsView(), NormalsView::Face);
        normalsBox->click();
        QCOMPARE(viewer().normalsView(), NormalsView::Vertex);
        normalsBox->click();
        QCOMPARE(viewer().normalsView(), NormalsView::Off);
        window_->findChild<QAction*>("normalsView")->trigger();
        QCOMPARE(viewer().normalsView(), NormalsView::Face);
        window_->panel()->findChild<QCheckBox*>("pickBuffer")->click();
        QVERIFY(viewer().pickBufferVisible());
        window_->findChild<QAction*>("pickBufferView")->trigger();
        QVERIFY(!viewer().pickBufferVisible());
        window_->findChild<QAction*>("framesView")->trigger();
        QVERIFY(viewer().framesVisible());
        window_->panel()->findChild<QCheckBox*>("frames")->click();
        QVERIFY(!viewer().framesVisible());
    }

    void leftDragTurnsTheCameraAndWheelMovesIt() {
        const float yaw = viewer().camera().yawDegrees();
        const float pitch = viewer().camera().pitchDegrees();
        const QPoint centre = view()->rect().center();
        QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, centre);
        QTest::mouseMove(view(), centre + QPoint(60, 20));
        QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, centre + QPoint(60, 20));
        QVERIFY(viewer().camera().yawDegrees() != yaw);
        QVERIFY(viewer().camera().pitchDegrees() > pitch);

        const float distance = viewer().camera().distance();
        QWheelEvent wheel(QPointF(centre), view()->mapToGlobal(QPointF(centre)), QPoint(),
                          QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view(), &wheel);
        QVERIFY(viewer().camera().distance() < distance);
    }

    void rightClickPicksATriangleAndTheBackgroundClearsIt() {
        QTest::keyClick(view(), Qt::Key_2);
        const QPoint centre = view()->rect().center();
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, centre);
        QVERIFY(viewer().selection().has_value());
        QVERIFY(viewer().selection()->triangle < 12U);
        const QImage picked = frame();
        const QRgb atCentre = picked.pixel(centre * view()->devicePixelRatioF());
        QCOMPARE(qRed(atCentre), 255);
        QCOMPARE(qGreen(atCentre), 255);
        QCOMPARE(qBlue(atCentre), 0);
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, QPoint(3, 3));
        QVERIFY(!viewer().selection().has_value());
    }

    void statusLineFollowsTheState() {
        QTest::keyClick(view(), Qt::Key_2);
        QVERIFY(window_->statusLine().contains("cube"));
        QVERIFY(window_->statusLine().contains("12 triangles"));
    }

    void aFailedLoadKeepsTheScene() {
        QTest::keyClick(view(), Qt::Key_2);
        const QString message = window_->openModel("/nonexistent/model.ply");
        QVERIFY(!message.isEmpty());
        QVERIFY(message.contains("/nonexistent/model.ply"));
        QCOMPARE(viewer().object(), 2);
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::ViewerWindowTest>(argc, argv);
}

#include "viewer_window_test.moc"
