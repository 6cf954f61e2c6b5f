// libFuzzer target for the STL reader (scripts/fuzz.sh builds and runs it). Any input must
// either load into a valid, finite mesh or fail with a LoadError naming the file; a mesh that
// loads must come back the same through the binary STL writer. Anything else aborts.
#include <cstddef>
#include <cstdint>
#include <span>
#include <sstream>

#include "core/formats/mesh_writers.hpp"
#include "core/formats/stl_reader.hpp"
#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace igstudio;
    const std::span<const char> bytes(reinterpret_cast<const char*>(data), size);
    ModelReadResult result;
    if (!fuzz::loadsOrFailsCleanly([&] { return readStl(bytes, "fuzz.stl"); }, "fuzz.stl",
                                   result)) {
        return 0;
    }
    std::ostringstream out;
    writeStl(result.mesh, out);
    const std::string written = out.str();
    ModelReadResult again;
    fuzz::check(fuzz::loadsOrFailsCleanly(
        [&] {
            return readStl({written.data(), written.size()}, "again.stl");
        },
        "again.stl", again));
    fuzz::check(again.mesh.triangleCount() == result.mesh.triangleCount());
    for (std::size_t t = 0; t < result.mesh.triangleCount(); ++t) {
        for (int c = 0; c < 3; ++c) {
            fuzz::check(again.mesh.positions[again.mesh.triangles[t][c]] ==
                        result.mesh.positions[result.mesh.triangles[t][c]]);
        }
    }
    return 0;
}
