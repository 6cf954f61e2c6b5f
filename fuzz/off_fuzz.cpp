// libFuzzer target for the OFF reader (scripts/fuzz.sh builds and runs it). Any input must
// either load into a valid, finite mesh with colours in [0, 1] or fail with a LoadError naming
// the file. Anything else aborts.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/formats/off_reader.hpp"
#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace igstudio;
    const std::span<const char> bytes(reinterpret_cast<const char*>(data), size);
    ModelReadResult result;
    if (!fuzz::loadsOrFailsCleanly([&] { return readOff(bytes, "fuzz.off"); }, "fuzz.off",
                                   result)) {
        return 0;
    }
    for (const glm::vec4& color : result.mesh.colors) {
        for (int c = 0; c < 4; ++c) {
            fuzz::check(color[c] >= 0.0F && color[c] <= 1.0F);
        }
    }
    fuzz::check(result.faceCount >= result.warnings.size());
    return 0;
}
