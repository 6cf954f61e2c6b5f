// PLY loading speed on generated meshes of 250K, 1M and 4M triangles in each format, next to
// the time it takes just to read the same file's bytes from the page cache. Arguments:
// (format, grid side); the label says the format, the counters the file size and triangles.
// loadPlyQuads reads the same grids as binary little endian quads (2 triangles each), the
// faces' general path.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench_meshes.hpp"
#include "core/mesh.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/ply/ply_writer.hpp"

namespace igstudio {
namespace {

// Grid sides: 2 (side - 1)^2 triangles, about 250K, 1M and 4M.
constexpr unsigned kSides[] = {354, 708, 1415};

std::filesystem::path benchFile(PlyFormat format, unsigned side) {
    return std::filesystem::temp_directory_path() /
           ("igstudio_bench_" + formatName(format) + "_" + std::to_string(side) + ".ply");
}

void makeFilesOnce(unsigned side) {
    const PlyFormat formats[] = {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian,
                                 PlyFormat::BinaryBigEndian};
    bool missing = false;
    for (PlyFormat format : formats) {
        missing = missing || !std::filesystem::exists(benchFile(format, side));
    }
    if (!missing) {
        return;
    }
    const Mesh mesh = makeWavyGrid(side);
    for (PlyFormat format : formats) {
        writePly(mesh, benchFile(format, side), format);
    }
}

// The grid's vertices and one uchar-counted int quad per grid cell, binary little endian.
std::filesystem::path quadFileOnce(unsigned side) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("igstudio_bench_quads_" + std::to_string(side) + ".ply");
    if (std::filesystem::exists(file)) {
        return file;
    }
    const Mesh mesh = makeWavyGrid(side);
    const std::size_t quads = std::size_t{side - 1} * (side - 1);
    std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                        std::to_string(mesh.vertexCount()) +
                        "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                        std::to_string(quads) +
                        "\nproperty list uchar int vertex_indices\nend_header\n";
    bytes.append(reinterpret_cast<const char*>(mesh.positions.data()),
                 mesh.positions.size() * sizeof(glm::vec3));
    for (unsigned j = 0; j + 1 < side; ++j) {
        for (unsigned i = 0; i + 1 < side; ++i) {
            const std::uint32_t a = j * side + i;
            const std::uint32_t corners[4] = {a, a + 1, a + side + 1, a + side};
            bytes += '\4';
            bytes.append(reinterpret_cast<const char*>(corners), sizeof(corners));
        }
    }
    std::ofstream(file, std::ios::binary) << bytes;
    return file;
}

PlyFormat formatOf(const benchmark::State& state) {
    return static_cast<PlyFormat>(state.range(0));
}

std::filesystem::path fileOf(const benchmark::State& state) {
    const auto side = static_cast<unsigned>(state.range(1));
    makeFilesOnce(side);
    return benchFile(formatOf(state), side);
}

void describe(benchmark::State& state, std::size_t size) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
    state.SetLabel(formatName(formatOf(state)));
    const auto side = static_cast<double>(state.range(1));
    state.counters["file_bytes"] = static_cast<double>(size);
    state.counters["triangles"] = 2.0 * (side - 1.0) * (side - 1.0);
}

void allSizes(benchmark::internal::Benchmark* benchmark) {
    for (const unsigned side : kSides) {
        for (int format = 0; format < 3; ++format) {
            benchmark->Args({format, side});
        }
    }
}

void readFileBytes(benchmark::State& state) {
    const std::filesystem::path file = fileOf(state);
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
    describe(state, size);
}

void loadPly(benchmark::State& state) {
    const std::filesystem::path file = fileOf(state);
    const auto size = static_cast<std::size_t>(std::filesystem::file_size(file));
    for (auto _ : state) {
        PlyReadResult result = readPly(file);
        benchmark::DoNotOptimize(result.mesh.positions.data());
    }
    describe(state, size);
}

void loadPlyQuads(benchmark::State& state) {
    const auto side = static_cast<unsigned>(state.range(0));
    const std::filesystem::path file = quadFileOnce(side);
    const auto size = static_cast<std::size_t>(std::filesystem::file_size(file));
    for (auto _ : state) {
        PlyReadResult result = readPly(file);
        benchmark::DoNotOptimize(result.mesh.triangles.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * size));
    state.SetLabel("binary_little_endian quads");
    state.counters["file_bytes"] = static_cast<double>(size);
    state.counters["triangles"] = 2.0 * (side - 1.0) * (side - 1.0);
}

BENCHMARK(readFileBytes)->Apply(allSizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(loadPly)->Apply(allSizes)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(loadPlyQuads)
    ->Arg(kSides[0])
    ->Arg(kSides[1])
    ->Arg(kSides[2])
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace igstudio

BENCHMARK_MAIN();
