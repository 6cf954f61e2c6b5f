#include "app/render_command.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "app/help_overlay.hpp"
#include "app/image_io.hpp"
#include "app/state_options.hpp"
#include "app/usage_error.hpp"
#include "core/load_error.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/render_sync.hpp"
#include "render/renderer.hpp"
#include "scene/replay.hpp"

namespace igstudio {

namespace {

constexpr const char* kUsage =
    "usage: igstudio render [STATE] -o OUT.png [--frames N]\n"
    "Draws one frame of the viewer's 3D view off-screen (no window, no X server).\n"
    "  --frames N          draw the final state N times; print frame times on stderr\n";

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
    try {
        Viewer viewer;
        const std::optional<RgbaImage> modelTexture = applyStateOptions(viewer, options);
        HeadlessContext context;
        Renderer renderer;
        // --texture wins over the texture the model file names.
        if (options.textureFile) {
            renderer.setTexture(loadImage(*options.textureFile));
        } else if (modelTexture) {
            renderer.setTexture(*modelTexture);
        }
        Framebuffer target(Framebuffer::Kind::Colour, options.width, options.height);
        const PickFunction pick = [&](const Frame& frame, int x, int y) {
            return renderer.pick(frame, options.width, options.height, x, y, target.id());
        };
        replayEvents(viewer, options.events, pick, std::cout);
        if (viewer.helpVisible()) {
            renderer.setOverlay(drawHelpOverlayHeadless(options.width, options.height));
        }
        const Frame frame = viewer.buildFrame();
        const int count = options.frames.value_or(1);
        std::vector<double> times;
        for (int i = 0; i < count; ++i) {
            const auto start = std::chrono::steady_clock::now();
            renderer.render(frame, options.width, options.height, target.id());
            waitForGpu();
            times.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
        }
        for (const std::string& error : renderer.takeErrors()) {
            std::cerr << "igstudio: " << error << "\n";
        }
        saveImage(target.readColour(), *options.output);
        if (options.frames) {
            printFrameTimes(times);
        }
        return 0;
    } catch (const LoadError& error) {
        std::cerr << "igstudio: " << error.what() << "\n";
        return 1;
    } catch (const std::exception& error) {
        const std::string text = error.what();
        std::cerr << (text.starts_with("igstudio:") ? "" : "igstudio: ") << text << "\n";
        return 1;
    }
}

}  // namespace igstudio
