#include "app/commands/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/commands/command_failure.hpp"
#include "app/commands/headless_view.hpp"
#include "app/commands/state_options.hpp"
#include "app/io/image_io.hpp"
#include "render/render_sync.hpp"
#include "scene/draw_item.hpp"

namespace igstudio {

namespace {

constexpr const char* kUsage =
    "usage: igstudio render [STATE] -o OUT.png [--frames N] [--moving]\n"
    "Draws one frame of the viewer's 3D view off-screen (no window, no X server).\n"
    "  --frames N          draw the final state N times; print frame times and the\n"
    "                      triangles each frame draws on stderr\n"
    "  --moving            draw the frame the window draws while the view moves: no\n"
    "                      anti-aliasing, and models over 200,000 triangles drawn from their\n"
    "                      simplified stand-in (waits until it is built)\n";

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

}  // namespace

int runRenderCommand(const std::vector<std::string>& args) {
    StateOptions options;
    if (const auto done =
            parseCommandOptions(args, true, false, kUsage, "render needs -o OUT.png", options)) {
        return *done;
    }
    return exitStatusOf([&] {
        HeadlessView view(options);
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
