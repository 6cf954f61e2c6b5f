// Where the time to the first picture of a model goes, phase by phase, in one fresh process
// (the way `igstudio render --model FILE` spends it):
//   first_picture --model FILE [--keys "6 F4"] [--frames N]
// Prints each phase in ms: the read, the vertex normals, showing the model (framing), the GL
// context and renderer, the first frame (upload, the data it derives, drawing, GPU-finished),
// and the next frames (their median). Each phase also gives the CPU time of the whole process
// (every thread, llvmpipe's too), which a busy machine inflates less than the wall time.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/formats/model_reader.hpp"
#include "core/normals.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/render_sync.hpp"
#include "render/renderer.hpp"
#include "scene/viewer.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double processCpuMilliseconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

// A phase's wall and CPU time from its start.
struct Phase {
    Clock::time_point wall = Clock::now();
    double cpu = processCpuMilliseconds();

    [[nodiscard]] double wallMilliseconds() const {
        return std::chrono::duration<double, std::milli>(Clock::now() - wall).count();
    }
    void print(const char* name) const {
        std::printf("%s: %.1f ms (CPU %.1f ms)\n", name, wallMilliseconds(),
                    processCpuMilliseconds() - cpu);
    }
};

long pageFaults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt + usage.ru_majflt;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    std::string model;
    std::string keys = "F4";
    int frames = 5;
    for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
        if (args[i] == "--model") {
            model = args[i + 1];
        } else if (args[i] == "--keys") {
            keys = args[i + 1];
        } else if (args[i] == "--frames") {
            frames = std::max(1, std::stoi(args[i + 1]));
        }
    }
    if (model.empty() || args.size() % 2 != 0) {
        std::fprintf(stderr, "usage: first_picture --model FILE [--keys \"F4\"] [--frames N]\n");
        return 2;
    }
    constexpr int kWidth = 1024;
    constexpr int kHeight = 768;

    Phase phase;
    igstudio::ModelReadResult read = igstudio::loadModel(model);
    phase.print("read");

    phase = Phase();
    igstudio::ensureVertexNormals(read.mesh);
    phase.print("vertex normals");

    phase = Phase();
    igstudio::Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setLoadedModel(std::make_shared<const igstudio::Mesh>(std::move(read.mesh)), model);
    viewer.pressKey("6");
    for (std::size_t from = 0; from < keys.size();) {
        const std::size_t to = std::min(keys.find(' ', from), keys.size());
        viewer.pressKey(std::string_view(keys).substr(from, to - from));
        from = to + 1;
    }
    const igstudio::Frame frame = viewer.buildFrame();
    phase.print("show (framing)");

    phase = Phase();
    igstudio::HeadlessContext context;
    igstudio::Renderer renderer;
    igstudio::Framebuffer target(igstudio::Framebuffer::Kind::Colour, kWidth, kHeight);
    phase.print("context and renderer");

    const long faultsBefore = pageFaults();
    phase = Phase();
    renderer.render(frame, kWidth, kHeight, target.id());
    igstudio::waitForGpu();
    phase.print("first frame");
    std::printf("first frame page faults: %ld\n", pageFaults() - faultsBefore);

    std::vector<double> times;
    std::vector<double> cpuTimes;
    for (int i = 0; i < frames; ++i) {
        phase = Phase();
        renderer.render(frame, kWidth, kHeight, target.id());
        igstudio::waitForGpu();
        times.push_back(phase.wallMilliseconds());
        cpuTimes.push_back(processCpuMilliseconds() - phase.cpu);
    }
    std::sort(times.begin(), times.end());
    std::sort(cpuTimes.begin(), cpuTimes.end());
    std::printf("next frames: median %.1f ms (CPU %.1f ms) of %d\n", times[times.size() / 2],
                cpuTimes[cpuTimes.size() / 2], frames);
    return 0;
}
