#include "app/viewer_app.hpp"

#include <QApplication>
#include <QIcon>
#include <QSurfaceFormat>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include "app/main_window.hpp"
#include "app/settings_format.hpp"

namespace igstudio {

namespace {

bool environmentSet(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0';
}

}  // namespace

void requestCoreProfile() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
}

bool displayAvailable() {
    if (const char* platform = std::getenv("QT_QPA_PLATFORM")) {
        const std::string_view name(platform);
        // These platforms give no OpenGL core window (offscreen crashes when one is shown).
        if (name.starts_with("offscreen") || name.starts_with("minimal") ||
            name.starts_with("vnc")) {
            return false;
        }
    }
    return environmentSet("DISPLAY") || environmentSet("WAYLAND_DISPLAY");
}

int runViewerApp(int argc, char** argv, const std::vector<std::string>& args) {
    if (args.size() > 1 || (!args.empty() && args.front().starts_with("-"))) {
        std::cerr << "igstudio: usage: igstudio [MODEL] (see igstudio --help)\n";
        return 2;
    }
    if (!displayAvailable()) {
        std::cerr << "igstudio: no display to open a window on (DISPLAY and WAYLAND_DISPLAY are "
                     "unset, or QT_QPA_PLATFORM names a platform without windows); run "
                     "`xvfb-run -a igstudio` for a virtual one, or `igstudio render -o out.png` "
                     "for a picture\n";
        return 2;
    }
    requestCoreProfile();
    QApplication application(argc, argv);
    QApplication::setApplicationName("igstudio");
    QApplication::setOrganizationName("igstudio");
    QApplication::setApplicationVersion(IGSTUDIO_VERSION);
    useSafeSettingsFormat();
    QApplication::setWindowIcon(QIcon::fromTheme("igstudio"));
    MainWindow window;
    if (!args.empty()) {
        window.openModel(QString::fromStdString(args.front()));
    } else {
        window.reopenLastModel();
    }
    window.show();
    return QApplication::exec();
}

}  // namespace igstudio
