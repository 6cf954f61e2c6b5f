#pragma once

#include <cstddef>

#include "core/ply/ply_body.hpp"
#include "core/ply/ply_faces.hpp"

namespace igstudio {

// Reads an ascii body: one element instance per line. Big bodies are split at line breaks
// between threads, each writing its own range of the mesh arrays. Throws LoadError
// "FILE: line N: ELEMENT INDEX: ...".
FaceDropStats readAsciiBody(const PlyBodyContext& context, const PlyThreading& threading);

}  // namespace igstudio
