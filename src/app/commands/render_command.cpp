#include "app/commands/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "app/commands/command_failure.hpp"
#include "app/commands/headless_view.hpp"
#include "app/commands/state_options.hpp"
#include "app/io/image_io.hpp"
#include "render/render_sync.hpp"

namespace igstudio {

namespace {

constexpr const char* kUsage =
    "usage: igstudio render [STATE] -o OUT.png [--frames N] [--moving]\n"
    "Draws one frame of the viewer's 3D view off-screen (no window, no X server).\n"
    "  --frames N          draw the final state N times; print frame times on stderr\n"
    "  --moving            draw the frame the window draws while the view moves: no\n"
    "                      anti-aliasing, and models over 200,000 triangles drawn from their\n"
    "                      simplified stand-in (waits until it is built)\n";

void printFrameTimes(std::vector<double> milliseconds) {
    std::sort(milliseconds.begin(), milliseconds.end());
    const double median = milliseconds[milliseconds.size() / 2];
    std::fprintf(stderr, "frames: %zu median %.3f ms min %.3f ms\n", milliseconds.size(), median,
                 milliseconds.front());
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
        frame.moving = options.moving;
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
            printFrameTimes(times);
        }
        return 0;
    });
}

}  // namespace igstudio
