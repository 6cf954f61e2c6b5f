// Geometry speed on 1M-triangle meshes: normals (triangles/s), solids of revolution
// (vertices/s), and the per-mesh data the renderer builds lazily the first time a mode needs it
// (unique edges, chess colouring, face normals) or once at upload (closedness for culling).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench_meshes.hpp"
#include "core/normal_lines.hpp"
#include "core/normals.hpp"
#include "core/revolution/revolution.hpp"
#include "core/topology.hpp"

namespace igstudio {
namespace {

constexpr unsigned kTriangles = 1'000'000;

const Mesh& sphere() {
    static const Mesh mesh = makeClosedSphere(kTriangles);
    return mesh;
}

void setTriangleRate(benchmark::State& state, const Mesh& mesh) {
    state.counters["triangles/s"] = benchmark::Counter(
        static_cast<double>(mesh.triangleCount()) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate);
}

void faceNormalsOf1M(benchmark::State& state) {
    static_cast<void>(sphere());  // made before the clock starts
    for (auto _ : state) {
        benchmark::DoNotOptimize(faceNormals(sphere()).data());
    }
    setTriangleRate(state, sphere());
}

void vertexNormalsOf1M(benchmark::State& state) {
    const std::vector<glm::vec3> faces = faceNormals(sphere());
    for (auto _ : state) {
        benchmark::DoNotOptimize(vertexNormals(sphere(), faces).data());
    }
    setTriangleRate(state, sphere());
}

// The normals view's lines (key n), built once per mesh: a 1M-triangle mesh shows every 5th.
void faceNormalLinesOf1M(benchmark::State& state) {
    static_cast<void>(sphere());
    for (auto _ : state) {
        benchmark::DoNotOptimize(faceNormalLines(sphere()).origins.data());
    }
    setTriangleRate(state, sphere());
}

void vertexNormalLinesOf1M(benchmark::State& state) {
    static_cast<void>(sphere());
    for (auto _ : state) {
        benchmark::DoNotOptimize(vertexNormalLines(sphere()).origins.data());
    }
    setTriangleRate(state, sphere());
}

void uniqueEdgesOf1M(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(uniqueEdges(sphere()).data());
    }
    setTriangleRate(state, sphere());
}

void chessColouringOf1M(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(chessColouring(sphere()).data());
    }
    setTriangleRate(state, sphere());
}

void closedCheckOf1M(benchmark::State& state) {
    for (auto _ : state) {
        benchmark::DoNotOptimize(isClosedAndConsistentlyOriented(sphere()));
    }
    setTriangleRate(state, sphere());
}

// An open mesh: the one pass over its directed edges answers, without the grouping.
void closedCheckOfOpen1M(benchmark::State& state) {
    static const Mesh grid = makeWavyGrid(708);
    for (auto _ : state) {
        benchmark::DoNotOptimize(isClosedAndConsistentlyOriented(grid));
    }
    setTriangleRate(state, grid);
}

// A 1000-point wavy profile revolved with 1000 sides: about 1M vertices, 2M triangles.
void revolve1MVertices(benchmark::State& state) {
    std::vector<glm::vec3> profile;
    constexpr int kPoints = 1000;
    for (int i = 0; i < kPoints; ++i) {
        const float height = static_cast<float>(i) / kPoints * 4.0F;
        profile.emplace_back(1.5F + 0.5F * std::sin(height * 3.0F), height, 0.0F);
    }
    const RevolutionOptions options{Axis::Y, 1000};
    std::size_t vertices = 0;
    for (auto _ : state) {
        const Mesh mesh = revolve(profile, options);
        vertices = mesh.vertexCount();
        benchmark::DoNotOptimize(mesh.positions.data());
    }
    state.counters["vertices/s"] =
        benchmark::Counter(static_cast<double>(vertices) * static_cast<double>(state.iterations()),
                           benchmark::Counter::kIsRate);
}

BENCHMARK(faceNormalsOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(vertexNormalsOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(faceNormalLinesOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(vertexNormalLinesOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(uniqueEdgesOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(chessColouringOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(closedCheckOf1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(closedCheckOfOpen1M)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(revolve1MVertices)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace igstudio

BENCHMARK_MAIN();
