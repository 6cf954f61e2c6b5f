#include "app/commands/render_command.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands/command_failure.hpp"
#include "app/commands/headless_view.hpp"
#include "app/commands/state_options.hpp"
#include "app/io/file_watch.hpp"
#include "app/io/image_io.hpp"
#include "render/render_sync.hpp"
#include "scene/draw_item.hpp"

namespace igstudio {

namespace {

constexpr const char* kRenderUsage =
    "usage: igstudio render [STATE] -o OUT.png [--frames N] [--moving]\n"
    "Draws one frame of the viewer's 3D view off-screen (no window, no X server).\n"
    "  --frames N          draw the final state N times; print frame times and the\n"
    "                      triangles each frame draws on stderr\n"
    "  --moving            draw the frame the window draws while the view moves: no\n"
    "                      anti-aliasing, and models over 200,000 triangles drawn from their\n"
    "                      simplified stand-in (waits until it is built)\n"
    "  --watch             keep running: draw OUT.png again whenever the --shader,\n"
    "                      --vertex-shader or --model file changes (a line 'rendered OUT.png'\n"
    "                      each time; a file that does not build or load keeps the last\n"
    "                      good one, with its message); stop it with Ctrl-C\n";

// Stand-ins counted where the frame draws them: what the frame times are the time of.
std::size_t drawnTriangles(const Frame& frame) {
    std::size_t triangles = 0;
    for (const DrawItem& item : frame.items) {
        const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame.coarse, item);
        triangles += mesh ? mesh->triangleCount() : 0;
    }
    return triangles;
}

void printFrameTimes(std::vector<double> milliseconds, std::size_t triangles) {
    std::sort(milliseconds.begin(), milliseconds.end());
    const double median = milliseconds[milliseconds.size() / 2];
    std::fprintf(stderr, "frames: %zu median %.3f ms min %.3f ms, %zu triangles\n",
                 milliseconds.size(), median, milliseconds.front(), triangles);
}

// render --watch: the frame drawn again whenever a watched file has changed and settled, until
// the process is stopped. What does not build or load is reported, and the last good shader
// or model is drawn.
int watchAndRender(HeadlessView& view, const StateOptions& options) {
    int argc = 1;
    char name[] = "igstudio";
    char* argv[] = {name, nullptr};
    QCoreApplication application(argc, argv);
    FileWatch watch;
    for (const std::optional<std::string>& file :
         {options.shaderFile, options.vertexShaderFile, options.modelFile}) {
        if (file) {
            watch.watch(QString::fromStdString(*file));
        }
    }
    const auto draw = [&] {
        view.draw(view.viewer().buildFrame());
        view.reportGlErrors();
        saveImage(view.read(), *options.output);
        std::printf("rendered %s\n", options.output->c_str());
        std::fflush(stdout);
    };
    QObject::connect(&watch, &FileWatch::settled, [&](const QString& changed) {
        const std::string file = QFileInfo(changed).absoluteFilePath().toStdString();
        const auto named = [&](const std::optional<std::string>& option) {
            return option && QFileInfo(QString::fromStdString(*option)).absoluteFilePath() ==
                                 QString::fromStdString(file);
        };
        try {
            if (named(options.modelFile)) {
                view.reloadModel();
            } else {
                const std::string note = view.reloadShader();
                if (!note.empty()) {
                    std::cerr << "igstudio: warning: " << note;
                }
            }
            draw();
        } catch (const std::exception& error) {
            std::string text = error.what();
            if (text.starts_with("igstudio: ")) {
                text.erase(0, std::string_view("igstudio: ").size());
            }
            std::cerr << "igstudio: " << text << (text.ends_with('\n') ? "" : " ")
                      << "(the last good one is drawn)\n";
        }
    });
    draw();
    return QCoreApplication::exec();
}

}  // namespace

int runRenderCommand(const std::vector<std::string>& args) {
    StateOptions options;
    if (const auto done = parseCommandOptions(args, true, false, kRenderUsage,
                                              "render needs -o OUT.png", options)) {
        return *done;
    }
    return exitStatusOf([&] {
        HeadlessView view(options);
        if (options.watch) {
            return watchAndRender(view, options);
        }
        if (options.moving) {
            view.viewer().requestStandIns();
            view.viewer().waitForStandIns();
        }
        Frame frame = view.viewer().buildFrame();
        frame.coarse = options.moving;
        const int count = options.frames.value_or(1);
        std::vector<double> times;
        for (int i = 0; i < count; ++i) {
            const auto start = std::chrono::steady_clock::now();
            view.draw(frame);
            waitForGpu();
            times.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
        }
        view.reportGlErrors();
        saveImage(view.read(), *options.output);
        if (options.frames) {
            printFrameTimes(times, drawnTriangles(frame));
        }
        return 0;
    });
}

}  // namespace igstudio
