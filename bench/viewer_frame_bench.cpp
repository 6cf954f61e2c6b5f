// The CPU side of one frame of a 10 x 10 array of a 1M-triangle model (issue 29):
// Viewer::buildFrame, which took the model's bounds over every vertex for each copy of the
// array, about a hundred passes over the mesh per frame on the GUI thread. The mesh's cache of
// derived data (core/mesh_cache.hpp) takes them once.
#include <benchmark/benchmark.h>

#include <memory>

#include "bench_meshes.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace {

void arrayFrame(benchmark::State& state) {
    Viewer viewer;
    viewer.setLoadedModel(std::make_shared<const Mesh>(makeClosedSphere(1'000'000)), "sphere");
    viewer.pressKey("6");
    viewer.pressKey("9");
    while (viewer.arraySize() < Viewer::kMaxArraySize) {
        viewer.pressKey("+");
    }
    const Frame first = viewer.buildFrame();
    benchmark::DoNotOptimize(first.items.data());
    for (auto _ : state) {
        const Frame frame = viewer.buildFrame();
        benchmark::DoNotOptimize(frame.items.data());
    }
    state.counters["items"] = static_cast<double>(first.items.size());
    state.counters["triangles"] = static_cast<double>(viewer.currentTriangleCount());
}

BENCHMARK(arrayFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace igstudio

BENCHMARK_MAIN();
