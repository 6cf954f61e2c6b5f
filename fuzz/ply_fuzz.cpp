// libFuzzer target for the PLY reader (scripts/fuzz-ply.sh builds and runs it). Any input
// must either load into a valid mesh or fail with a LoadError; and the result must not
// depend on how many threads read it. Anything else aborts.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/ply/ply_writer.hpp"
#include "fuzz_checks.hpp"

namespace {

using igstudio::LoadError;
using igstudio::Mesh;
using igstudio::PlyReadOptions;
using igstudio::PlyReadResult;
using igstudio::fuzz::allFinite;
using igstudio::fuzz::check;

struct Outcome {
    bool loaded = false;
    std::string error;
    PlyReadResult result;
};

Outcome readWith(std::span<const char> bytes, unsigned threads, bool verticesOnly) {
    PlyReadOptions options;
    options.threads = threads;
    options.minBytesPerThread = 1;  // split even tiny inputs, to reach the chunk boundaries
    options.verticesOnly = verticesOnly;
    Outcome outcome;
    try {
        outcome.result = igstudio::readPlyFromMemory(bytes, "fuzz.ply", options);
        outcome.loaded = true;
    } catch (const LoadError& error) {
        outcome.error = error.what();
    }
    return outcome;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameMesh(const Mesh& a, const Mesh& b) {
    return sameBits(a.positions, b.positions) && sameBits(a.triangles, b.triangles) &&
           sameBits(a.normals, b.normals) && sameBits(a.colors, b.colors) &&
           sameBits(a.texcoords, b.texcoords);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const char> bytes(reinterpret_cast<const char*>(data), size);
    const Outcome single = readWith(bytes, 1, false);
    const Outcome split = readWith(bytes, 3, false);
    check(single.loaded == split.loaded && single.error == split.error);
    static_cast<void>(readWith(bytes, 1, true));
    if (!single.loaded) {
        check(single.error.rfind("fuzz.ply: ", 0) == 0);
        return 0;
    }
    const Mesh& mesh = single.result.mesh;
    check(igstudio::describeInvalidMesh(mesh).empty());
    check(allFinite(mesh));
    check(sameMesh(mesh, split.result.mesh));
    check(single.result.warnings == split.result.warnings);
    const std::string written =
        igstudio::writePlyToString(mesh, igstudio::PlyFormat::BinaryLittleEndian);
    const Outcome again = readWith({written.data(), written.size()}, 1, false);
    check(again.loaded && sameMesh(again.result.mesh, mesh));
    return 0;
}
