// PLY loading speed on a generated 4M-triangle mesh in each format, next to the time it
// takes just to read the same file's bytes from the page cache.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "bench_meshes.hpp"
#include "core/mesh.hpp"
#include "core/ply_reader.hpp"
#include "core/ply_writer.hpp"

namespace igstudio {
namespace {

std::filesystem::path benchFile(PlyFormat format) {
    return std::filesystem::temp_directory_path() /
           ("igstudio_bench_" + formatName(format) + ".ply");
}

void makeFilesOnce() {
    static const bool made = [] {
        // 1415 x 1415 vertices: 3,998,792 triangles.
        const Mesh mesh = makeWavyGrid(1415);
        for (PlyFormat format :
             {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
            writePly(mesh, benchFile(format), format);
        }
        return true;
    }();
    static_cast<void>(made);
}

PlyFormat formatOf(const benchmark::State& state) {
    return static_cast<PlyFormat>(state.range(0));
}

void readFileBytes(benchmark::State& state) {
    makeFilesOnce();
    const std::filesystem::path file = benchFile(formatOf(state));
    const auto size = static_cast<std::size_t>(std::filesystem::file_size(file));
    std::vector<char> buffer(size);
    for (auto _ : state) {
        const int fd = open(file.c_str(), O_RDONLY);
        std::size_t done = 0;
        while (done < size) {
            const ssize_t got = read(fd, buffer.data() + done, size - done);
            if (got <= 0) {
                break;
            }
            done += static_cast<std::size_t>(got);
        }
        close(fd);
        benchmark::DoNotOptimize(buffer.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
    state.SetLabel(formatName(formatOf(state)));
}

void loadPly(benchmark::State& state) {
    makeFilesOnce();
    const std::filesystem::path file = benchFile(formatOf(state));
    const auto size = static_cast<std::size_t>(std::filesystem::file_size(file));
    for (auto _ : state) {
        PlyReadResult result = readPly(file);
        benchmark::DoNotOptimize(result.mesh.positions.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
    state.SetLabel(formatName(formatOf(state)));
}

BENCHMARK(readFileBytes)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(loadPly)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace igstudio

BENCHMARK_MAIN();
