#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProcess>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <fstream>
#include <thread>

#include "../common/differing_pixels.hpp"
#include "app/io/model_loading.hpp"
#include "app/overlays/help_overlay.hpp"
#include "app/window/control_panel.hpp"
#include "app/window/main_window.hpp"
#include "app/window/settings_keys.hpp"
#include "app/window/viewer_app.hpp"
#include "app/window/viewer_widget.hpp"
#include "app/window/window_recorder.hpp"
#include "core/formats/model_reader.hpp"
#include "core/ply/ply_reader.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "scene/crane/crane.hpp"
#include "scene/status_text.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

namespace {

const QString kModels = IGSTUDIO_DATA_MODELS;

// Drags `files` onto `target` and drops them, as the window system delivers a drop.
bool dropFiles(QWidget* target, const QStringList& files) {
    QMimeData data;
    QList<QUrl> urls;
    for (const QString& file : files) {
        urls.append(QUrl::fromLocalFile(file));
    }
    data.setUrls(urls);
    const QPointF where(target->width() / 2.0, target->height() / 2.0);
    QDragEnterEvent enter(where.toPoint(), Qt::CopyAction, &data, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(target, &enter);
    if (!enter.isAccepted()) {
        return false;
    }
    QDropEvent drop(where, Qt::CopyAction, &data, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(target, &drop);
    return drop.isAccepted();
}

}  // namespace

// The window's features beyond the keys: overlay, panel, menus, files, drag and drop, settings.
class WindowFeaturesTest : public WindowTest {
    Q_OBJECT

  private:
    std::unique_ptr<QTemporaryDir> folder_;

    // Every event already posted, and those they post in turn, handled.
    static void settleEvents() {
        for (int round = 0; round < 4; ++round) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
        }
    }
    template <typename T>
    T* child(const char* name) {
        T* found = window_->findChild<T*>(name);
        if (found == nullptr) {
            qFatal("no child named %s", name);
        }
        return found;
    }

  private slots:
    void init() {
        QSettings().clear();
        folder_ = std::make_unique<QTemporaryDir>();
        QVERIFY(openWindow(QSize(900, 640)));
    }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
        folder_.reset();
    }

    void helpOverlayAppearsWithHAndGoesWithASecondH() {
        const QImage before = frame();
        QTest::keyClick(view(), Qt::Key_H);
        QVERIFY(viewer().helpVisible());
        const QImage shown = frame();
        // Text over a dark panel: a large part of the view changes.
        QVERIFY(test::differingPixels(before, shown) > before.width() * before.height() / 10);
        QVERIFY(child<QAction>("helpOverlay")->isChecked());
        QTest::keyClick(view(), Qt::Key_H);
        QCOMPARE(test::differingPixels(before, frame()), 0);
        QVERIFY(!child<QAction>("helpOverlay")->isChecked());
    }

    void helpOverlayInTheWindowEqualsTheHeadlessOne() {
        QTest::keyClick(view(), Qt::Key_H);
        const QImage shown = frame();
        Viewer headless;
        headless.pressKey("h");
        headless.setViewportSize(shown.width(), shown.height());
        const RgbaImage overlay =
            drawHelpOverlay(shown.width(), shown.height(), view()->devicePixelRatioF());
        RgbaImage image;
        // glvnd allows one window-system API per thread, and this one has Qt's GLX context.
        std::thread([&] {
            HeadlessContext context;
            Renderer renderer;
            renderer.setOverlay(overlay);
            Framebuffer target(Framebuffer::Kind::Colour, shown.width(), shown.height());
            renderer.render(headless.buildFrame(), shown.width(), shown.height(), target.id());
            image = target.readColour();
        }).join();
        const QImage drawn(image.pixels.data(), image.width, image.height, image.width * 4,
                           QImage::Format_RGBA8888);
        QCOMPARE(test::differingPixels(shown, drawn.convertToFormat(QImage::Format_RGBA8888)), 0);
    }

    void panelControlsChangeTheViewer() {
        auto* object = child<QComboBox>("object");
        QTest::keyClick(object, Qt::Key_Down);
        QCOMPARE(viewer().object(), 2);
        QTest::mouseClick(child<QCheckBox>("points"), Qt::LeftButton);
        QVERIFY(viewer().layers().points);
        QTest::mouseClick(child<QCheckBox>("fill"), Qt::LeftButton);
        QVERIFY(!viewer().layers().fill);
        QTest::keyClick(child<QComboBox>("style"), Qt::Key_End);
        QCOMPARE(viewer().fillStyle(), FillStyle::PhongLit);
        QTest::mouseClick(child<QCheckBox>("light1"), Qt::LeftButton);
        QVERIFY(!viewer().lightEnabled(1));
        QTest::keyClick(child<QComboBox>("material"), Qt::Key_End);
        QCOMPARE(viewer().materialIndex(), kMaterialCount - 1);
        QTest::keyClick(child<QComboBox>("projection"), Qt::Key_Down);
        QCOMPARE(viewer().camera().projection(), Projection::Parallel);
        QTest::mouseClick(child<QCheckBox>("array"), Qt::LeftButton);
        QVERIFY(viewer().arrayMode());
        child<QSpinBox>("arraySize")->setValue(7);
        QCOMPARE(viewer().arraySize(), 7);
        QTest::mouseClick(child<QCheckBox>("animation"), Qt::LeftButton);
        QVERIFY(viewer().animating());

        const Dof& trolley = viewer().crane().dof(1);
        QTest::keyClick(child<QSlider>("dof2"), Qt::Key_End);
        QCOMPARE(trolley.value(), trolley.max());
        QTest::keyClick(child<QSlider>("dof2"), Qt::Key_Home);
        QCOMPARE(trolley.value(), trolley.min());
        const double speed = viewer().crane().dof(0).speed();
        QTest::keyClick(child<QDoubleSpinBox>("dofSpeed1"), Qt::Key_Up);
        QCOMPARE(viewer().crane().dof(0).speed(), speed + viewer().crane().dof(0).speedStep());
        // The panel's change reaches the status line too.
        QVERIFY(window_->statusLine().contains("parallel"));
    }

    void statusLineShowsTheDofsAndTheFrameTime() {
        QTest::keyClick(view(), Qt::Key_Q);
        QVERIFY(window_->statusLine().contains(
            QString::fromStdString(dofText(viewer().crane().dof(0)))));
        QVERIFY(window_->statusLine().contains("slewing"));
        QVERIFY(window_->statusLine().contains("hook height"));
        view()->grabFramebuffer();
        QVERIFY(window_->frameTimeText().startsWith("frame "));
        QVERIFY(window_->frameTimeText().endsWith(" ms"));
    }

    // A resized view is drawn again at once, a second full frame of a big model: a longer
    // status line (the crane's degrees of freedom wrap it to two lines at this width) or a
    // longer frame time must not change the view's size.
    void theViewKeepsItsSizeWhenTheStatusLineChanges() {
        QCoreApplication::processEvents();
        const QSize before = view()->size();
        QTest::keyClick(view(), Qt::Key_7);
        QTest::keyClick(view(), Qt::Key_Q);
        view()->grabFramebuffer();
        QCoreApplication::processEvents();
        QVERIFY(window_->statusLine().contains("slewing"));
        QCOMPARE(view()->size(), before);
    }

    // `igstudio FILE`: a big model's frame takes a second, so the window's first frame must be
    // drawn once, at the size the view keeps. The model's longer state wraps the status line
    // onto another line at this width, which resizes the view once it is laid out.
    void aModelOpenedAtStartIsDrawnOnceAtTheViewsFinalSize() {
        window_ = std::make_unique<MainWindow>();
        window_->resize(900, 640);
        const std::string file = (kModels + "/meshes/beethoven.ply").toStdString();
        QCOMPARE(showWithModel(*window_, file, loadViewerModelInBackground(file)), QString());
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QTRY_VERIFY(view()->framesDrawn() > 0);
        settleEvents();
        QCOMPARE(view()->framesDrawn(), 1);
        QCOMPARE(viewer().object(), 6);
        const qreal ratio = view()->devicePixelRatioF();
        QCOMPARE(viewer().viewportWidth(), static_cast<int>(view()->width() * ratio));
        QCOMPARE(viewer().viewportHeight(), static_cast<int>(view()->height() * ratio));
    }

    // A file that fails to load at start (read on the worker thread) is named in the message;
    // the window opens on its default scene.
    void aModelThatFailsToLoadAtStartLeavesTheDefaultScene() {
        window_ = std::make_unique<MainWindow>();
        const int object = viewer().object();
        const std::string file = folder_->filePath("broken.ply").toStdString();
        std::ofstream(file)
            << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n";
        const QString message = showWithModel(*window_, file, loadViewerModelInBackground(file));
        QVERIFY2(message.contains("broken.ply"), qPrintable(message));
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QCOMPARE(viewer().object(), object);
        QTRY_VERIFY(view()->framesDrawn() > 0);
        const QImage drawn = frame();
        QImage background(drawn.size(), drawn.format());
        background.fill(drawn.pixelColor(0, 0));
        QVERIFY(test::differingPixels(drawn, background) > 1000);
    }

    // Each resize would draw a frame at once (QOpenGLWidget); a run of them, as a dragged window
    // edge sends, is drawn once, when the event loop is done with them.
    void resizesInARowAreDrawnOnce() {
        // In a parent without a layout: nothing else sizes the view.
        QWidget parent;
        parent.resize(500, 400);
        Viewer shown;
        auto* view = new ViewerWidget(shown, &parent);
        view->setGeometry(0, 0, 400, 300);
        parent.show();
        QVERIFY(QTest::qWaitForWindowExposed(&parent));
        QTRY_VERIFY(view->framesDrawn() > 0);
        settleEvents();
        const int drawn = view->framesDrawn();
        for (int step = 1; step <= 4; ++step) {
            view->resize(400 - 10 * step, 300 - 5 * step);
        }
        QCOMPARE(view->framesDrawn(), drawn);
        QTRY_VERIFY(view->framesDrawn() > drawn);
        settleEvents();
        QCOMPARE(view->framesDrawn(), drawn + 1);
        const qreal ratio = view->devicePixelRatioF();
        QCOMPARE(shown.viewportWidth(), static_cast<int>(360 * ratio));
        QCOMPARE(shown.viewportHeight(), static_cast<int>(280 * ratio));
        // Only the paint a resize makes at once is put off: a grab after one draws the scene.
        view->resize(330, 260);
        const QImage grabbed = view->grabFramebuffer();
        const QRgb background = grabbed.pixel(0, 0);
        int drawnPixels = 0;
        for (int y = 0; y < grabbed.height(); ++y) {
            for (int x = 0; x < grabbed.width(); ++x) {
                drawnPixels += grabbed.pixel(x, y) != background ? 1 : 0;
            }
        }
        QVERIFY(drawnPixels > 1000);
    }

    void keysUpdateThePanel() {
        QTest::keyClick(view(), Qt::Key_7);
        QCOMPARE(child<QComboBox>("object")->currentIndex(), 6);
        QTest::keyClick(view(), Qt::Key_L);
        QVERIFY(child<QCheckBox>("lines")->isChecked());
        QTest::keyClick(view(), Qt::Key_F4);
        QCOMPARE(child<QComboBox>("style")->currentIndex(),
                 static_cast<int>(FillStyle::GouraudLit));
        QTest::keyClick(view(), Qt::Key_J);
        QVERIFY(!child<QCheckBox>("light0")->isChecked());
        QTest::keyClick(view(), Qt::Key_M);
        QCOMPARE(child<QComboBox>("material")->currentIndex(), 1);
        QTest::keyClick(view(), Qt::Key_V);
        QCOMPARE(child<QComboBox>("projection")->currentIndex(), 1);
        QTest::keyClick(view(), Qt::Key_9);
        QTest::keyClick(view(), Qt::Key_Plus);
        QVERIFY(child<QCheckBox>("array")->isChecked());
        QCOMPARE(child<QSpinBox>("arraySize")->value(), 4);
        auto* slewing = child<QSlider>("dof1");
        const int position = slewing->value();
        QTest::keyClick(view(), Qt::Key_Q);
        QVERIFY(slewing->value() > position);
        const double speed = child<QDoubleSpinBox>("dofSpeed3")->value();
        QTest::keyClick(view(), Qt::Key_U);
        QVERIFY(child<QDoubleSpinBox>("dofSpeed3")->value() > speed);
        QCOMPARE(child<QDoubleSpinBox>("dofSpeed3")->value(), viewer().crane().dof(2).speed());
    }

    void viewMenuTogglesAxesPanelAndOverlay() {
        const QImage before = frame();
        child<QAction>("axes")->trigger();
        QVERIFY(!viewer().axesVisible());
        QVERIFY(test::differingPixels(before, frame()) > 0);
        QVERIFY(window_->panel()->isVisible());
        child<QAction>("panel")->trigger();
        QVERIFY(!window_->panel()->isVisible());
        child<QAction>("panel")->trigger();
        QVERIFY(window_->panel()->isVisible());
        child<QAction>("helpOverlay")->trigger();
        QVERIFY(viewer().helpVisible());
        child<QAction>("helpOverlay")->trigger();
        QVERIFY(!viewer().helpVisible());
    }

    void helpMenuShowsTheKeysAndAbout() {
        child<QAction>("keys")->trigger();
        auto* keys = child<QDialog>("keysDialog");
        QVERIFY(keys->isVisible());
        QVERIFY(keys->findChild<QPlainTextEdit*>()->toPlainText().contains("F12"));
        keys->close();
        child<QAction>("about")->trigger();
        auto* about = child<QMessageBox>("aboutBox");
        QVERIFY(about->isVisible());
        QVERIFY(about->text().contains(IGSTUDIO_VERSION));
        about->close();
    }

    void screenshotMenuAndF12SaveTimestampedPngs() {
        const QString previous = QDir::currentPath();
        QDir::setCurrent(folder_->path());
        child<QAction>("saveScreenshot")->trigger();
        QTest::keyClick(view(), Qt::Key_F12);
        QDir::setCurrent(previous);
        const QStringList shots = QDir(folder_->path()).entryList({"igstudio-*.png"}, QDir::Files);
        QCOMPARE(shots.size(), 2);
        QVERIFY(window_->message().contains(folder_->path()));
        const QImage shot(QDir(folder_->path()).filePath(shots.front()));
        QCOMPARE(shot.size(), frame().size());
    }

    // File > Record video: what the view shows, at the view's size, until stopped; the
    // message line counts the time. ffprobe reads the file back.
    void recordVideoRecordsTheViewUntilStopped() {
        QTest::keyClick(view(), Qt::Key_7);
        QTest::keyClick(view(), Qt::Key_A);
        const QString file = folder_->filePath("window.mp4");
        const QImage shown = frame();  // the size the recording keeps
        QCOMPARE(window_->startRecording(file), QString());
        QVERIFY(window_->recorder()->recording());
        QCOMPARE(child<QAction>("recordVideo")->text(), QString("Stop &video recording"));
        QTRY_VERIFY_WITH_TIMEOUT(window_->recorder()->frames() >= 8, 60000);
        QVERIFY(window_->message().startsWith("recording "));
        QCOMPARE(window_->stopRecording(), QString());
        QVERIFY(!window_->recorder()->recording());
        QVERIFY(window_->message().startsWith("recorded "));
        const int recorded = window_->recorder()->frames();
        QProcess probe;
        probe.start("ffprobe",
                    {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                     "stream=nb_read_frames,width,height", "-of", "csv=p=0", file});
        QVERIFY(probe.waitForFinished(60000));
        const QStringList facts = QString(probe.readAllStandardOutput()).trimmed().split(',');
        QCOMPARE(facts.size(), 3);
        QCOMPARE(facts[0].toInt(), shown.width() + shown.width() % 2);
        QCOMPARE(facts[1].toInt(), shown.height() + shown.height() % 2);
        QCOMPARE(facts[2].toInt(), recorded);
    }

    void recordingToAnUnknownFormatSaysSoAndRecordsNothing() {
        const QString file = folder_->filePath("window.avi");
        QVERIFY(window_->startRecording(file).contains(".mp4"));
        QVERIFY(!window_->recorder()->recording());
        QVERIFY(!QFileInfo::exists(file));
    }

    void exportWritesTheCurrentObject() {
        QTest::keyClick(view(), Qt::Key_7);
        const QString file = folder_->filePath("crane.ply");
        QCOMPARE(window_->exportCurrentObject(file), QString());
        const Mesh mesh = readPly(file.toStdString()).mesh;
        QCOMPARE(mesh.triangleCount(), viewer().currentTriangleCount());
        QVERIFY(window_->message().contains(file));
        QVERIFY(!window_->exportCurrentObject("/nonexistent/dir/x.ply").isEmpty());
    }

    // File > Export writes what `export` writes: a textured model as OBJ with its .mtl and a
    // copy of its image, so that it reopens textured; File > Open texture's image wins.
    void exportOfATexturedModelAsObjWritesItsMtlAndImage() {
        QCOMPARE(window_->openModel(kModels + "/formats/chess_cube.obj"), QString());
        const QString file = folder_->filePath("cube.obj");
        QCOMPARE(window_->exportCurrentObject(file), QString());
        const ModelReadResult back = loadModel(file.toStdString());
        QCOMPARE(back.textures.size(), std::size_t(1));
        QVERIFY(back.textures[0].file.has_value());
        QCOMPARE(QString::fromStdString(back.textures[0].file->filename().string()),
                 QString("cube-texture.jpg"));
        const auto bytesOf = [](const QString& name) {
            QFile in(name);
            return in.open(QIODevice::ReadOnly) ? in.readAll() : QByteArray();
        };
        QCOMPARE(bytesOf(folder_->filePath("cube-texture.jpg")),
                 bytesOf(kModels + "/textures/chess.jpg"));
        QCOMPARE(window_->openTexture(kModels + "/textures/UV.jpg"), QString());
        QCOMPARE(window_->exportCurrentObject(file), QString());
        QCOMPARE(bytesOf(folder_->filePath("cube-texture.jpg")),
                 bytesOf(kModels + "/textures/UV.jpg"));
    }

    void openProfileRevolvesIntoObject6() {
        QCOMPARE(window_->openProfile(kModels + "/profiles/peon.ply", "y", 12), QString());
        QCOMPARE(viewer().object(), 6);
        QVERIFY(window_->statusLine().contains("revolved"));
        QVERIFY(!window_->openProfile(kModels + "/profiles/peon.ply", "w", 12).isEmpty());
        QCOMPARE(viewer().object(), 6);
    }

    void droppingAPlyLoadsObject6() {
        QTest::keyClick(view(), Qt::Key_2);
        QVERIFY(dropFiles(window_.get(), {kModels + "/meshes/icosahedron_ascii.ply"}));
        QCOMPARE(viewer().object(), 6);
        QCOMPARE(viewer().currentTriangleCount(), std::size_t{20});
        QCOMPARE(QSettings().value(settings_keys::kLastDirectory).toString(),
                 QDir::cleanPath(kModels + "/meshes"));
    }

    void droppingAnStlOrATexturedObjLoadsObject6() {
        QTest::keyClick(view(), Qt::Key_2);
        QVERIFY(dropFiles(window_.get(), {kModels + "/formats/icosahedron_ascii.stl"}));
        QCOMPARE(viewer().object(), 6);
        QCOMPARE(viewer().currentTriangleCount(), std::size_t{20});
        // The OBJ's map_Kd becomes the texture: F5 shows it as --texture would.
        QTest::keyClick(view(), Qt::Key_F5);
        const QImage plain = frame();
        QVERIFY(dropFiles(window_.get(), {kModels + "/formats/chess_cube.obj"}));
        QCOMPARE(viewer().currentTriangleCount(), std::size_t{12});
        const QImage textured = frame();
        QCOMPARE(window_->openTexture(kModels + "/textures/chess.jpg"), QString());
        QCOMPARE(test::differingPixels(textured, frame()), 0);
        QVERIFY(test::differingPixels(plain, textured) > 1000);
    }

    void droppingAnImageSetsTheTexture() {
        QTest::keyClick(view(), Qt::Key_8);
        QTest::keyClick(view(), Qt::Key_F5);
        const QImage before = frame();
        QVERIFY(dropFiles(window_.get(), {kModels + "/textures/UV.jpg"}));
        QVERIFY(window_->message().contains("UV.jpg"));
        QVERIFY(test::differingPixels(before, frame()) > 1000);
    }

    void droppingOtherFilesIsRefused() {
        QTest::keyClick(view(), Qt::Key_2);
        QVERIFY(!dropFiles(window_.get(), {kModels + "/README.md"}));
        QCOMPARE(viewer().object(), 2);
        QVERIFY(window_->openDroppedFile(kModels + "/README.md").contains("README.md"));
        QCOMPARE(viewer().object(), 2);
    }

    void upAxisItemsTurnTheViewAndStayForTheSession() {
        QCOMPARE(window_->openModel(kModels + "/meshes/icosahedron_ascii.ply"), QString());
        QVERIFY(child<QAction>("up+Y")->isChecked());
        const QImage upright = frame();
        child<QAction>("up+Z")->trigger();
        QCOMPARE(viewer().upAxis(), UpAxis::PlusZ);
        QVERIFY(child<QAction>("up+Z")->isChecked());
        QVERIFY(!child<QAction>("up+Y")->isChecked());
        QVERIFY(test::differingPixels(upright, frame(), 24) > 200);
        // Another model keeps the choice, and is shown turned by it.
        QCOMPARE(window_->openModel(kModels + "/meshes/airplane.ply"), QString());
        QCOMPARE(viewer().upAxis(), UpAxis::PlusZ);
        QVERIFY(child<QAction>("up+Z")->isChecked());
        const QImage turned = frame();
        child<QAction>("up+Y")->trigger();
        QCOMPARE(viewer().upAxis(), UpAxis::PlusY);
        QVERIFY(test::differingPixels(turned, frame(), 24) > 200);
        for (const char* name : {"up+X", "up-X", "up-Y", "up+Z", "up-Z"}) {
            child<QAction>(name)->trigger();
            QCOMPARE(viewer().upAxis(), *parseUpAxis(std::string_view(name).substr(2)));
            QVERIFY(!child<QAction>("up+Y")->isChecked());
        }
        // Kept while the program runs, not across runs: a new window starts with +Y.
        window_->close();
        MainWindow again;
        QCOMPARE(again.viewer().upAxis(), UpAxis::PlusY);
    }

    void settingsRememberGeometryAndLastModel() {
        window_->resize(700, 500);
        const QSize size = window_->size();
        QCOMPARE(window_->openModel(kModels + "/meshes/icosahedron_ascii.ply"), QString());
        window_->close();
        QCOMPARE(QSettings().value(settings_keys::kLastModel).toString(),
                 QDir::cleanPath(kModels + "/meshes/icosahedron_ascii.ply"));
        MainWindow again;
        QCOMPARE(again.size(), size);
    }

    // The pick under a logical widget point is the headless pick at the device pixel under it.
    void pickingUsesDevicePixels() {
        QTest::keyClick(view(), Qt::Key_5);
        const QPoint point(view()->width() / 2 + 7, view()->height() / 2 - 11);
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, point);
        QVERIFY(viewer().selection().has_value());
        const qreal ratio = view()->devicePixelRatioF();
        const int width = static_cast<int>(view()->width() * ratio);
        const int height = static_cast<int>(view()->height() * ratio);
        Viewer headless;
        headless.pressKey("5");
        headless.setViewportSize(width, height);
        std::optional<PickHit> hit;
        std::thread([&] {
            HeadlessContext context;
            Renderer renderer;
            Framebuffer target(Framebuffer::Kind::Colour, width, height);
            hit = renderer.pick(headless.buildFrame(), width, height,
                                static_cast<int>(point.x() * ratio),
                                static_cast<int>(point.y() * ratio), target.id());
        }).join();
        QVERIFY(hit.has_value());
        QCOMPARE(viewer().selection()->triangle, hit->triangle);
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::WindowFeaturesTest>(argc, argv, "window-features");
}

#include "window_features_test.moc"
