#pragma once

#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTest>

#include "app/window/settings_format.hpp"

namespace igstudio {

// main() of a window test: the core-profile format must be the default before QApplication.
// `applicationName`, when given, names the application (and "igstudio-tests" its
// organisation) for a test that reads back what the window stores in its settings.
template <typename Test>
int runWindowTest(int argc, char** argv, const char* applicationName = nullptr) {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    // Settings go to a test location, never the user's.
    QStandardPaths::setTestModeEnabled(true);
    QApplication application(argc, argv);
    if (applicationName != nullptr) {
        QApplication::setOrganizationName("igstudio-tests");
        QApplication::setApplicationName(applicationName);
    }
    useSafeSettingsFormat();  // as the program does
    Test test;
    return QTest::qExec(&test, argc, argv);
}

}  // namespace igstudio
