#pragma once

#include <QApplication>
#include <QStandardPaths>
#include <QTest>

#include "../common/tested_gl_api.hpp"
#include "app/window/settings_format.hpp"
#include "app/window/viewer_app.hpp"

namespace igstudio {

// main() of a window test: the program's format (OpenGL 3.3 core, or ES 3.0 in the *_gles runs)
// must be the default before QApplication.
// `applicationName`, when given, names the application (and "igstudio-tests" its
// organisation) for a test that reads back what the window stores in its settings.
template <typename Test>
int runWindowTest(int argc, char** argv, const char* applicationName = nullptr) {
    requestContext(testedGlApi());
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
