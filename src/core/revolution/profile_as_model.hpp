#pragma once

#include <optional>

#include "core/mesh.hpp"
#include "core/revolution/revolution.hpp"

namespace igstudio {

// The most points a model file may have and still be taken for a profile: the course's have
// 5 to 11, a real point cloud thousands.
inline constexpr std::size_t kMostProfilePoints = 64;

// Whether a mesh read as a model is a profile, what `--profile` revolves: at most
// kMostProfilePoints points that revolve() takes about an axis (Y first, `--profile`'s default,
// then Z and X: the first that takes them is the axis given), no lines but those joining its
// points in order (joinProfilePoints), and fewer triangles than half its points (the course's
// profile files carry one or two placeholder triangles; a surface of n points has about 2n).
// A point cloud of thousands of points, or not in a plane through an axis, is none.
[[nodiscard]] std::optional<Axis> profileAxisOf(const Mesh& mesh);

// The profile as it is shown: its points joined in file order by line segments, without the
// placeholder triangles.
void joinProfilePoints(Mesh& mesh);

}  // namespace igstudio
