// The window under faults: a corrupt settings file, a last model that is gone or no longer
// loads, and screenshot or export folders that fill up or are read-only. Each time the window
// says so in its status line, keeps the scene pixel for pixel, leaves the old file as it was
// and no temporary file behind. Settings live under a private XDG_CONFIG_HOME.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <cstdlib>
#include <memory>
#include <random>

#include "../common/differing_pixels.hpp"
#include "../common/tested_gl_api.hpp"
#include "app/window/main_window.hpp"
#include "app/window/settings_format.hpp"
#include "app/window/settings_keys.hpp"
#include "app/window/viewer_app.hpp"
#include "app/window/viewer_widget.hpp"
#include "window_test.hpp"

namespace igstudio {
namespace {

QByteArray contents(const QString& file) {
    QFile in(file);
    return in.open(QIODevice::ReadOnly) ? in.readAll() : QByteArray();
}

void put(const QString& file, const QByteArray& bytes) {
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(bytes);
}

// Lowers the file size limit for the test process while it lives (a disk that is full as
// soon as anything is written); SIGXFSZ is ignored as in igstudio's main().
class FileSizeLimit {
  public:
    explicit FileSizeLimit(rlim_t bytes) {
        signal(SIGXFSZ, SIG_IGN);
        getrlimit(RLIMIT_FSIZE, &saved_);
        const rlimit lowered{bytes, saved_.rlim_max};
        setrlimit(RLIMIT_FSIZE, &lowered);
    }
    ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &saved_); }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

  private:
    rlimit saved_{};
};

}  // namespace

class FaultWindowTest : public WindowTest {
    Q_OBJECT

  private:
    static constexpr QSize kWindowSize{640, 480};
    std::unique_ptr<QTemporaryDir> folder_;

    // Where QSettings keeps the window's settings, found without a QSettings: Qt caches what
    // a QSettings read, and a file changed behind that cache is not judged again.
    static QString settingsFile() {
        return qEnvironmentVariable("XDG_CONFIG_HOME") + "/igstudio/igstudio.settings";
    }

  private slots:
    void init() {
        QFile::remove(settingsFile());
        QFile::remove(settingsFile() + ".corrupt");
        folder_ = std::make_unique<QTemporaryDir>();
    }

    void cleanup() {
        const QString errors = closeWindow();
        QVERIFY2(errors.isEmpty(), qPrintable(errors));
        QFile::setPermissions(folder_->path(),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        folder_.reset();
    }

    void aCorruptSettingsFileIsSetAsideAndTheWindowStarts() {
        QByteArray garbage(4096, '\0');
        std::mt19937 random(18);
        for (char& byte : garbage) {
            byte = static_cast<char>(random());
        }
        garbage.replace(100, 20, "\n[window]\ngeometry=");
        const QString file = settingsFile();
        QDir().mkpath(QFileInfo(file).absolutePath());
        put(file, garbage);
        QVERIFY(openWindow(kWindowSize));
        QCOMPARE(window_->message(), file + ": not a settings file igstudio can read; kept as " +
                                         file + ".corrupt, the window starts with its defaults");
        QCOMPARE(contents(file + ".corrupt"), garbage);
        QVERIFY(!frame().isNull());
        window_->close();
        // What the window saved on closing is a settings file again; the old one is untouched.
        QCOMPARE(QSettings().status(), QSettings::NoError);
        QVERIFY(QSettings().contains(settings_keys::kGeometry));
        QCOMPARE(contents(file + ".corrupt"), garbage);
    }

    void aSettingsSaveUnderASizeLimitKeepsTheOldSettings() {
        QVERIFY(openWindow(kWindowSize));
        window_->close();  // saves the geometry: a settings file to protect
        const QString file = settingsFile();
        const QByteArray old = contents(file);
        QVERIFY(old.size() > 64);
        QSettings settings;
        settings.setValue(settings_keys::kLastDirectory, QString(4000, 'x'));
        {
            const FileSizeLimit full(1024);  // room for the lock file, not the values
            settings.sync();
        }
        QCOMPARE(settings.status(), QSettings::AccessError);
        QCOMPARE(contents(file), old);
        // Only the settings file and QSettings' lock file: no temporary file is left.
        QStringList left = QDir(QFileInfo(file).absolutePath())
                               .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
        left.removeAll("igstudio.settings.lock");
        QCOMPARE(left, QStringList{"igstudio.settings"});
    }

    void aLastModelThatIsGoneIsSaid() {
        const QString gone = folder_->filePath("gone.ply");
        QSettings().setValue(settings_keys::kLastModel, gone);
        QVERIFY(openWindow(kWindowSize));
        const QImage before = frame();
        const QString message = window_->reopenLastModel();
        QCOMPARE(message, gone + ": the model opened last is gone (object 6 stays empty)");
        QCOMPARE(window_->message(), message);
        QCOMPARE(test::differingPixels(before, frame()), 0);
    }

    void aLastModelThatNoLongerLoadsIsSaidAndTheSceneStays() {
        const QString model = folder_->filePath("model.ply");
        QVERIFY(QFile::copy(IGSTUDIO_DATA_MODELS "/meshes/icosahedron_ascii.ply", model));
        QVERIFY(openWindow(kWindowSize));
        QCOMPARE(window_->openModel(model), QString());
        QTest::keyClick(view(), Qt::Key_6);
        const QImage before = frame();
        put(model, "solid cube\n");  // rewritten by another program since: an STL cut short
        const QString message = window_->reopenLastModel();
        QCOMPARE(message, model + ": line 2: the file ends before 'endsolid'");
        QCOMPARE(window_->message(), message);
        QCOMPARE(test::differingPixels(before, frame()), 0);
    }

    void aScreenshotIntoAFullFolderIsSaidAndTheSceneStays() {
        QVERIFY(openWindow(kWindowSize));
        const QImage before = frame();
        QString saved;
        {
            const FileSizeLimit full(1024);
            saved = window_->saveScreenshot(folder_->path());
        }
        QCOMPARE(saved, QString());
        QVERIFY2(window_->message().contains(": cannot write: File too large (screenshot not "
                                             "saved; the scene is kept)"),
                 qPrintable(window_->message()));
        QCOMPARE(
            QDir(folder_->path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
            QStringList());
        QCOMPARE(test::differingPixels(before, frame()), 0);
        // With room again the same call works.
        QVERIFY(!window_->saveScreenshot(folder_->path()).isEmpty());
    }

    void anExportIntoAFullFolderKeepsTheOldFile() {
        QVERIFY(openWindow(kWindowSize));
        QTest::keyClick(view(), Qt::Key_7);  // the crane: far more than 1 KB
        const QString file = folder_->filePath("crane.ply");
        put(file, "the good model");
        QString message;
        {
            const FileSizeLimit full(1024);
            message = window_->exportCurrentObject(file);
        }
        QCOMPARE(message, file + ": cannot write: File too large");
        QCOMPARE(window_->message(), message);
        QCOMPARE(contents(file), QByteArray("the good model"));
        QCOMPARE(
            QDir(folder_->path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
            QStringList{"crane.ply"});
    }

    void aReadOnlyFolderRefusesScreenshotsAndExports() {
        if (geteuid() == 0) {
            QSKIP(
                "running as root, which may write into a read-only folder; the command-line "
                "and core tests make this fault as the user nobody");
        }
        QVERIFY(openWindow(kWindowSize));
        const QString file = folder_->filePath("model.ply");
        put(file, "the good model");
        QVERIFY(QFile::setPermissions(folder_->path(), QFile::ReadOwner | QFile::ExeOwner));
        QCOMPARE(window_->exportCurrentObject(file), file + ": cannot write: Permission denied");
        QCOMPARE(window_->saveScreenshot(folder_->path()), QString());
        QVERIFY(window_->message().contains("cannot write: Permission denied"));
        QCOMPARE(contents(file), QByteArray("the good model"));
        QCOMPARE(
            QDir(folder_->path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
            QStringList{"model.ply"});
    }
};

}  // namespace igstudio

// Not runWindowTest: its test mode would move the settings away from XDG_CONFIG_HOME, and
// these tests are about that very file.
int main(int argc, char** argv) {
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
    igstudio::requestContext(igstudio::testedGlApi());
    QApplication application(argc, argv);
    QApplication::setOrganizationName("igstudio");
    QApplication::setApplicationName("igstudio");
    igstudio::useSafeSettingsFormat();
    igstudio::FaultWindowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "fault_window_test.moc"
