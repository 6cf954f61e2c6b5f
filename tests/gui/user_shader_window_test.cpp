#include <QFile>
#include <QImage>
#include <QLayout>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "app/commands/state_options.hpp"
#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

// The user's shader in the real window: the file is watched, saving it redraws, an error keeps
// the last good picture and names the user's line, F9 shows the built-in lighting; and a
// watched model is reloaded keeping the camera, and survives a truncated write. Every wait is
// for a condition (QTRY_*), never a fixed time.
class UserShaderWindowTest : public WindowTest {
    Q_OBJECT

  private:
    QTemporaryDir folder_;

    // Writes `text` as an editor saving it does: a new file renamed over the old one.
    QString save(const QString& name, const QByteArray& text) {
        const QString path = folder_.filePath(name);
        QSaveFile file(path);
        file.open(QIODevice::WriteOnly);
        file.write(text);
        file.commit();
        return path;
    }

    // Writes `bytes` over the file in place, as a program writing it slowly would.
    void overwrite(const QString& path, const QByteArray& bytes) {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(bytes);
    }

    static QByteArray constantShader(const char* colour) {
        return QByteArray("// a constant colour\nvoid main() {\n    fragColour = vec4(") + colour +
               ", 1.0);\n}\n";
    }

    QColor middle() {
        const QImage image = frame();
        return image.pixelColor(image.width() / 2, image.height() / 2);
    }

    // Where the panel over the view goes: along the view's bottom edge, from its left.
    static QRect panelBand(const QImage& image) {
        return {image.width() / 20, image.height() - image.height() / 12, image.width() / 4,
                image.height() / 20};
    }

    // The status line wraps long messages (a file's path), which changes the view's height and
    // so the whole picture: hidden, it leaves frames taken before and after a message alike.
    void keepTheViewsSize() {
        window_->statusBar()->hide();
        window_->layout()->activate();
    }

    QImage stillFrame() {
        return view()->grabStillFrame().convertToFormat(QImage::Format_RGBA8888);
    }

    // Ctrl + right click at a pixel of the view's framebuffer; returns the line reported.
    QString inspect(const QPoint& pixel) {
        const qreal ratio = view()->devicePixelRatioF();
        QSignalSpy reported(view(), &ViewerWidget::inspectReported);
        QTest::mouseClick(view(), Qt::RightButton, Qt::ControlModifier,
                          QPoint(qRound(pixel.x() / ratio), qRound(pixel.y() / ratio)));
        return reported.count() == 1 ? reported.front().front().toString() : QString();
    }

    // How many rows the inspection box over the view spans: the rows where the frame with it
    // differs from the frame without it (Escape).
    int boxRows() {
        const QImage boxed = stillFrame();
        QTest::keyClick(view(), Qt::Key_Escape);
        const QImage plain = stillFrame();
        int first = -1;
        int last = -1;
        for (int y = 0; y < plain.height(); ++y) {
            if (differing(boxed, plain, QRect(0, y, plain.width(), 1)) > 0) {
                first = first < 0 ? y : first;
                last = y;
            }
        }
        return first < 0 ? 0 : last - first + 1;
    }

    // The difference of an inspect line with the user's colour: "difference R,G,B (/255)".
    static std::optional<std::array<double, 3>> differenceOf(const QString& line) {
        static const QRegularExpression difference(
            " yours [0-9.]+,[0-9.]+,[0-9.]+ difference ([-+0-9.]+),([-+0-9.]+),([-+0-9.]+) "
            "\\(/255\\)$");
        const QRegularExpressionMatch match = difference.match(line);
        if (!match.hasMatch()) {
            return std::nullopt;
        }
        return std::array<double, 3>{match.captured(1).toDouble(), match.captured(2).toDouble(),
                                     match.captured(3).toDouble()};
    }

    // The half of the view above the panel, where the model is drawn.
    static QRect upperHalf(const QImage& image) {
        return {0, 0, image.width(), image.height() / 2};
    }

  private slots:
    void init() {
        QVERIFY(folder_.isValid());
        QVERIFY(openWindow());
        QTest::keyClick(view(), Qt::Key_5);
    }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    void savingTheShaderRedrawsWithIt() {
        const QString shader = save("mine.frag", constantShader("1.0, 0.0, 0.0"));
        QVERIFY(window_->openShader(shader).isEmpty());
        QTRY_COMPARE(middle(), QColor(255, 0, 0));
        QVERIFY2(window_->statusLine().contains("your shader: mine.frag"),
                 qPrintable(window_->statusLine()));
        save("mine.frag", constantShader("0.0, 0.0, 1.0"));
        QTRY_COMPARE(middle(), QColor(0, 0, 255));
    }

    void anErrorKeepsTheLastGoodPictureAndNamesTheUsersLine() {
        const QString shader = save("mine.frag", constantShader("0.0, 1.0, 0.0"));
        QVERIFY(window_->openShader(shader).isEmpty());
        QTRY_COMPARE(middle(), QColor(0, 255, 0));
        save("mine.frag",
             "// a constant colour\nvoid main() {\n    fragColour = vec4(grean, 1.0);\n}\n");
        QTRY_VERIFY2(window_->statusLine().contains("mine.frag:3:"),
                     qPrintable(window_->statusLine()));
        QVERIFY(window_->statusLine().contains("grean"));
        QVERIFY(window_->statusLine().endsWith("(the last good shader is drawn)"));
        QVERIFY(window_->message().contains("does not compile"));
        QCOMPARE(middle(), QColor(0, 255, 0));
        // Fixed, the message goes and the new shader draws.
        save("mine.frag", constantShader("1.0, 1.0, 0.0"));
        QTRY_COMPARE(middle(), QColor(255, 255, 0));
        QVERIFY(!window_->statusLine().contains("mine.frag:3:"));
    }

    // The driver's message is drawn over the view, on the user's line, in a band along the
    // bottom edge: the model above is still drawn with the last good shader. A save that builds
    // takes the panel away.
    void anErrorIsShownInTheViewUntilASaveBuilds() {
        keepTheViewsSize();
        const QString shader = save("mine.frag", constantShader("0.0, 1.0, 0.0"));
        QVERIFY(window_->openShader(shader).isEmpty());
        QTRY_COMPARE(middle(), QColor(0, 255, 0));
        const QImage good = frame();
        QVERIFY(view()->shaderProblem().isEmpty());

        save("mine.frag",
             "// a constant colour\nvoid main() {\n    fragColour = vec4(grean, 1.0);\n}\n");
        QTRY_VERIFY(!view()->shaderProblem().isEmpty());
        const QStringList problem = view()->shaderProblem();
        QVERIFY2(problem.front().contains("mine.frag does not compile"),
                 qPrintable(problem.front()));
        QVERIFY2(problem.at(1).contains("/mine.frag:3:") && problem.at(1).contains("grean"),
                 qPrintable(problem.join('\n')));
        QCOMPARE(problem.back(), QString("the last good shader is drawn until a save builds"));
        const QImage broken = frame();
        const QRect band = panelBand(broken);
        QVERIFY(differing(good, broken, band) > band.width() * band.height() / 2);
        QCOMPARE(differing(good, broken, upperHalf(broken)), 0);
        QCOMPARE(middle(), QColor(0, 255, 0));

        save("mine.frag", constantShader("0.0, 1.0, 0.0"));
        QTRY_VERIFY(view()->shaderProblem().isEmpty());
        QCOMPARE(frame(), good);
    }

    // A long log is cut to a few lines; with no good shader yet, the built-in lighting draws.
    void aLongLogIsCutAndTheBuiltInLightingDrawsWithoutAGoodShader() {
        keepTheViewsSize();
        QTest::keyClick(view(), Qt::Key_F8);
        const QImage builtIn = frame();
        QByteArray text = "void main() {\n";
        for (const char* name : {"aa", "bb", "cc", "dd", "ee", "ff", "gg"}) {
            text += QByteArray("    vec3 ") + name + "_ = " + name + ";\n";
        }
        text += "    fragColour = vec4(aa_ + bb_ + cc_ + dd_ + ee_ + ff_ + gg_, 1.0);\n}\n";
        const QString shader = save("many.frag", text);
        window_->openShader(shader);
        QTRY_VERIFY(!view()->shaderProblem().isEmpty());
        const QStringList problem = view()->shaderProblem();
        // The heading, four of the log's fourteen lines, how many more, what is drawn.
        QCOMPARE(problem.size(), 7);
        QVERIFY2(problem.at(1).contains("/many.frag:2:"), qPrintable(problem.join('\n')));
        QCOMPARE(problem.at(5), QString("... 10 more lines"));
        QCOMPARE(problem.back(), QString("the built-in lighting is drawn until a save builds"));
        QVERIFY2(window_->statusLine().endsWith("(the built-in lighting is drawn)"),
                 qPrintable(window_->statusLine()));
        const QImage broken = frame();
        QCOMPARE(differing(builtIn, broken, upperHalf(broken)), 0);
        const QRect band = panelBand(broken);
        QVERIFY(differing(builtIn, broken, band) > band.width() * band.height() / 2);
    }

    // Inspecting a pixel drawn by the user's shader gives its colour beside the reference's, in
    // the line and in two more rows of the box: the seed's Phong is within 1/255 of it.
    void inspectGivesTheUsersColourBesideTheReference() {
        keepTheViewsSize();
        QTest::keyClick(view(), Qt::Key_F8);
        QFile seed(IGSTUDIO_DATA_SHADERS "/seed_phong.frag");
        QVERIFY(seed.open(QIODevice::ReadOnly));
        const QByteArray seedText = seed.readAll();
        QVERIFY(window_->openShader(save("seed_phong.frag", seedText)).isEmpty());
        QTRY_VERIFY(window_->statusLine().contains("your shader: seed_phong.frag"));
        const QImage image = frame();
        const QPoint centre(image.width() / 2, image.height() / 2);
        const QString line = inspect(centre);
        const std::optional<std::array<double, 3>> difference = differenceOf(line);
        QVERIFY2(difference, qPrintable(line));
        for (const double channel : *difference) {
            QVERIFY2(std::abs(channel) <= 1.0, qPrintable(line));
        }
        QCOMPARE(viewer().inspectedPixel()->line, line.toStdString());
        const int yoursRows = boxRows();

        QTest::keyClick(view(), Qt::Key_F9);
        const QString reference = inspect(centre);
        QVERIFY2(reference.contains(" total ") && !reference.contains("yours"),
                 qPrintable(reference));
        const int referenceRows = boxRows();
        // "yours" and "difference", a line of 12-pixel text each.
        const qreal ratio = view()->devicePixelRatioF();
        QVERIFY2(yoursRows - referenceRows >= 24 * ratio && yoursRows - referenceRows <= 40 * ratio,
                 qPrintable(QString("%1 %2").arg(yoursRows).arg(referenceRows)));

        // A save builds a new picture: the box, which described the one before, goes.
        QTest::keyClick(view(), Qt::Key_F9);
        QVERIFY(differenceOf(inspect(centre)));
        QVERIFY(viewer().inspectedPixel());
        save("seed_phong.frag", seedText + "// saved again\n");
        QTRY_VERIFY(!viewer().inspectedPixel());
    }

    // The deliberately wrong shader: at the pixel where its picture differs most from the
    // built-in lighting's (the highlight), inspect gives that difference.
    void inspectGivesTheWrongShadersDifferenceWhereItsBugIs() {
        keepTheViewsSize();
        QTest::keyClick(view(), Qt::Key_F8);
        QVERIFY(window_->openShader(IGSTUDIO_DATA_SHADERS "/wrong_highlight.frag").isEmpty());
        QTRY_VERIFY(window_->statusLine().contains("your shader: wrong_highlight.frag"));
        const QImage yours = stillFrame();
        QTest::keyClick(view(), Qt::Key_F9);
        const QImage builtIn = stillFrame();
        QTest::keyClick(view(), Qt::Key_F9);
        QPoint worst;
        int largest = 0;
        for (int y = 0; y < yours.height(); ++y) {
            for (int x = 0; x < yours.width(); ++x) {
                const QColor a = yours.pixelColor(x, y);
                const QColor b = builtIn.pixelColor(x, y);
                const int most =
                    std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                              std::abs(a.blue() - b.blue())});
                if (most > largest) {
                    largest = most;
                    worst = QPoint(x, y);
                }
            }
        }
        QVERIFY(largest > 30);
        const QString line = inspect(worst);
        const std::optional<std::array<double, 3>> difference = differenceOf(line);
        QVERIFY2(difference, qPrintable(line));
        const QColor a = yours.pixelColor(worst);
        const QColor b = builtIn.pixelColor(worst);
        const std::array<int, 3> expected = {a.red() - b.red(), a.green() - b.green(),
                                             a.blue() - b.blue()};
        for (std::size_t c = 0; c < 3; ++c) {
            QVERIFY2(std::abs((*difference)[c] - expected[c]) <= 1.5, qPrintable(line));
        }
    }

    void f9ShowsTheBuiltInLightingAndBack() {
        QTest::keyClick(view(), Qt::Key_F8);
        const QColor builtIn = middle();
        const QString shader = save("mine.frag", constantShader("1.0, 0.0, 1.0"));
        QVERIFY(window_->openShader(shader).isEmpty());
        QTRY_COMPARE(middle(), QColor(255, 0, 255));
        QTest::keyClick(view(), Qt::Key_F9);
        QCOMPARE(middle(), builtIn);
        QVERIFY(window_->statusLine().contains("the built-in lighting"));
        QTest::keyClick(view(), Qt::Key_F9);
        QCOMPARE(middle(), QColor(255, 0, 255));
    }

    // A frame with the user's shader over the limit (0 here: every frame) falls back to the
    // built-in lighting, with a message, until the shader is saved again.
    void aFrameOverTheLimitFallsBackToTheBuiltInLighting() {
        keepTheViewsSize();
        QTest::keyClick(view(), Qt::Key_F8);
        const QColor builtIn = middle();
        view()->setUserShaderFrameLimit(0.0, 0.0);
        const QString shader = save("mine.frag", constantShader("1.0, 0.0, 1.0"));
        QVERIFY(window_->openShader(shader).isEmpty());
        QTRY_VERIFY2(window_->statusLine().contains("your shader took"),
                     qPrintable(window_->statusLine()));
        QCOMPARE(middle(), builtIn);
        // The verdict is shown in the view too, naming the file.
        const QStringList problem = view()->shaderProblem();
        QVERIFY2(problem.size() == 3 && problem.front().contains("mine.frag is too slow") &&
                     problem.at(1).startsWith("your shader took "),
                 qPrintable(problem.join('\n')));
        const QImage suspended = frame();
        view()->setUserShaderFrameLimit(1e9, 0.0);
        save("mine.frag", constantShader("0.0, 1.0, 1.0"));
        QTRY_COMPARE(middle(), QColor(0, 255, 255));
        QVERIFY(view()->shaderProblem().isEmpty());
        // The band the panel took shows the view again: the same as with the built-in lighting.
        QTest::keyClick(view(), Qt::Key_F9);
        const QImage after = frame();
        QCOMPARE(after.size(), suspended.size());
        QCOMPARE(differing(suspended, after, upperHalf(after)), 0);
        const QRect band = panelBand(after);
        QVERIFY(differing(suspended, after, band) > band.width() * band.height() / 2);
    }

    void aWatchedModelIsReloadedKeepingTheCameraAndSurvivesATruncatedWrite() {
        QFile cow(IGSTUDIO_DATA_MODELS "/meshes/cow.ply");
        QVERIFY(cow.open(QIODevice::ReadOnly));
        const QByteArray cowBytes = cow.readAll();
        QFile ant(IGSTUDIO_DATA_MODELS "/meshes/ant.ply");
        QVERIFY(ant.open(QIODevice::ReadOnly));
        const QByteArray antBytes = ant.readAll();
        const QString model = save("model.ply", cowBytes);
        QVERIFY(window_->openModel(model).isEmpty());
        window_->watchModel(model);
        QTest::keyClick(view(), Qt::Key_Left);
        QTest::keyClick(view(), Qt::Key_PageUp);
        const glm::mat4 camera = viewer().camera().viewMatrix();
        const auto triangles = [&] {
            return viewer().buildFrame().items.at(0).mesh->triangleCount();
        };
        QCOMPARE(triangles(), std::size_t(5804));

        overwrite(model, antBytes);
        QTRY_COMPARE(triangles(), std::size_t(912));
        QVERIFY(window_->message().contains("reloaded"));
        QVERIFY(viewer().camera().viewMatrix() == camera);

        // Cut off half-way, the file does not load: the ant stays, and the message says so.
        overwrite(model, cowBytes.left(cowBytes.size() / 2));
        QTRY_VERIFY2(window_->message().contains("the model before stays"),
                     qPrintable(window_->message()));
        QCOMPARE(triangles(), std::size_t(912));
        QVERIFY(viewer().camera().viewMatrix() == camera);
    }

    // What is watched is what object 6 shows: with --watch, a model or profile opened later
    // moves the watch to its file. The file shown before is no longer followed: written first,
    // its change would have settled before the opened file's, which the view then shows.
    // A model with a shader, opened in the window, is in the style `render --model M --shader S`
    // draws: one rule for both (scene/user_shader_look.hpp).
    void aModelAndAShaderOpenInTheStyleTheCommandsDrawThem() {
        for (const char* model : {"/meshes/beethoven.ply", "/formats/chess_cube.obj"}) {
            const QString file = QString(IGSTUDIO_DATA_MODELS) + model;
            QVERIFY(window_->openModel(file).isEmpty());
            QVERIFY(window_->openShader(QString(IGSTUDIO_DATA_SHADERS) + "/toon.frag").isEmpty());
            StateOptions options;
            options.modelFile = file.toStdString();
            options.shaderFile = IGSTUDIO_DATA_SHADERS "/toon.frag";
            Viewer commands;
            (void)applyStateOptions(commands, options);
            QCOMPARE(viewer().fillStyle(), commands.fillStyle());
        }
    }

    void theWatchFollowsTheFileOpenedAfterIt() {
        const auto bytesOf = [](const QString& file) {
            QFile in(file);
            return in.open(QIODevice::ReadOnly) ? in.readAll() : QByteArray();
        };
        const QByteArray cowBytes = bytesOf(IGSTUDIO_DATA_MODELS "/meshes/cow.ply");
        const QByteArray antBytes = bytesOf(IGSTUDIO_DATA_MODELS "/meshes/ant.ply");
        const QByteArray icosahedronBytes =
            bytesOf(IGSTUDIO_DATA_MODELS "/meshes/icosahedron_ascii.ply");
        const QString first = save("first.ply", cowBytes);
        const QString opened = save("opened.ply", antBytes);
        QVERIFY(window_->openModel(first).isEmpty());
        window_->watchModel(first);
        const auto triangles = [&] {
            return viewer().buildFrame().items.at(0).mesh->triangleCount();
        };
        QVERIFY(window_->openModel(opened).isEmpty());
        QCOMPARE(window_->watchedModel(), opened);
        QCOMPARE(triangles(), std::size_t(912));

        overwrite(first, icosahedronBytes);
        overwrite(opened, cowBytes);
        QTRY_COMPARE(triangles(), std::size_t(5804));
        QVERIFY2(window_->message().contains("reloaded " + opened), qPrintable(window_->message()));
        QCOMPARE(QString::fromStdString(viewer().loadedModelName()), QString("opened.ply"));

        // A profile opened then is watched as the profile it is, revolved as it was opened.
        const QString profile =
            save("profile.ply", bytesOf(IGSTUDIO_DATA_MODELS "/profiles/peon.ply"));
        QVERIFY(window_->openProfile(profile, "y", 12).isEmpty());
        QCOMPARE(window_->watchedModel(), profile);
        const std::size_t cup =
            loadProfile(IGSTUDIO_DATA_MODELS "/profiles/cup.ply", "y", 12).mesh->triangleCount();
        QVERIFY(cup != triangles());
        overwrite(opened, antBytes);
        overwrite(profile, bytesOf(IGSTUDIO_DATA_MODELS "/profiles/cup.ply"));
        QTRY_COMPARE(triangles(), cup);
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::UserShaderWindowTest>(argc, argv);
}

#include "user_shader_window_test.moc"
