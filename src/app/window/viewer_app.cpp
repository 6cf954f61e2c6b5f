#include "app/window/viewer_app.hpp"

#include <QApplication>
#include <QEvent>
#include <QIcon>
#include <QSurfaceFormat>
#include <cstdlib>
#include <future>
#include <iostream>
#include <string_view>

#include "app/io/model_loading.hpp"
#include "app/window/main_window.hpp"
#include "app/window/settings_format.hpp"

namespace igstudio {

namespace {

bool environmentSet(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0';
}

}  // namespace

void requestContext(GlApi api) {
    QSurfaceFormat format;
    if (api == GlApi::Es30) {
        // Qt's X11 contexts are GLX ones, and GLX makes no OpenGL ES context: through EGL.
        if (!environmentSet("QT_XCB_GL_INTEGRATION")) {
            qputenv("QT_XCB_GL_INTEGRATION", "xcb_egl");
        }
        format.setRenderableType(QSurfaceFormat::OpenGLES);
        format.setVersion(3, 0);
    } else {
        format.setVersion(3, 3);
        format.setProfile(QSurfaceFormat::CoreProfile);
    }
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
    std::optional<std::string> modelFile;
    std::optional<std::string> shaderFile;
    std::optional<std::string> vertexShaderFile;
    bool watch = false;
    GlApi api = GlApi::DesktopCore33;
    constexpr const char* kUsage =
        "igstudio: usage: igstudio [MODEL] [--shader F.frag [--vertex-shader F.vert]] [--watch] "
        "[--gles] (see igstudio --help)\n";
    for (std::size_t i = 0; i < args.size(); ++i) {
        const bool hasValue = i + 1 < args.size();
        if (args[i] == "--shader" && hasValue) {
            shaderFile = args[++i];
        } else if (args[i] == "--vertex-shader" && hasValue) {
            vertexShaderFile = args[++i];
        } else if (args[i] == "--watch") {
            watch = true;
        } else if (args[i] == "--gles") {
            api = GlApi::Es30;
        } else if (!args[i].starts_with("-") && !modelFile) {
            modelFile = args[i];
        } else {
            std::cerr << kUsage;
            return 2;
        }
    }
    if (vertexShaderFile && !shaderFile) {
        std::cerr << "igstudio: --vertex-shader needs --shader FILE.frag too (the fragment "
                     "stage)\n";
        return 2;
    }
    if (!displayAvailable()) {
        std::cerr << "igstudio: no display to open a window on (DISPLAY and WAYLAND_DISPLAY are "
                     "unset, or QT_QPA_PLATFORM names a platform without windows); run "
                     "`xvfb-run -a igstudio` for a virtual one, or `igstudio render -o out.png` "
                     "for a picture\n";
        return 2;
    }
    std::future<LoadedModel> loading =
        modelFile ? loadViewerModelInBackground(*modelFile) : std::future<LoadedModel>();
    requestContext(api);
    QApplication application(argc, argv);
    QApplication::setApplicationName("igstudio");
    QApplication::setOrganizationName("igstudio");
    QApplication::setApplicationVersion(IGSTUDIO_VERSION);
    useSafeSettingsFormat();
    QApplication::setWindowIcon(QIcon::fromTheme("igstudio"));
    MainWindow window;
    showWithModel(window, modelFile, std::move(loading));
    if (shaderFile) {
        window.openShader(QString::fromStdString(*shaderFile),
                          vertexShaderFile ? QString::fromStdString(*vertexShaderFile) : QString());
    }
    if (watch && modelFile) {
        window.watchModel(QString::fromStdString(*modelFile));
    }
    return QApplication::exec();
}

QString showWithModel(MainWindow& window, const std::optional<std::string>& modelFile,
                      std::future<LoadedModel> loading) {
    if (!modelFile) {
        QString message = window.reopenLastModel();
        window.show();
        return message;
    }
    // Shown first, so that the file is read while the window and its GL context start: the
    // view's first paint waits for the event loop (ViewerWidget::paintGL), and the model is
    // there by then.
    window.show();
    QString message =
        window.openModel(QString::fromStdString(*modelFile), true, std::move(loading));
    // The status line wraps the model's longer state onto another line. Laid out now, the view
    // is resized before its first paint, not drawn at one size and then again at the other.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    return message;
}

}  // namespace igstudio
