// First contact: a model named on the command line or opened in the window is what is shown,
// lit, in the look of scene/opened_model_look.hpp; the window and `render` agree on it, and the
// built-in objects keep theirs.
#include <QImage>
#include <QTest>
#include <string>
#include <thread>

#include "../common/differing_pixels.hpp"
#include "app/commands/headless_view.hpp"
#include "app/io/model_loading.hpp"
#include "app/window/viewer_app.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "scene/status_text.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

namespace {

const std::string kCow = IGSTUDIO_DATA_MODELS "/meshes/cow.ply";

QImage toQImage(const RgbaImage& image) {
    return QImage(image.pixels.data(), image.width, image.height, image.width * 4,
                  QImage::Format_RGBA8888)
        .copy();
}

// What `render --model FILE --size WxH --keys KEYS` draws: the command's own view. On a thread
// of its own: glvnd allows one window-system API per thread, and this one has Qt's GLX context.
QImage rendered(const std::string& file, const QSize& size, const std::string& keys = "") {
    RgbaImage image;
    std::thread([&] {
        StateOptions options;
        options.width = size.width();
        options.height = size.height();
        options.modelFile = file;
        options.events = parseInputEvents(keys);
        HeadlessView view(options);
        view.draw(view.viewer().buildFrame());
        image = view.read();
    }).join();
    return toQImage(image);
}

// The seed's state with the file's model in object 6 (given, not opened), after `keys`.
QImage seedStateAfter(const std::string& file, const QSize& size,
                      std::initializer_list<const char*> keys) {
    LoadedModel model = loadViewerModel(file);
    Viewer viewer;
    viewer.setLoadedModel(model.mesh, model.name, model.texturedMesh);
    viewer.setViewportSize(size.width(), size.height());
    for (const char* key : keys) {
        viewer.pressKey(key);
    }
    RgbaImage image;
    std::thread([&] {
        HeadlessContext context;
        Renderer renderer;
        renderer.upload(model.mesh);
        Framebuffer target(Framebuffer::Kind::Colour, size.width(), size.height());
        renderer.render(viewer.buildFrame(), size.width(), size.height(), target.id());
        image = target.readColour();
    }).join();
    return toQImage(image);
}

}  // namespace

class FirstContactWindowTest : public WindowTest {
    Q_OBJECT

  private:
    // `igstudio FILE`: the window opened on a file, drawn.
    void openWindowOn(const std::string& file) {
        window_ = std::make_unique<MainWindow>();
        window_->resize(640, 520);
        QCOMPARE(showWithModel(*window_, file, loadViewerModelInBackground(file)), QString());
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QTRY_VERIFY(view()->framesDrawn() > 0);
    }

  private slots:
    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    // `render --model FILE` with no --keys: the seed's "6 F4" with light 1 off (k).
    void renderWithoutKeysShowsTheModelLitInTheWhiteLight() {
        const QSize size(320, 240);
        const QImage shown = rendered(kCow, size);
        QCOMPARE(test::differingPixels(shown, seedStateAfter(kCow, size, {"6", "F4", "k"})), 0);
        // Not the tetrahedron, not the seed's look.
        QVERIFY(test::differingPixels(shown, seedStateAfter(kCow, size, {})) > 1000);
        QVERIFY(test::differingPixels(shown, seedStateAfter(kCow, size, {"6"})) > 1000);
        QVERIFY(test::differingPixels(shown, seedStateAfter(kCow, size, {"6", "F4"})) > 1000);
    }

    // --keys start from the state the command line set up: F1 k is the seed's look, and the
    // built-in objects are as the seed shows them.
    void keysStartFromTheOpenedState() {
        const QSize size(320, 240);
        QCOMPARE(
            test::differingPixels(rendered(kCow, size, "F1 k"), seedStateAfter(kCow, size, {"6"})),
            0);
        QCOMPARE(test::differingPixels(rendered(kCow, size, "2 Left"),
                                       seedStateAfter(kCow, size, {"2", "Left"})),
                 0);
        QCOMPARE(test::differingPixels(rendered(kCow, size, "3 F3 6 k 5"),
                                       seedStateAfter(kCow, size, {"5", "F3"})),
                 0);
    }

    // The window opened on a file shows what `render --model FILE` draws.
    void theWindowOpenedOnAFileShowsWhatRenderDraws() {
        openWindowOn(kCow);
        QCOMPARE(viewer().object(), 6);
        QCOMPARE(viewer().fillStyle(), kOpenedModelLook.style);
        QVERIFY(viewer().lightEnabled(0));
        QVERIFY(!viewer().lightEnabled(1));
        QVERIFY2(window_->statusLine().contains("F1 k: the seed's look"),
                 qPrintable(window_->statusLine()));
        const QImage shown = frame();
        QCOMPARE(test::differingPixels(shown, rendered(kCow, shown.size())), 0);
    }

    // File > Open (and a drop, which opens the same way) while another style is on: the model
    // is shown lit; the built-in objects keep the look they had; 6 gives the model's back.
    void openingAFileOnAnotherStyleShowsItLit() {
        QVERIFY(openWindow());
        QTest::keyClick(view(), Qt::Key_2);
        QTest::keyClick(view(), Qt::Key_F2);
        QCOMPARE(window_->openModel(QString::fromStdString(kCow)), QString());
        QCOMPARE(viewer().object(), 6);
        QCOMPARE(viewer().fillStyle(), kOpenedModelLook.style);
        QVERIFY(!viewer().lightEnabled(1));
        QTest::keyClick(view(), Qt::Key_F3);
        QTest::keyClick(view(), Qt::Key_3);
        QCOMPARE(viewer().fillStyle(), FillStyle::Chess);
        QVERIFY(viewer().lightEnabled(1));
        QVERIFY(!window_->statusLine().contains("the seed's look"));
        QTest::keyClick(view(), Qt::Key_6);
        QCOMPARE(viewer().fillStyle(), FillStyle::FlatLit);
        QVERIFY(!viewer().lightEnabled(1));
        // F1 and k: the seed's look, in two key presses, as the status line says.
        QTest::keyClick(view(), Qt::Key_F1);
        QTest::keyClick(view(), Qt::Key_K);
        QCOMPARE(viewer().fillStyle(), FillStyle::Solid);
        QVERIFY(viewer().lightEnabled(0) && viewer().lightEnabled(1));
        QVERIFY(!window_->statusLine().contains("the seed's look"));
    }

    // A profile opened as a model: its points joined, a hint in the status line, and the key
    // o (pressed on the real widget) revolves it, drawing what `render --model FILE --keys o`
    // (and so `--profile FILE`) draws.
    void aProfileOpenedAsAModelIsRevolvedByItsKey() {
        const std::string peon = IGSTUDIO_DATA_MODELS "/profiles/peon.ply";
        openWindowOn(peon);
        QVERIFY(viewer().loadedModelIsProfile());
        QVERIFY2(
            window_->message().contains("a profile, its points joined in order (o revolves it)"),
            qPrintable(window_->message()));
        QCOMPARE(viewer().currentTriangleCount(), std::size_t(0));
        QTest::keyClick(view(), Qt::Key_O);
        QVERIFY(viewer().currentTriangleCount() > 0);
        QCOMPARE(QString::fromStdString(viewer().loadedModelName()),
                 QString("peon.ply revolved about Y"));
        const int drawn = view()->framesDrawn();
        QTRY_VERIFY(view()->framesDrawn() > drawn);
        const QImage shown = frame();
        QCOMPARE(test::differingPixels(shown, rendered(peon, shown.size(), "o")), 0);
    }

    // The window without a file: the seed's default scene, even with a last model reopened.
    void withoutAFileTheSeedsSceneIsShown() {
        QVERIFY(openWindow());
        QCOMPARE(window_->reopenLastModel(), QString());
        QCOMPARE(viewer().object(), 1);
        QCOMPARE(viewer().fillStyle(), FillStyle::Solid);
        QVERIFY(viewer().lightEnabled(0) && viewer().lightEnabled(1));
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::FirstContactWindowTest>(argc, argv);
}

#include "first_contact_window_test.moc"
