// The real window survives what users do to it: failed loads, absurd sizes, minimising,
// closing mid-animation, and thousands of random keys and mouse events.
#include <QApplication>
#include <QImage>
#include <QTest>
#include <QWheelEvent>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "../common/finite_matrix.hpp"
#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "scene/key_table.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

namespace {

// The Qt key that produces a key table name (the table's names are what keyNameOf returns).
std::optional<Qt::Key> qtKeyOf(std::string_view name) {
    static const std::pair<std::string_view, Qt::Key> kNamed[] = {
        {"Left", Qt::Key_Left},    {"Right", Qt::Key_Right}, {"Up", Qt::Key_Up},
        {"Down", Qt::Key_Down},    {"PgUp", Qt::Key_PageUp}, {"PgDown", Qt::Key_PageDown},
        {"Home", Qt::Key_Home},    {"+", Qt::Key_Plus},      {"-", Qt::Key_Minus},
        {"Escape", Qt::Key_Escape}};
    for (const auto& [key, code] : kNamed) {
        if (key == name) {
            return code;
        }
    }
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') {
        return static_cast<Qt::Key>(Qt::Key_A + (name[0] - 'a'));
    }
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') {
        return static_cast<Qt::Key>(Qt::Key_0 + (name[0] - '0'));
    }
    if (name.size() >= 2 && name[0] == 'F') {
        return static_cast<Qt::Key>(Qt::Key_F1 + std::stoi(std::string(name.substr(1))) - 1);
    }
    return std::nullopt;
}

using test::finite;

bool frameIsFinite(const Frame& frame) {
    bool ok = finite(frame.view) && finite(frame.projection) && std::isfinite(frame.eye.x) &&
              std::isfinite(frame.eye.y) && std::isfinite(frame.eye.z);
    for (const DrawItem& item : frame.items) {
        ok = ok && finite(item.model);
    }
    return ok;
}

}  // namespace

class ViewerRobustnessTest : public WindowTest {
    Q_OBJECT

  private:
    std::filesystem::path dir_;

    QString write(const std::string& name, const std::string& bytes) {
        const std::filesystem::path file = dir_ / name;
        std::ofstream(file, std::ios::binary) << bytes;
        return QString::fromStdString(file.string());
    }

    void wheel(const QPoint& at, int delta) {
        QWheelEvent event(QPointF(at), view()->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, delta),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view(), &event);
    }

  private slots:
    void initTestCase() {
        char name[] = "/tmp/igstudio-gui-XXXXXX";
        QVERIFY(mkdtemp(name) != nullptr);
        dir_ = name;
    }

    void cleanupTestCase() { std::filesystem::remove_all(dir_); }

    void init() { QVERIFY(openWindow()); }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    // Whatever is wrong with the file, the model on screen stays, pixel for pixel.
    void failedLoadsKeepTheCurrentScene() {
        QCOMPARE(window_->openModel(IGSTUDIO_DATA_MODELS "/meshes/beethoven.ply"), QString());
        QTest::keyClick(view(), Qt::Key_6);
        QTest::keyClick(view(), Qt::Key_F4);
        const QImage before = frame();
        const std::size_t triangles = viewer().currentTriangleCount();
        const std::string name = viewer().loadedModelName();
        const std::string header =
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n";
        std::string huge =
            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
            "property float x\nproperty float y\nproperty float z\nend_header\n";
        huge.resize(200, '\x01');
        const QString bad[] = {
            write("empty.ply", ""),
            write("nan.ply", header + "0 0 0\nnan 1 0\n0 1 0\n"),
            write("short.ply", header + "0 0 0\n"),
            write("huge.ply", huge),
            write("image.ply", "\x89PNG\r\n\x1a\n"),
            QString::fromStdString(dir_.string()),
            QString::fromStdString((dir_ / "missing.ply").string()),
        };
        for (const QString& file : bad) {
            const QString message = window_->openModel(file);
            QVERIFY2(message.contains(file), qPrintable(message));
            QCOMPARE(viewer().object(), 6);
            QCOMPARE(viewer().loadedModelName(), name);
            QCOMPARE(viewer().currentTriangleCount(), triangles);
            QVERIFY(frame() == before);
        }
    }

    // A 1x1 view draws, and coming back gives the very same frame as before.
    void resizeToOnePixelAndBack() {
        QTest::keyClick(view(), Qt::Key_7);
        QTest::keyClick(view(), Qt::Key_L);
        const QImage before = frame();
        const QSize size = view()->size();
        view()->setFixedSize(1, 1);
        const QImage tiny = frame();
        QCOMPARE(tiny.width() * tiny.height() >= 1, true);
        QCOMPARE(viewer().viewportWidth(), tiny.width());
        QCOMPARE(viewer().viewportHeight(), tiny.height());
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, QPoint(0, 0));
        wheel(QPoint(0, 0), 240);
        wheel(QPoint(0, 0), -240);
        view()->setFixedSize(size);
        // The 1x1 view was framed for its own shape and then zoomed, so the camera is no longer
        // as framed and the new size keeps it; Home frames for the size again.
        QTest::keyClick(view(), Qt::Key_Home);
        // The pick in the 1x1 view selected the triangle it showed (drawn yellow under its
        // lines): a pick on the background clears it.
        QVERIFY(viewer().selection().has_value());
        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, QPoint(4, size.height() - 4));
        QVERIFY(!viewer().selection().has_value());
        // Frames right after a wheel notch are drawn without anti-aliasing: compare the still one.
        QTRY_VERIFY(view()->viewStill());
        QVERIFY(frame() == before);
        view()->setMinimumSize(1, 1);
        view()->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
        // The whole window at its smallest (docks and menus squeeze the view), then back.
        window_->resize(1, 1);
        QVERIFY(!frame().isNull());
        window_->resize(640, 520);
        view()->setFixedSize(size);
        QVERIFY(frame() == before);
    }

    void minimiseAndRestore() {
        QTest::keyClick(view(), Qt::Key_5);
        QTest::keyClick(view(), Qt::Key_F3);
        const QImage before = frame();
        window_->showMinimized();
        QApplication::processEvents();
        QTest::keyClick(view(), Qt::Key_Left);
        QTest::keyClick(view(), Qt::Key_Right);
        window_->showNormal();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        QCOMPARE(viewer().object(), 5);
        QVERIFY(frame() == before);
    }

    // The animation timer fires into a window that is going away.
    void closeWhileAnimating() {
        QTest::keyClick(view(), Qt::Key_7);
        QTest::keyClick(view(), Qt::Key_A);
        QVERIFY(viewer().animating());
        const int drawn = view()->framesDrawn();
        QTRY_VERIFY(view()->framesDrawn() > drawn + 3);
        QVERIFY2(view()->glErrors().isEmpty(), qPrintable(view()->glErrors().join("; ")));
        window_->close();
        QApplication::processEvents();
        window_.reset();
        QApplication::processEvents();
    }

    // Seeded random keys from the key table and mouse events, sent to the real widget: no GL
    // error, nothing non-finite in any frame, every pick lands on an item or on nothing, every
    // inspection prints finite numbers.
    void monkey() {
        std::vector<Qt::Key> keys;
        for (const KeyBinding& binding : keyTable()) {
            // These two open a file dialog or write a file: not the view's own state.
            if (binding.action == Action::OpenModel || binding.action == Action::SaveScreenshot) {
                continue;
            }
            const std::optional<Qt::Key> key = qtKeyOf(binding.key);
            QVERIFY2(key.has_value(), binding.key.data());
            keys.push_back(*key);
        }
        QCOMPARE(window_->openModel(IGSTUDIO_DATA_MODELS "/meshes/ant.ply"), QString());
        std::mt19937 random(20261213);
        const auto below = [&](int n) {
            return std::uniform_int_distribution<int>(0, n - 1)(random);
        };
        const auto anywhere = [&] {
            return QPoint(below(view()->width()), below(view()->height()));
        };
        constexpr int kEvents = 4000;
        int hits = 0;
        const int framesBefore = view()->framesDrawn();
        for (int i = 0; i < kEvents; ++i) {
            switch (below(10)) {
                case 0: {
                    const QPoint from = anywhere();
                    QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, from);
                    QPoint at = from;
                    for (int step = below(5); step >= 0; --step) {
                        at += QPoint(below(81) - 40, below(81) - 40);
                        QTest::mouseMove(view(), at);
                    }
                    QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, at);
                    break;
                }
                case 1:
                    wheel(anywhere(), (below(11) - 5) * 120);
                    break;
                case 2: {
                    const int click = below(4);
                    if (click == 1) {
                        // Inspect a pixel: a line that names a triangle or none, all finite.
                        QTest::mouseClick(view(), Qt::RightButton, Qt::ControlModifier, anywhere());
                        QVERIFY(viewer().inspectedPixel().has_value());
                        const std::string line = viewer().inspectedPixel()->line;
                        QVERIFY2(line.starts_with("inspect: ") &&
                                     line.find("nan") == std::string::npos &&
                                     line.find("inf") == std::string::npos,
                                 line.c_str());
                    }
                    if (click == 0) {
                        QTest::mouseClick(view(), Qt::RightButton, Qt::NoModifier, anywhere());
                        if (viewer().selection()) {
                            ++hits;
                            QVERIFY(viewer().selection()->object <
                                    static_cast<std::uint32_t>(viewer().arraySize() *
                                                               viewer().arraySize()));
                            QVERIFY(viewer().selection()->triangle <
                                    viewer().currentTriangleCount());
                        }
                    }
                    break;
                }
                default:
                    QTest::keyClick(
                        view(),
                        keys[static_cast<std::size_t>(below(static_cast<int>(keys.size())))]);
                    break;
            }
            if (i % 50 == 0) {
                QApplication::processEvents();
                QVERIFY2(view()->glErrors().isEmpty(),
                         qPrintable(QString("event %1: ").arg(i) + view()->glErrors().join("; ")));
                const Frame built = viewer().buildFrame();
                QVERIFY2(frameIsFinite(built), qPrintable(QString("event %1").arg(i)));
                QVERIFY(std::isfinite(viewer().camera().distance()) &&
                        viewer().camera().distance() > 0.0F);
                QVERIFY(std::abs(viewer().camera().pitchDegrees()) <= Camera::kMaxPitchDegrees);
            }
        }
        QVERIFY(!frame().isNull());
        // The run did reach the pick pass and the paint path, not just the state.
        QVERIFY(hits > 0);
        QVERIFY(view()->framesDrawn() > framesBefore + kEvents / 100);
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::ViewerRobustnessTest>(argc, argv);
}

#include "viewer_robustness_test.moc"
