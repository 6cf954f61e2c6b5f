// libFuzzer target for loadModel's detection and dispatch (scripts/fuzz.sh builds and runs
// it). The input's first byte picks the suffix hint, the rest is the file: whatever reader the
// content and hint choose, the result is a valid, finite mesh or a LoadError naming the file.
// Anything else aborts.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/formats/model_reader.hpp"
#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace igstudio;
    if (size == 0) {
        return 0;
    }
    // Nothing beside these names exists, so no OBJ/glTF reference can reach a real file.
    static constexpr std::array<const char*, 8> kNames = {
        "/nonexistent/fuzz.ply",  "/nonexistent/fuzz.obj",  "/nonexistent/fuzz.stl",
        "/nonexistent/fuzz.off",  "/nonexistent/fuzz.gltf", "/nonexistent/fuzz.glb",
        "/nonexistent/fuzz.mesh", "/nonexistent/fuzz"};
    const std::string source = kNames[data[0] % kNames.size()];
    const std::span<const char> bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    ModelReadResult result;
    if (fuzz::loadsOrFailsCleanly([&] { return loadModelFromMemory(bytes, source); }, source,
                                  result)) {
        // What is kept matches what is left: no more faces dropped than read, and triangles
        // only where some face was kept. (A kept face may give none: a PLY strip that only
        // joins others.)
        fuzz::check(result.droppedFaces <= result.faceCount);
        fuzz::check(result.mesh.triangleCount() == 0 || result.faceCount > result.droppedFaces);
    }
    return 0;
}
