#pragma once

#include <cstddef>

#include "core/mesh.hpp"

namespace igstudio {

// Meshes above this many triangles get a simplified stand-in, drawn while the view moves.
inline constexpr std::size_t kStandInThreshold = 200'000;
// About this many triangles: what llvmpipe fills in well under a frame budget.
inline constexpr std::size_t kStandInTriangles = 100'000;

// Whether drawing `mesh` is slow enough to want a stand-in while the view moves.
[[nodiscard]] bool wantsStandIn(const Mesh& mesh);

// The stand-in size for a mesh of `triangles` that is one part of a scene of `sceneTriangles`
// (all its parts, times the copies of an array): its share of kStandInTriangles, at least
// kMinStandInTriangles so that small parts keep their shape. 0 where no stand-in is wanted:
// the scene is at or under kStandInThreshold, or the stand-in would not be under half the mesh.
[[nodiscard]] std::size_t standInTarget(std::size_t triangles, std::size_t sceneTriangles);
inline constexpr std::size_t kMinStandInTriangles = 500;

// A simplified copy of `mesh` with about `targetTriangles` triangles, made by meshoptimizer:
// its vertices are a subset of the original's, each keeping its colour and texture
// coordinates, so every style shades it as it shades the original. Each keeps its normal too
// (a mesh without normals gets the original's vertex normals, computed on the full mesh),
// except where the sloppy pass clustered the mesh: a kept vertex then stands for a patch whose
// fine detail its own normal samples unevenly (a finely waved 4M-triangle grid came out 7%
// darker on average), so each normal is the area-weighted mean of the original's normals
// over the stand-in triangles around the vertex (the stand-in's own face normals, on the
// clustered triangles, shaded smooth spheres with shards). A mesh over twice the
// target is first brought to twice it by meshopt_simplifySloppy, which clusters vertices by
// position and is far cheaper (so a texture seam may shift by a cluster); then
// meshopt_simplify, which keeps the topology, takes it to the target: on the mesh's own
// vertices where it has texture coordinates (seams stay), with vertices that share a position
// joined where it has none. Where meshopt_simplify stops short, the sloppy one reaches the
// target. Sliver triangles folded over by the collapses are turned to face the way their
// vertex normals do. The result is vertex-cache and fetch ordered. A mesh at or under the
// target is copied as it is.
[[nodiscard]] Mesh buildStandIn(const Mesh& mesh, std::size_t targetTriangles = kStandInTriangles);

}  // namespace igstudio
