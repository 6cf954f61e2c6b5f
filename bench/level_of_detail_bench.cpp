// Level of detail (issue 17), off-screen at 1024x768, each ratio measured in one run with its
// frames drawn in turn: the moving frame of a 4M-triangle model (its stand-in, single-sampled,
// as the window draws a moving view) against its own still frame and against the still frame
// of a 100k-triangle model; how close the moving frame looks (silhouette IoU, mean brightness);
// the points layer against the fill and against a minimal GL_POINTS loop; and whether
// meshoptimizer's vertex cache and fetch order speeds llvmpipe's full frames.
#include <benchmark/benchmark.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench_meshes.hpp"
#include "core/normals.hpp"
#include "gl_benchmark_main.hpp"
#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/gpu_mesh.hpp"
#include "render/headless_context.hpp"
#include "render/render_sync.hpp"
#include "render/renderer.hpp"
#include "render/shader_program.hpp"
#include "scene/cloud_point_size.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

constexpr int kWidth = 1024;
constexpr int kHeight = 768;

std::shared_ptr<const Mesh> grid(unsigned side) {
    Mesh mesh = makeWavyGrid(side);
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

struct Bench {
    HeadlessContext context;
    Renderer renderer;
    Framebuffer target{Framebuffer::Kind::Colour, kWidth, kHeight};
};

std::shared_ptr<const Mesh> closedSphere(unsigned triangles) {
    Mesh mesh = makeClosedSphere(triangles);
    ensureVertexNormals(mesh);
    return std::make_shared<const Mesh>(std::move(mesh));
}

Bench& bench() {
    static Bench instance;
    return instance;
}

// A viewer showing `mesh` as object 6 in the Gouraud style with `keys` pressed after, no axes.
std::unique_ptr<Viewer> viewerOf(const std::shared_ptr<const Mesh>& mesh, const char* keys = "") {
    auto viewer = std::make_unique<Viewer>();
    viewer->setViewportSize(kWidth, kHeight);
    viewer->setLoadedModel(mesh, "bench");
    viewer->setAxesVisible(false);
    viewer->pressKey("6");
    viewer->pressKey("F4");
    std::string key;
    for (const char* c = keys;; ++c) {
        if (*c == ' ' || *c == '\0') {
            if (!key.empty()) {
                viewer->pressKey(key);
            }
            key.clear();
            if (*c == '\0') {
                break;
            }
        } else {
            key += *c;
        }
    }
    return viewer;
}

double timeMs(const std::function<void()>& draw) {
    const auto start = std::chrono::steady_clock::now();
    draw();
    waitForGpu();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

double drawMs(const Frame& frame, bool antialiased) {
    Bench& b = bench();
    b.renderer.setAntialiasing(antialiased);
    return timeMs([&] { b.renderer.render(frame, kWidth, kHeight, b.target.id()); });
}

RgbaImage drawImage(const Frame& frame, bool antialiased) {
    drawMs(frame, antialiased);
    return bench().target.readColour();
}

// Times `draws` in turn, `iterations` times (the order rotating), and keeps each one's fastest.
std::vector<double> fastestInTurn(const std::vector<std::function<double()>>& draws,
                                  benchmark::State& state) {
    std::vector<double> best(draws.size(), 1e300);
    for (const auto& draw : draws) {
        draw();  // uploads and first-use data, not timed
    }
    std::size_t first = 0;
    for (auto _ : state) {
        for (std::size_t i = 0; i < draws.size(); ++i) {
            const std::size_t which = (first + i) % draws.size();
            best[which] = std::min(best[which], draws[which]());
        }
        ++first;
        state.SetIterationTime(best[0] / 1e3);
    }
    return best;
}

struct Likeness {
    double iou = 0.0;         // of the pixels that are not background
    double brightness = 0.0;  // mean grey of b's object pixels over a's
};

Likeness likeness(const RgbaImage& a, const RgbaImage& b) {
    const std::uint8_t* background = a.at(0, 0);
    const auto isObject = [&](const RgbaImage& image, int x, int y) {
        const std::uint8_t* p = image.at(x, y);
        return p[0] != background[0] || p[1] != background[1] || p[2] != background[2];
    };
    const auto grey = [](const std::uint8_t* p) {
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    };
    double both = 0;
    double either = 0;
    double light[2] = {0, 0};
    double count[2] = {0, 0};
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const bool inA = isObject(a, x, y);
            const bool inB = isObject(b, x, y);
            both += inA && inB ? 1 : 0;
            either += inA || inB ? 1 : 0;
            light[0] += inA ? grey(a.at(x, y)) : 0.0;
            light[1] += inB ? grey(b.at(x, y)) : 0.0;
            count[0] += inA ? 1 : 0;
            count[1] += inB ? 1 : 0;
        }
    }
    return {both / either, (light[1] / count[1]) / (light[0] / count[0])};
}

void movingFrame(benchmark::State& state) {
    // range(0): 0 the open wavy grid (4,000,008 and 100,352 triangles), 1 the closed sphere.
    const bool sphere = state.range(0) == 1;
    const auto big = sphere ? closedSphere(4'000'000) : grid(1415);
    const auto small = sphere ? closedSphere(100'000) : grid(225);
    const auto loaded = std::chrono::steady_clock::now();
    std::unique_ptr<Viewer> viewer = viewerOf(big);
    viewer->requestStandIns();
    viewer->waitForStandIns();
    const double readyMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - loaded)
            .count();
    Frame still = viewer->buildFrame();
    Frame moving = still;
    moving.coarse = true;
    const Frame smallStill = viewerOf(small)->buildFrame();
    const std::vector<double> best = fastestInTurn(
        {[&] { return drawMs(moving, false); }, [&] { return drawMs(still, false); },
         [&] { return drawMs(still, true); }, [&] { return drawMs(smallStill, false); },
         [&] { return drawMs(smallStill, true); }},
        state);
    state.counters["standin_ready_ms"] = readyMs;
    state.counters["standin_triangles"] =
        static_cast<double>(still.items.front().standIn->triangleCount());
    state.counters["moving_ms"] = best[0];
    state.counters["still_aliased_ms"] = best[1];
    state.counters["still_ms"] = best[2];
    state.counters["small_aliased_ms"] = best[3];
    state.counters["small_ms"] = best[4];
    state.counters["still_over_moving"] = best[2] / best[0];
    state.counters["still_aliased_over_moving"] = best[1] / best[0];
    state.counters["moving_over_small_aliased"] = best[0] / best[3];
    state.counters["moving_over_small"] = best[0] / best[4];

    // How the moving frame looks against the still one the user then sees (anti-aliased), and
    // against the full mesh drawn single-sampled too (what the stand-in itself changes).
    const RgbaImage shown = drawImage(moving, false);
    const Likeness toStill = likeness(drawImage(still, true), shown);
    const Likeness toAliased = likeness(drawImage(still, false), shown);
    state.counters["silhouette_iou"] = toStill.iou;
    state.counters["brightness_ratio"] = toStill.brightness;
    state.counters["silhouette_iou_aliased"] = toAliased.iou;
    state.counters["brightness_ratio_aliased"] = toAliased.brightness;
    state.SetLabel(sphere ? "closed sphere, Gouraud" : "open wavy grid, Gouraud");
    bench().renderer.setAntialiasing(true);
}

// The points layer alone, single-sampled, against the solid fill of the same 1M-triangle grid
// and against a minimal loop: the line program, the point size and shape igstudio chose set
// once, one glDrawArrays(GL_POINTS) over the vertex buffer.
void pointsAgainstFill(benchmark::State& state) {
    const auto mesh = grid(708);  // 999,698 triangles
    const Frame points = viewerOf(mesh, "F1 f p")->buildFrame();
    const Frame fill = viewerOf(mesh, "F1")->buildFrame();
    GpuMesh gpu(mesh);
    ShaderProgram program{"line.vert", "line.frag", {}};
    program.use();
    program.set("uViewProjection", points.projection * points.view);
    program.set("uModel", points.items.front().model);
    program.set("uUseVertexColour", false);
    program.set("uColour", glm::vec3(0.85F, 0.15F, 0.10F));
    // The size and shape the renderer picks for these points (renderer.cpp's drawWire).
    const float size =
        std::min(6.0F, cloudPointSize(gpu.bounds(*mesh),
                                      points.projection * points.view * points.items.front().model,
                                      kWidth, kHeight, gpu.vertexCount()));
    program.set("uPointSize", size);
    program.set("uRoundPoints", size > 3.0F);
    Bench& b = bench();
    const auto minimal = [&] {
        return timeMs([&] {
            glBindFramebuffer(GL_FRAMEBUFFER, b.target.id());
            glViewport(0, 0, kWidth, kHeight);
            glEnable(GL_DEPTH_TEST);
            glEnable(GL_PROGRAM_POINT_SIZE);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            program.use();
            gpu.drawPoints();
        });
    };
    const std::vector<double> best = fastestInTurn(
        {[&] { return drawMs(points, false); }, [&] { return drawMs(fill, false); }, minimal},
        state);
    state.counters["points_ms"] = best[0];
    state.counters["fill_ms"] = best[1];
    state.counters["minimal_points_ms"] = best[2];
    state.counters["points_over_fill"] = best[0] / best[1];
    state.counters["points_over_minimal"] = best[0] / best[2];
    state.counters["point_size"] = size;
    b.renderer.setAntialiasing(true);
}

// The same mesh in its own order and in meshoptimizer's vertex cache then fetch order, its
// solid and Gouraud full frames in turn (range(0): 0 the 1M grid, 1 the 1M closed sphere).
void vertexCacheOrder(benchmark::State& state) {
    Mesh mesh = state.range(0) == 0 ? makeWavyGrid(708) : makeClosedSphere(1'000'000);
    ensureVertexNormals(mesh);
    Mesh ordered = mesh;
    auto* indices = &ordered.triangles[0].x;
    const std::size_t indexCount = ordered.triangles.size() * 3;
    meshopt_optimizeVertexCache(indices, indices, indexCount, ordered.positions.size());
    std::vector<unsigned> remap(ordered.positions.size());
    meshopt_optimizeVertexFetchRemap(remap.data(), indices, indexCount, ordered.positions.size());
    meshopt_remapIndexBuffer(indices, indices, indexCount, remap.data());
    meshopt_remapVertexBuffer(ordered.positions.data(), ordered.positions.data(),
                              ordered.positions.size(), sizeof(glm::vec3), remap.data());
    meshopt_remapVertexBuffer(ordered.normals.data(), ordered.normals.data(),
                              ordered.normals.size(), sizeof(glm::vec3), remap.data());
    const auto own = std::make_shared<const Mesh>(std::move(mesh));
    const auto optimised = std::make_shared<const Mesh>(std::move(ordered));
    const Frame frames[2] = {viewerOf(own)->buildFrame(), viewerOf(optimised)->buildFrame()};
    const std::vector<double> best = fastestInTurn(
        {[&] { return drawMs(frames[0], false); }, [&] { return drawMs(frames[1], false); }},
        state);
    state.counters["own_order_ms"] = best[0];
    state.counters["optimised_ms"] = best[1];
    state.counters["optimised_over_own"] = best[1] / best[0];
    state.SetLabel(state.range(0) == 0 ? "open grid, Gouraud" : "closed sphere, Gouraud, culled");
    bench().renderer.setAntialiasing(true);
}

BENCHMARK(movingFrame)
    ->DenseRange(0, 1)
    ->Iterations(5)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(pointsAgainstFill)->Iterations(7)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(vertexCacheOrder)
    ->DenseRange(0, 1)
    ->Iterations(7)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace igstudio

int main(int argc, char** argv) {
    return igstudio::runGlBenchmarks(argc, argv, igstudio::bench().context.description());
}
