#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/ply/ply_header.hpp"

namespace igstudio {

struct PlyReadResult {
    Mesh mesh;
    PlyHeader header;
    std::uint64_t faceCount =
        0;  // faces in the file, before triangulation and dropping (of strips: triangles)
    std::uint64_t droppedFaces = 0;  // of those, the ones not in the mesh (see FaceDropStats)
    std::vector<std::string> warnings;
};

struct PlyReadOptions {
    // Only the vertex positions; elements after the vertex element are not read at all.
    bool verticesOnly = false;
    // 0 = as many as the machine has. Ascii bodies are split between threads.
    unsigned threads = 0;
    // Ascii bodies shorter than this per thread are read by fewer threads.
    std::size_t minBytesPerThread = std::size_t{4} << 20;
    // Runs between the header and the body; tests change the file there to check that a file
    // changed while it loads fails with a message, never a signal.
    std::function<void()> afterHeader;
};

// Throws LoadError with a message naming the file and where: "FILE: line N: ..." in the
// header and ascii bodies, "FILE: byte N: ..." in binary bodies, plus element and index.
// Regular files are mapped; anything else is read only as far as its header declares. Bytes
// after the last element are never read, only named in one warning. A file truncated while
// it is read gives "FILE: the file changed while it was read ...".
PlyReadResult readPly(const std::filesystem::path& file, const PlyReadOptions& options = {});
PlyReadResult readPlyFromMemory(std::span<const char> bytes, const std::string& sourceName,
                                const PlyReadOptions& options = {});

// The vertex positions of a profile; any face element is ignored.
std::vector<glm::vec3> readPlyPoints(const std::filesystem::path& file);

}  // namespace igstudio
