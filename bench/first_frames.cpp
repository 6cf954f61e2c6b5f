// The first frames of a fresh process, each timed on its own (GPU-finished), the way
// `igstudio render` draws them: usage
//   first_frames [--keep-freed-memory] [--ply FILE] [--frames N]
// --keep-freed-memory first tells glibc to keep freed memory (mallopt: a fixed 32 MB mmap
// threshold, trimming only past 1 GB), the remedy MACHINE-NOTES suggests for slow first frames,
// so one program compares with and without it. Prints one line per frame: its time in ms and
// the page faults it took (the mechanism, countable even on a busy machine).
#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/io/model_loading.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/render_sync.hpp"
#include "render/renderer.hpp"
#include "scene/viewer.hpp"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    std::string ply;
    int frames = 10;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--keep-freed-memory") {
            mallopt(M_MMAP_THRESHOLD, 32 << 20);
            mallopt(M_TRIM_THRESHOLD, 1 << 30);
        } else if (args[i] == "--ply" && i + 1 < args.size()) {
            ply = args[++i];
        } else if (args[i] == "--frames" && i + 1 < args.size()) {
            frames = std::stoi(args[++i]);
        } else {
            std::fprintf(stderr,
                         "usage: first_frames [--keep-freed-memory] [--ply FILE] [--frames N]\n");
            return 2;
        }
    }
    constexpr int kWidth = 1024;
    constexpr int kHeight = 768;
    igstudio::Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    if (!ply.empty()) {
        igstudio::LoadedModel model = igstudio::loadViewerModel(ply);
        viewer.setLoadedModel(model.mesh, model.name);
        viewer.pressKey("6");
    }
    igstudio::HeadlessContext context;
    igstudio::Renderer renderer;
    igstudio::Framebuffer target(igstudio::Framebuffer::Kind::Colour, kWidth, kHeight);
    const igstudio::Frame frame = viewer.buildFrame();
    const auto pageFaults = [] {
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        return usage.ru_minflt + usage.ru_majflt;
    };
    for (int i = 0; i < frames; ++i) {
        const long faultsBefore = pageFaults();
        const auto start = std::chrono::steady_clock::now();
        renderer.render(frame, kWidth, kHeight, target.id());
        igstudio::waitForGpu();
        const std::chrono::duration<double, std::milli> took =
            std::chrono::steady_clock::now() - start;
        std::printf("frame %d: %.2f ms %ld page faults\n", i + 1, took.count(),
                    pageFaults() - faultsBefore);
    }
    return 0;
}
