// Load speed of each model format igstudio reads, on the same generated 1M-triangle grid, next
// to its library used the ordinary way (tinyobjloader's LoadObj with its own triangulation,
// tinygltf's LoadASCIIFromFile / LoadBinaryFromFile, which do not even build a Mesh) and, for
// igstudio's own STL and OFF readers, the PLY path of the same mesh (binary and ascii).
#include <benchmark/benchmark.h>
#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "bench_meshes.hpp"
#include "core/atomic_file.hpp"
#include "core/formats/mesh_writers.hpp"
#include "core/formats/model_reader.hpp"
#include "core/ply/ply_writer.hpp"

namespace igstudio {
namespace {

constexpr unsigned kSide = 708;  // 2 (side - 1)^2 = 999,698 triangles

std::filesystem::path benchFile(const std::string& suffix) {
    return std::filesystem::temp_directory_path() /
           ("igstudio_formats_bench_" + std::to_string(kSide) + suffix);
}

void writeOff(const Mesh& mesh, const std::filesystem::path& file) {
    writeFileAtomically(file, [&](std::ostream& out) {
        out << "OFF\n" << mesh.vertexCount() << ' ' << mesh.triangleCount() << " 0\n";
        for (const glm::vec3& p : mesh.positions) {
            out << p.x << ' ' << p.y << ' ' << p.z << '\n';
        }
        for (const glm::uvec3& t : mesh.triangles) {
            out << "3 " << t.x << ' ' << t.y << ' ' << t.z << '\n';
        }
    });
}

// Positions then 32-bit indices; the JSON that describes them, with `uri` for the buffer or
// none (GLB).
std::string gltfJson(const Mesh& mesh, std::size_t positionBytes, std::size_t indexBytes,
                     const std::string& uri) {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
           R"("buffers":[{"byteLength":)" +
           std::to_string(positionBytes + indexBytes) +
           (uri.empty() ? std::string() : R"(,"uri":")" + uri + "\"") +
           R"(}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
           std::to_string(positionBytes) + R"(},{"buffer":0,"byteOffset":)" +
           std::to_string(positionBytes) + R"(,"byteLength":)" + std::to_string(indexBytes) +
           R"(}],"accessors":[{"bufferView":0,"componentType":5126,"count":)" +
           std::to_string(mesh.vertexCount()) +
           R"(,"type":"VEC3"},{"bufferView":1,"componentType":5125,"count":)" +
           std::to_string(mesh.triangleCount() * 3) + R"(,"type":"SCALAR"}]})";
}

void writeGltfFiles(const Mesh& mesh) {
    std::string blob(reinterpret_cast<const char*>(mesh.positions.data()),
                     mesh.positions.size() * sizeof(glm::vec3));
    const std::size_t positionBytes = blob.size();
    blob.append(reinterpret_cast<const char*>(mesh.triangles.data()),
                mesh.triangles.size() * sizeof(glm::uvec3));
    const std::size_t indexBytes = blob.size() - positionBytes;
    const std::string binName = benchFile(".bin").filename().string();
    writeFileAtomically(benchFile(".bin"), [&](std::ostream& out) { out << blob; });
    writeFileAtomically(benchFile(".gltf"), [&](std::ostream& out) {
        out << gltfJson(mesh, positionBytes, indexBytes, binName);
    });
    std::string json = gltfJson(mesh, positionBytes, indexBytes, "");
    json.resize((json.size() + 3) / 4 * 4, ' ');
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<char*>(&v), 4); };
    const std::string glb =
        "glTF" + u32(2) + u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + blob.size())) +
        u32(static_cast<std::uint32_t>(json.size())) + "JSON" + json +
        u32(static_cast<std::uint32_t>(blob.size())) + std::string("BIN\0", 4) + blob;
    writeFileAtomically(benchFile(".glb"), [&](std::ostream& out) { out << glb; });
}

void makeFilesOnce() {
    if (std::filesystem::exists(benchFile(".glb"))) {
        return;
    }
    const Mesh mesh = makeWavyGrid(kSide);
    writeMeshFile(mesh, benchFile(".obj"), false);
    writeMeshFile(mesh, benchFile(".stl"), false);
    writePly(mesh, benchFile("_binary.ply"), PlyFormat::BinaryLittleEndian);
    writePly(mesh, benchFile("_ascii.ply"), PlyFormat::Ascii);
    writeOff(mesh, benchFile(".off"));
    writeGltfFiles(mesh);
}

void setCounters(benchmark::State& state, const std::filesystem::path& file) {
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(std::filesystem::file_size(file)));
}

const char* kSuffixes[] = {".obj", ".stl", ".off", ".gltf", ".glb", "_binary.ply", "_ascii.ply"};

void loadModelBench(benchmark::State& state) {
    makeFilesOnce();
    const std::filesystem::path file = benchFile(kSuffixes[state.range(0)]);
    state.SetLabel(std::string("igstudio ") + kSuffixes[state.range(0)]);
    for (auto _ : state) {
        const ModelReadResult result = loadModel(file);
        benchmark::DoNotOptimize(result.mesh.triangles.data());
    }
    setCounters(state, file);
}
BENCHMARK(loadModelBench)->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->UseRealTime();

void tinyobjloaderBench(benchmark::State& state) {
    makeFilesOnce();
    const std::filesystem::path file = benchFile(".obj");
    state.SetLabel("tinyobjloader LoadObj .obj");
    for (auto _ : state) {
        tinyobj::attrib_t attrib;
        std::vector<tinyobj::shape_t> shapes;
        std::vector<tinyobj::material_t> materials;
        std::string warn;
        std::string err;
        if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, file.c_str(), nullptr,
                              true)) {
            state.SkipWithError(("tinyobjloader: " + err).c_str());
            break;
        }
        benchmark::DoNotOptimize(attrib.vertices.data());
    }
    setCounters(state, file);
}
BENCHMARK(tinyobjloaderBench)->Unit(benchmark::kMillisecond)->UseRealTime();

void tinygltfBench(benchmark::State& state) {
    makeFilesOnce();
    const bool binary = state.range(0) == 1;
    const std::filesystem::path file = benchFile(binary ? ".glb" : ".gltf");
    state.SetLabel(binary ? "tinygltf LoadBinaryFromFile .glb"
                          : "tinygltf LoadASCIIFromFile .gltf");
    for (auto _ : state) {
        tinygltf::TinyGLTF loader;
        tinygltf::Model model;
        std::string err;
        std::string warn;
        const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
                               : loader.LoadASCIIFromFile(&model, &err, &warn, file);
        if (!ok || model.buffers.empty()) {
            state.SkipWithError(("tinygltf: " + err).c_str());
            break;
        }
        benchmark::DoNotOptimize(model.buffers.front().data.data());
    }
    setCounters(state, file);
}
BENCHMARK(tinygltfBench)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace igstudio

BENCHMARK_MAIN();
