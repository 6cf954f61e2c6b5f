#pragma once

#include "core/ply/ply_body.hpp"
#include "core/ply/ply_faces.hpp"

namespace igstudio {

// Reads a binary body in either byte order, straight into the mesh arrays; common layouts
// (float x y z vertices, uchar-counted int faces) take a fast path, and when every face is
// a triangle the faces are read by a second thread while the first reads the rest. Throws
// LoadError "FILE: byte N: ELEMENT INDEX: ...".
FaceDropStats readBinaryBody(const PlyBodyContext& context, const PlyThreading& threading);

}  // namespace igstudio
