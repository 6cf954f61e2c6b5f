#pragma once

#include <QApplication>
#include <QSurfaceFormat>
#include <QTest>

namespace igstudio {

// main() of a window test: the core-profile format must be the default before QApplication.
template <typename Test>
int runWindowTest(int argc, char** argv) {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication application(argc, argv);
    Test test;
    return QTest::qExec(&test, argc, argv);
}

}  // namespace igstudio
