// Peak memory of the viewer's load path (read the PLY file, compute what normals it lacks) for
// one file, in a process of its own so nothing else has touched its heap: usage
//   ply_peak_memory FILE.ply          measure FILE
//   ply_peak_memory --make FILE.ply   first write a 4M-triangle binary grid to FILE
// Prints the resident set before the load, its peak (VmHWM) after it, the bytes of the final
// arrays (positions, normals, indices, and colours or texture coordinates if any) and the
// ratio of the growth to those bytes.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "app/io/model_loading.hpp"
#include "bench_meshes.hpp"
#include "core/load_error.hpp"
#include "core/ply/ply_writer.hpp"

namespace {

// A field of /proc/self/status in bytes (the kernel reports kB).
long long statusBytes(const std::string& field) {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
        if (line.starts_with(field + ":")) {
            return std::stoll(line.substr(field.size() + 1)) * 1024;
        }
    }
    return -1;
}

template <class T>
long long bytesOf(const std::vector<T>& data) {
    return static_cast<long long>(data.size() * sizeof(T));
}

}  // namespace

int main(int argc, char** argv) {
    const std::string usage = "usage: ply_peak_memory [--make] FILE.ply\n";
    if (argc < 2 || argc > 3 || (argc == 3 && std::string(argv[1]) != "--make")) {
        std::cerr << usage;
        return 2;
    }
    const std::string file = argv[argc - 1];
    if (argc == 3) {
        // 1415 x 1415 vertices: 3,998,792 triangles; made and written, then the process ends.
        igstudio::writePly(igstudio::makeWavyGrid(1415), file,
                           igstudio::PlyFormat::BinaryLittleEndian);
        return 0;
    }
    try {
        const long long before = statusBytes("VmRSS");
        const igstudio::LoadedModel model = igstudio::loadViewerModel(file);
        const long long peak = statusBytes("VmHWM");
        const igstudio::Mesh& mesh = *model.mesh;
        const long long arrays = bytesOf(mesh.positions) + bytesOf(mesh.normals) +
                                 bytesOf(mesh.triangles) + bytesOf(mesh.colors) +
                                 bytesOf(mesh.texcoords);
        std::printf("triangles: %zu\n", mesh.triangleCount());
        std::printf("rss before load: %.1f MB\n", static_cast<double>(before) / 1e6);
        std::printf("peak rss: %.1f MB\n", static_cast<double>(peak) / 1e6);
        std::printf("final arrays: %.1f MB\n", static_cast<double>(arrays) / 1e6);
        std::printf("peak growth / final arrays: %.2f\n",
                    static_cast<double>(peak - before) / static_cast<double>(arrays));
        return 0;
    } catch (const igstudio::LoadError& error) {
        std::cerr << "ply_peak_memory: " << error.what() << "\n";
        return 1;
    }
}
