// The window's startup on the default scene, or on a model (--model FILE, opened as
// `igstudio FILE` opens it, and shown in --keys, default F4): from main() to the end of the
// first paint, then the interval between the next frames when redrawing as fast as possible
// (each includes Qt's composition of the widget, so it is what a user sees). Needs a display
// (run under xvfb-run).
//   window_startup [--keep-freed-memory] [--frames N] [--model FILE [--keys "F4"]]
// --keep-freed-memory: see first_frames.cpp.
#include <malloc.h>
#include <sys/resource.h>

#include <QApplication>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <future>
#include <string>
#include <vector>

#include "app/io/model_loading.hpp"
#include "app/window/main_window.hpp"
#include "app/window/viewer_app.hpp"
#include "app/window/viewer_widget.hpp"

int main(int argc, char** argv) {
    const auto start = std::chrono::steady_clock::now();
    int frames = 10;
    QString model;
    QString keys = "F4";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--keep-freed-memory") {
            mallopt(M_MMAP_THRESHOLD, 32 << 20);
            mallopt(M_TRIM_THRESHOLD, 1 << 30);
        } else if (arg == "--frames" && i + 1 < argc) {
            frames = std::stoi(argv[++i]);
        } else if (arg == "--model" && i + 1 < argc) {
            model = QString::fromLocal8Bit(argv[++i]);
        } else if (arg == "--keys" && i + 1 < argc) {
            keys = QString::fromLocal8Bit(argv[++i]);
        } else {
            std::fprintf(stderr,
                         "usage: window_startup [--keep-freed-memory] [--frames N] "
                         "[--model FILE [--keys \"F4\"]]\n");
            return 2;
        }
    }
    const auto sinceStart = [&] {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    };
    std::future<igstudio::LoadedModel> loading =
        model.isEmpty() ? std::future<igstudio::LoadedModel>()
                        : igstudio::loadViewerModelInBackground(model.toStdString());
    igstudio::requestContext(igstudio::GlApi::DesktopCore33);
    int qtArgc = 1;
    QApplication application(qtArgc, argv);
    igstudio::MainWindow window;
    window.resize(1024, 768);
    igstudio::ViewerWidget& view = *window.view();
    if (model.isEmpty()) {
        window.show();
    } else {
        const QString failure =
            igstudio::showWithModel(window, model.toStdString(), std::move(loading));
        if (!failure.isEmpty()) {
            std::fprintf(stderr, "window_startup: %s\n", failure.toLocal8Bit().constData());
            return 1;
        }
        for (const QString& key : keys.split(' ', Qt::SkipEmptyParts)) {
            window.viewer().pressKey(key.toStdString());
        }
        std::printf("window shown, model opened: %.1f ms after main()\n", sinceStart());
    }
    const auto pageFaults = [] {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return usage.ru_minflt + usage.ru_majflt;
    };
    std::vector<double> paintEnds;
    int firstPaints = 0;  // a resize paints at once, so the first look may find several
    std::vector<long> faults;
    // Each paint as it ends, with the view's size: a resize paints at once.
    QObject::connect(&view, &QOpenGLWidget::frameSwapped, [&] {
        std::printf("paint %d: %dx%d, ends %.1f ms after main()\n", view.framesDrawn(),
                    view.width(), view.height(), sinceStart());
    });
    QTimer poll;
    poll.setInterval(0);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        if (view.framesDrawn() <= static_cast<int>(paintEnds.size())) {
            return;
        }
        if (paintEnds.empty()) {
            firstPaints = view.framesDrawn();
        }
        paintEnds.push_back(sinceStart());
        faults.push_back(pageFaults());
        if (static_cast<int>(paintEnds.size()) >= frames) {
            QApplication::quit();
            return;
        }
        view.update();
    });
    poll.start();
    QApplication::exec();
    std::printf("first frame painted: %.1f ms after main() (%d paints by then)\n",
                paintEnds.front(), firstPaints);
    for (std::size_t i = 1; i < paintEnds.size(); ++i) {
        std::printf("frame %zu: %.2f ms after the previous one, %ld page faults\n", i + 1,
                    paintEnds[i] - paintEnds[i - 1], faults[i] - faults[i - 1]);
    }
    return 0;
}
