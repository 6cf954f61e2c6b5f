#pragma once

#include <cstddef>

#include "core/ply_body.hpp"
#include "core/ply_faces.hpp"

namespace igstudio {

struct PlyAsciiThreading {
    unsigned threads = 0;  // 0: as many as the machine has
    std::size_t minBytesPerThread = std::size_t{4} << 20;
};

// Reads an ascii body: one element instance per line. Big bodies are split at line breaks
// between threads, each writing its own range of the mesh arrays. Throws LoadError
// "FILE: line N: ELEMENT INDEX: ...".
FaceDropStats readAsciiBody(const PlyBodyContext& context, const PlyAsciiThreading& threading);

}  // namespace igstudio
