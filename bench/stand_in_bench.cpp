// The stand-in of a big mesh (issue 17): how long buildStandIn takes on 4M triangles, the size
// the goal names (ready within 2 s of loading, on two cores), and on 1M. The meshes are
// the wavy grid without normals, as a scanned PLY often comes, so the original's vertex normals
// are computed too.
#include <benchmark/benchmark.h>

#include "bench_meshes.hpp"
#include "core/stand_in.hpp"

namespace igstudio {
namespace {

const Mesh& grid(unsigned side) {
    static const Mesh big = makeWavyGrid(1415);   // 4,000,008 triangles
    static const Mesh small = makeWavyGrid(708);  // 999,698 triangles
    return side == 1415 ? big : small;
}

void standIn(benchmark::State& state) {
    const Mesh& mesh = grid(static_cast<unsigned>(state.range(0)));
    std::size_t triangles = 0;
    for (auto _ : state) {
        const Mesh result = buildStandIn(mesh);
        triangles = result.triangleCount();
        benchmark::DoNotOptimize(result.triangles.data());
    }
    state.counters["stand-in triangles"] = static_cast<double>(triangles);
    state.counters["triangles"] = static_cast<double>(mesh.triangleCount());
}

BENCHMARK(standIn)
    ->Arg(708)
    ->Arg(1415)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace igstudio

BENCHMARK_MAIN();
