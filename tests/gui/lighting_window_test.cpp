#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include "../common/differing_pixels.hpp"
#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "scene/lighting.hpp"
#include "window_test.hpp"
#include "window_test_main.hpp"

namespace igstudio {

// Lights, materials and textures through the real window: real key events and image files.
class LightingWindowTest : public WindowTest {
    Q_OBJECT

  private:
    QTemporaryDir folder_;

    // A solid-colour PNG in the test's folder.
    QString imageFile(const QString& name, QColor colour) {
        QImage image(32, 32, QImage::Format_RGB32);
        image.fill(colour);
        const QString path = folder_.filePath(name);
        image.save(path);
        return path;
    }

  private slots:
    void init() {
        QVERIFY(folder_.isValid());
        QVERIFY(openWindow());
    }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
    }

    void lightAndMaterialKeysChangeTheStateTheStatusAndTheFrame() {
        QTest::keyClick(view(), Qt::Key_5);
        QTest::keyClick(view(), Qt::Key_F4);
        QVERIFY(viewer().lightEnabled(0));
        QVERIFY(viewer().lightEnabled(1));
        QVERIFY(window_->statusLine().contains("lights 01"));
        QImage before = frame();

        QTest::keyClick(view(), Qt::Key_J);
        QVERIFY(!viewer().lightEnabled(0));
        QVERIFY(window_->statusLine().contains("lights -1"));
        QImage after = frame();
        QVERIFY(test::differingPixels(before, after) > 1000);

        before = after;
        QTest::keyClick(view(), Qt::Key_K);
        QVERIFY(!viewer().lightEnabled(1));
        QVERIFY(window_->statusLine().contains("lights --"));
        after = frame();
        QVERIFY(test::differingPixels(before, after) > 1000);

        QTest::keyClick(view(), Qt::Key_J);
        QTest::keyClick(view(), Qt::Key_K);
        QVERIFY(viewer().lightEnabled(0) && viewer().lightEnabled(1));
        for (int material = 1; material <= 3; ++material) {
            before = frame();
            const QString name = QString::fromUtf8(
                materials()[static_cast<std::size_t>(viewer().materialIndex())].name.data());
            QVERIFY(window_->statusLine().contains("material " + name));
            QTest::keyClick(view(), Qt::Key_M);
            QCOMPARE(viewer().materialIndex(), material % 3);
            QVERIFY(test::differingPixels(before, frame()) > 1000);
        }
    }

    void openTextureShowsTheImageOnTheChessBoard() {
        viewer().setAxesVisible(false);  // they cross the board's centre
        QTest::keyClick(view(), Qt::Key_8);
        QTest::keyClick(view(), Qt::Key_F5);
        QVERIFY(!window_->statusLine().contains("no texture coordinates"));
        const QImage checker = frame();
        QCOMPARE(window_->openTexture(imageFile("green.png", QColor(0, 255, 0))), QString());
        const QImage green = frame();
        QVERIFY(test::differingPixels(checker, green) > 1000);
        const QRgb centre = green.pixel(green.width() / 2, green.height() / 2);
        QCOMPARE(qRed(centre), 0);
        QCOMPARE(qGreen(centre), 255);
        QCOMPARE(qBlue(centre), 0);
    }

    void aMissingTextureGivesAMessageAndKeepsTheCurrentOne() {
        QTest::keyClick(view(), Qt::Key_8);
        QTest::keyClick(view(), Qt::Key_F5);
        const QImage before = frame();
        const QString message = window_->openTexture("/nonexistent/picture.png");
        QVERIFY(message.contains("/nonexistent/picture.png"));
        QCOMPARE(test::differingPixels(before, frame()), 0);
        // Not an image at all: the same.
        const QString junk = folder_.filePath("junk.png");
        QFile file(junk);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("this is no PNG");
        file.close();
        QVERIFY(window_->openTexture(junk).contains(junk));
        QCOMPARE(test::differingPixels(before, frame()), 0);
    }

    void anObjectWithoutTextureCoordinatesSaysSoInTheTexturedModes() {
        QTest::keyClick(view(), Qt::Key_2);
        QTest::keyClick(view(), Qt::Key_F6);
        QVERIFY(window_->statusLine().contains("no texture coordinates"));
        QTest::keyClick(view(), Qt::Key_8);
        QVERIFY(!window_->statusLine().contains("no texture coordinates"));
    }
};

}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runWindowTest<igstudio::LightingWindowTest>(argc, argv);
}

#include "lighting_window_test.moc"
