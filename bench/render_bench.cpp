// Off-screen frame times at 1024x768 on 1M-triangle meshes (a closed sphere and an open grid),
// per layer and fill style, against the floor: a minimal loop in the same benchmark that draws
// the same buffers with the same shaders and nothing else, frame for frame in turn with
// igstudio's. Also the pick latency against a fill frame, inspecting a pixel, and the first
// frame of a fresh renderer (upload plus the per-mesh data built on first use).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <glm/matrix.hpp>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "bench_meshes.hpp"
#include "core/normals.hpp"
#include "gl_benchmark_main.hpp"
#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/gpu_mesh.hpp"
#include "render/headless_context.hpp"
#include "render/mesh_programs.hpp"
#include "render/render_sync.hpp"
#include "render/renderer.hpp"
#include "render/shader_program.hpp"
#include "scene/pixel_inspection.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

constexpr int kWidth = 1024;
constexpr int kHeight = 768;
constexpr unsigned kTriangles = 1'000'000;

struct Mode {
    const char* name;
    const char* keys;  // pressed after 6 (the loaded model), as in --keys
};

// Fill styles first: the floor loop draws those with the mesh shader.
const Mode kModes[] = {
    {"fill solid", ""}, {"fill chess", "F2"}, {"fill flat", "F3"}, {"fill gouraud", "F4"},
    {"lines", "f l"},   {"points", "f p"},    {"fill+lines", "l"},
};
constexpr int kModeCount = static_cast<int>(std::size(kModes));
const char* const kMeshNames[] = {"closed sphere", "open grid"};

std::shared_ptr<const Mesh> makeMesh(int index) {
    Mesh mesh = index == 0 ? makeClosedSphere(kTriangles) : makeWavyGrid(708);
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

// OpenGL ES 3.0 where IGSTUDIO_BENCH_GL_API is "es", else OpenGL 3.3 core.
GlApi benchedGlApi() {
    const char* api = std::getenv("IGSTUDIO_BENCH_GL_API");
    return api != nullptr && std::string_view(api) == "es" ? GlApi::Es30 : GlApi::DesktopCore33;
}

// One context for the whole program; meshes made once.
struct Bench {
    HeadlessContext context{benchedGlApi()};
    Renderer renderer;
    Framebuffer target{Framebuffer::Kind::Colour, kWidth, kHeight};
    std::shared_ptr<const Mesh> meshes[2] = {makeMesh(0), makeMesh(1)};
};

Bench& bench() {
    static Bench instance;
    return instance;
}

Frame frameFor(const std::shared_ptr<const Mesh>& mesh, const Mode& mode) {
    Viewer viewer;
    viewer.setViewportSize(kWidth, kHeight);
    viewer.setLoadedModel(mesh, "bench");
    viewer.setAxesVisible(false);
    viewer.pressKey("6");
    std::istringstream keys(mode.keys);
    for (std::string key; keys >> key;) {
        viewer.pressKey(key);
    }
    return viewer.buildFrame();
}

void label(benchmark::State& state, int mesh, int mode, const char* suffix = "") {
    state.SetLabel(std::string(kMeshNames[mesh]) + ", " + kModes[mode].name + suffix);
}

// The floor: the same shader programs, uniforms set once, one draw call per layer, no other
// state.
class FloorLoop {
  public:
    FloorLoop(const std::shared_ptr<const Mesh>& mesh, const Frame& frame)
        : mesh_(*mesh),
          gpu_(mesh),
          meshProgram_(
              meshPrograms_.forStyle(frame.style, gpu_.hasTexcoords(), gpu_.cullsBackFaces())) {
        const DrawItem& item = frame.items.front();
        setFrameUniforms(meshProgram_, frame);
        meshProgram_.set("uModel", item.model);
        meshProgram_.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
        meshProgram_.set("uUseVertexColour", gpu_.hasColours());
        meshProgram_.set("uColour", item.colour);
        meshProgram_.set("uDiffuse", frame.material.diffuse);
        meshProgram_.set("uSelectedTriangle", false);
        meshProgram_.set("uHighlighted", false);
        const FillStyle style = drawnStyle(frame.style, gpu_.hasTexcoords());
        const PerTriangleData perTriangle{.faceNormals = style == FillStyle::FlatLit,
                                          .chessClasses = style == FillStyle::Chess};
        gpu_.preparePerTriangle(*mesh, perTriangle);
        layout_ = perTriangle.any() ? TriangleLayout::PerTriangle : TriangleLayout::Shared;
        lineProgram_.use();
        lineProgram_.set("uViewProjection", frame.projection * frame.view);
        lineProgram_.set("uModel", item.model);
        lineProgram_.set("uPointSize", 6.0F);
        fill_ = frame.layers.fill;
        lines_ = frame.layers.lines;
        points_ = frame.layers.points;
    }

    // What igstudio decides for this mesh (closed and facing outward).
    [[nodiscard]] bool culls() { return gpu_.cullsBackFaces(); }

    void draw(bool cull) {
        glEnable(GL_DEPTH_TEST);
        if (benchedGlApi() == GlApi::DesktopCore33) {
            glEnable(GL_PROGRAM_POINT_SIZE);
        }
        if (cull) {
            glEnable(GL_CULL_FACE);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (fill_) {
            meshProgram_.use();
            gpu_.drawTriangles(layout_);
        }
        if (lines_) {
            lineProgram_.use();
            lineProgram_.set("uRoundPoints", false);
            gpu_.drawEdges(mesh_);
        }
        if (points_) {
            lineProgram_.use();
            lineProgram_.set("uRoundPoints", true);
            gpu_.drawPoints();
        }
    }

  private:
    const Mesh& mesh_;
    GpuMesh gpu_;
    MeshPrograms meshPrograms_;
    ShaderProgram& meshProgram_;
    ShaderProgram lineProgram_{"line.vert", "line.frag", {}};
    TriangleLayout layout_ = TriangleLayout::Shared;
    bool fill_ = true;
    bool lines_ = false;
    bool points_ = false;
};

double timeMs(const std::function<void()>& draw) {
    const auto start = std::chrono::steady_clock::now();
    draw();
    waitForGpu();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

// CPU time of the whole process so far: this thread's and llvmpipe's rasteriser threads'.
double processCpuMs() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

// One iteration draws igstudio's frame, then the floor loop with the same culling, then the
// floor without culling, so all three see the same machine load; the counters are each one's
// fastest frame (the least disturbed by other processes) and their ratios.
void frameAgainstFloor(benchmark::State& state) {
    Bench& b = bench();
    const int mesh = static_cast<int>(state.range(0));
    const int mode = static_cast<int>(state.range(1));
    const Frame frame = frameFor(b.meshes[mesh], kModes[mode]);
    FloorLoop loop(b.meshes[mesh], frame);
    // The floor draws single-sampled: so does igstudio here (antialiasedAgainstAliased says
    // what the samples cost).
    b.renderer.setAntialiasing(false);
    const auto ours = [&] { b.renderer.render(frame, kWidth, kHeight, b.target.id()); };
    const auto floor = [&](bool cull) {
        return [&, cull] {
            glBindFramebuffer(GL_FRAMEBUFFER, b.target.id());
            glViewport(0, 0, kWidth, kHeight);
            loop.draw(cull);
            glDisable(GL_CULL_FACE);
        };
    };
    const bool culls = loop.culls();
    timeMs(ours);  // upload and first-use data, not timed
    timeMs(floor(culls));
    double best[3] = {1e300, 1e300, 1e300};
    for (auto _ : state) {
        const double times[3] = {timeMs(ours), timeMs(floor(culls)), timeMs(floor(false))};
        for (int i = 0; i < 3; ++i) {
            best[i] = std::min(best[i], times[i]);
        }
        state.SetIterationTime(times[0] / 1e3);
    }
    b.renderer.setAntialiasing(true);
    state.counters["igstudio_ms"] = best[0];
    state.counters["floor_ms"] = best[1];
    state.counters["floor_unculled_ms"] = best[2];
    state.counters["ratio"] = best[0] / best[1];
    // Culling changes nothing for lines and points: only fills say it.
    const bool fills = std::string(kModes[mode].name).starts_with("fill");
    label(state, mesh, mode, culls && fills ? ", culled" : "");
}

// A fill style's frame against igstudio's solid fill frame of the same mesh, in turn (which one
// goes first alternates), so the ratio the targets are stated in ("within 1.3x of fill") sees
// one machine load. Besides the fastest frames: the median of the per-iteration ratios, and the
// same for process CPU time (llvmpipe's threads included), which is what the frame costs a
// machine with no idle core.
void styleAgainstSolid(benchmark::State& state) {
    Bench& b = bench();
    const int mesh = static_cast<int>(state.range(0));
    const int mode = static_cast<int>(state.range(1));
    const Frame frames[2] = {frameFor(b.meshes[mesh], kModes[mode]),
                             frameFor(b.meshes[mesh], kModes[0])};
    struct Timed {
        double ms = 0.0;
        double cpuMs = 0.0;
    };
    const auto draw = [&](int which) {
        const double cpuStart = processCpuMs();
        const double ms =
            timeMs([&] { b.renderer.render(frames[which], kWidth, kHeight, b.target.id()); });
        return Timed{ms, processCpuMs() - cpuStart};
    };
    // Single-sampled, as the figures before anti-aliasing were (and as the window draws a
    // moving view).
    b.renderer.setAntialiasing(false);
    draw(0);  // the data built on first use (face normals, chess colouring), not timed
    draw(1);
    double best[2] = {1e300, 1e300};
    std::vector<double> ratios;
    std::vector<double> cpuRatios;
    int iteration = 0;
    for (auto _ : state) {
        Timed timed[2];
        const int first = iteration++ % 2;
        timed[first] = draw(first);
        timed[1 - first] = draw(1 - first);
        for (int i = 0; i < 2; ++i) {
            best[i] = std::min(best[i], timed[i].ms);
        }
        ratios.push_back(timed[0].ms / timed[1].ms);
        cpuRatios.push_back(timed[0].cpuMs / timed[1].cpuMs);
        state.SetIterationTime(timed[0].ms / 1e3);
    }
    b.renderer.setAntialiasing(true);
    state.counters["style_ms"] = best[0];
    state.counters["solid_ms"] = best[1];
    state.counters["ratio"] = best[0] / best[1];
    state.counters["median_ratio"] = median(ratios);
    state.counters["cpu_ratio"] = median(cpuRatios);
    label(state, mesh, mode);
}

// A frame anti-aliased (4 samples per pixel, resolved into the target) against the same frame
// single-sampled, in turn (which one goes first alternates): the cost of anti-aliasing by
// default, as fastest frames and the median of the per-iteration ratios.
void antialiasedAgainstAliased(benchmark::State& state) {
    Bench& b = bench();
    const int mesh = static_cast<int>(state.range(0));
    const int mode = static_cast<int>(state.range(1));
    const Frame frame = frameFor(b.meshes[mesh], kModes[mode]);
    const auto draw = [&](bool antialiased) {
        b.renderer.setAntialiasing(antialiased);
        return timeMs([&] { b.renderer.render(frame, kWidth, kHeight, b.target.id()); });
    };
    draw(true);  // the multisampled target and first-use data, not timed
    draw(false);
    double best[2] = {1e300, 1e300};
    std::vector<double> ratios;
    int iteration = 0;
    for (auto _ : state) {
        double times[2];
        const int first = iteration++ % 2;
        times[first] = draw(first == 0);
        times[1 - first] = draw(first != 0);
        best[0] = std::min(best[0], times[0]);
        best[1] = std::min(best[1], times[1]);
        ratios.push_back(times[0] / times[1]);
        state.SetIterationTime(times[0] / 1e3);
    }
    b.renderer.setAntialiasing(true);
    state.counters["msaa_ms"] = best[0];
    state.counters["single_ms"] = best[1];
    state.counters["ratio"] = best[0] / best[1];
    state.counters["median_ratio"] = median(ratios);
    label(state, mesh, mode);
}

// The pick pass at the centre pixel, interleaved with the solid fill frame it is compared with.
void pickAgainstFill(benchmark::State& state) {
    Bench& b = bench();
    const int mesh = static_cast<int>(state.range(0));
    const Frame frame = frameFor(b.meshes[mesh], kModes[0]);
    bool hit = false;
    const auto pick = [&] {
        hit = b.renderer.pick(frame, kWidth, kHeight, kWidth / 2, kHeight / 2, b.target.id())
                  .has_value();
    };
    const auto fill = [&] { b.renderer.render(frame, kWidth, kHeight, b.target.id()); };
    timeMs(pick);
    timeMs(fill);
    double best[2] = {1e300, 1e300};
    for (auto _ : state) {
        const double times[2] = {timeMs(pick), timeMs(fill)};
        best[0] = std::min(best[0], times[0]);
        best[1] = std::min(best[1], times[1]);
        state.SetIterationTime(times[0] / 1e3);
    }
    state.counters["pick_ms"] = best[0];
    state.counters["fill_ms"] = best[1];
    state.counters["ratio"] = best[0] / best[1];
    state.SetLabel(std::string(kMeshNames[mesh]) + (hit ? ", centre pixel hit" : ", missed"));
}

// Inspect a pixel at the centre: the pick pass it starts with, then the equation worked out on
// the CPU (scene/pixel_inspection.hpp), in Phong lighting and in the chess style (which colours
// the whole mesh to know one triangle's colour).
void inspectAfterPick(benchmark::State& state) {
    Bench& b = bench();
    const int mesh = static_cast<int>(state.range(0));
    const Mode mode = state.range(1) == 0 ? Mode{"phong", "F8"} : Mode{"chess", "F2"};
    const Frame frame = frameFor(b.meshes[mesh], mode);
    std::optional<PickHit> hit;
    std::optional<Inspection> inspection;
    const auto pick = [&] {
        hit = b.renderer.pick(frame, kWidth, kHeight, kWidth / 2, kHeight / 2, b.target.id());
    };
    const auto inspect = [&] {
        inspection = inspectPixel(frame, hit, kWidth / 2, kHeight / 2, kWidth, kHeight);
    };
    timeMs(pick);
    double best[2] = {1e300, 1e300};
    for (auto _ : state) {
        const double times[2] = {timeMs(pick), timeMs(inspect)};
        best[0] = std::min(best[0], times[0]);
        best[1] = std::min(best[1], times[1]);
        state.SetIterationTime((times[0] + times[1]) / 1e3);
    }
    state.counters["pick_ms"] = best[0];
    state.counters["inspect_ms"] = best[1];
    state.SetLabel(std::string(kMeshNames[mesh]) + ", " + mode.name +
                   (inspection ? ", centre pixel inspected" : ", missed"));
}

// A fresh renderer's first frame of a mode: mesh upload plus the data that mode builds on first
// use (edges, chess colouring, face normals, closedness). Shader compilation is not timed.
void firstFrame(benchmark::State& state) {
    Bench& b = bench();
    const int mesh = static_cast<int>(state.range(0));
    const int mode = static_cast<int>(state.range(1));
    const Frame frame = frameFor(b.meshes[mesh], kModes[mode]);
    for (auto _ : state) {
        state.PauseTiming();
        auto renderer = std::make_unique<Renderer>();
        waitForGpu();
        state.ResumeTiming();
        renderer->render(frame, kWidth, kHeight, b.target.id());
        waitForGpu();
        state.PauseTiming();
        renderer.reset();
        state.ResumeTiming();
    }
    label(state, mesh, mode);
}

void frameArguments(benchmark::internal::Benchmark* benchmark) {
    for (int mesh = 0; mesh < 2; ++mesh) {
        for (int mode = 0; mode < kModeCount; ++mode) {
            benchmark->Args({mesh, mode});
        }
    }
}

constexpr int kIterations = 5;
constexpr int kRatioIterations = 11;  // odd: the medians are iterations' own ratios
BENCHMARK(frameAgainstFloor)
    ->Apply(frameArguments)
    ->Iterations(kIterations)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(styleAgainstSolid)
    ->ArgsProduct({{0, 1}, {1, 2, 3, 4, 5}})  // chess, flat, Gouraud, lines, points
    ->Iterations(kRatioIterations)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(antialiasedAgainstAliased)
    ->ArgsProduct({{0, 1}, {0, 3, 4, 5}})  // solid, Gouraud, lines, points on both meshes
    ->Iterations(kRatioIterations)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(pickAgainstFill)
    ->DenseRange(0, 1)
    ->Iterations(kIterations)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(inspectAfterPick)
    ->ArgsProduct({{0, 1}, {0, 1}})  // Phong and chess on both meshes
    ->Iterations(kIterations)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(firstFrame)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({0, 4})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runGlBenchmarks(argc, argv, igstudio::bench().context.description());
}
