#include "app/overlays/offscreen_gui.hpp"

#include <QGuiApplication>
#include <memory>

namespace igstudio {

void withGuiApplication(const std::function<void()>& paint) {
    if (QGuiApplication::instance() != nullptr) {
        paint();
        return;
    }
    // Qt keeps references to argc and argv for the application's whole life.
    int argc = 3;
    char name[] = "igstudio";
    char option[] = "-platform";
    char platform[] = "offscreen";
    char* argv[] = {name, option, platform, nullptr};
    // The platform's notes (e.g. about XDG_RUNTIME_DIR) are not the user's business: `render`
    // prints nothing but its own messages.
    const QtMessageHandler previous =
        qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString&) {});
    {
        const auto application = std::make_unique<QGuiApplication>(argc, argv);
        paint();
    }
    qInstallMessageHandler(previous);
}

}  // namespace igstudio
