#pragma once

#include "core/mesh.hpp"

namespace igstudio {

// The course's solids of revolution about the Y axis, sized like the cube [-1, 1]^3 so the
// camera frames every object alike. Each is built with RevolutionBuilder, so it keeps the
// invariants of revolve(): shared vertices, outward triangles, watertight. `sides` is the
// number of wedges around the axis, `rings` the number of bands from pole to pole; both are
// clamped to their smallest useful values (3 and 2).

// Base of radius 1 at y = -1 with a centre vertex, apex at y = +1. Normals: mean of the
// adjacent faces (seed 4.2.1).
[[nodiscard]] Mesh makeCone(int sides = 32);

// Radius 1, from y = -1 to y = +1, both caps with a centre vertex. Normals as the cone's.
[[nodiscard]] Mesh makeCylinder(int sides = 32);

// The unit sphere, poles on the Y axis. Its normals are exact: the normalised positions.
[[nodiscard]] Mesh makeSphere(int sides = 32, int rings = 16);

// Texture coordinates follow OpenGL's convention, as the renderer and PLY files from modelling
// tools do: the renderer flips image rows on upload, so v = 0 is the image's bottom row and
// v = 1 its top row, and an image stands upright where v grows with +Y.

// For textured drawing: the cylinder with its seam column duplicated (u = 0 and u = 1 at
// angle 0), the side's v from 0 at the bottom to 1 at the top, and caps of their own vertices
// with planar texture coordinates. Normals exact: radial on the side, +-Y on the caps.
[[nodiscard]] Mesh makeTexturedCylinder(int sides = 32);

// For textured drawing: the unit sphere with its seam duplicated and one pole vertex per
// wedge; u with the angle, v with the latitude (0 at the south pole, 1 at the north pole, +Y).
// Normals exact.
[[nodiscard]] Mesh makeTexturedSphere(int sides = 32, int rings = 16);

// The chess board of seed 4.2: the square [-1, 1]^2 in the plane z = 0, facing +Z, four
// vertices and two triangles, texture coordinates so the image covers it exactly: u = (x + 1) / 2,
// v = (y + 1) / 2. Seen from +Z with +Y up the image is upright: the board's top-left corner
// (-1, +1) has (u, v) = (0, 1), the image's top-left corner after the renderer's row flip.
[[nodiscard]] Mesh makeChessBoard();

}  // namespace igstudio
