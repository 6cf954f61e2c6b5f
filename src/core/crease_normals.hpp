#pragma once

#include "core/mesh.hpp"

namespace igstudio {

// The crease angle `igstudio` gives STL files unless told otherwise, in degrees. STL has no
// normals worth keeping and no smoothing groups, and its files are mostly machined parts:
// faces that meet at more than this are drawn as the edge they are, while the facets of a
// tessellated curve (a few degrees to about 20 apart on the coarse exports of 3D-printing
// parts) stay smooth. 30 degrees is also the auto-smooth angle of Blender and the default of
// several other viewers, so a part looks here as it does there.
inline constexpr float kStlCreaseDegrees = 30.0F;

// Gives `mesh` vertex normals that crease: around each vertex, the triangles that share an
// edge there and whose normals differ by at most `degrees` are one smooth group (groups grow
// across such edges, so a smooth fan stays one group however far it turns); each group gets
// its own copy of the vertex, with the normalised mean of the group's face normals, as the
// seed's average over all of them. Degenerate triangles join any group. The copies keep the
// vertex's colour and texture coordinate, and Mesh::topologyVertex names the vertex they
// came from, so that edges, closedness and chess colours are those of the mesh before the
// split; triangles stay as they were, in order. `degrees` <= 0 leaves the mesh as it is.
// Normals the mesh already has are replaced.
void splitAtCreases(Mesh& mesh, float degrees);

}  // namespace igstudio
