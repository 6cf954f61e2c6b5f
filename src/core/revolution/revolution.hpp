#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string_view>

#include "core/mesh.hpp"

namespace igstudio {

enum class Axis { X, Y, Z };

// "x", "y" or "z", in either case; anything else is nullopt.
[[nodiscard]] std::optional<Axis> parseAxis(std::string_view text);
[[nodiscard]] char axisName(Axis axis);  // 'X', 'Y' or 'Z'

inline constexpr int kMinRevolutionSides = 3;
inline constexpr int kMaxRevolutionSides = 100000;
// Beyond this many vertices a solid is refused rather than exhausting memory.
inline constexpr long long kMaxRevolutionVertices = 50'000'000;

// A profile is described in a half-plane bounded by the axis: a point's "radius" is its full
// perpendicular distance to the axis and its "height" its coordinate along the axis. The
// profile lies in one plane through the axis; its rings start on the reference coordinate's side
// the profile is on: x for the Y and Z axes, y for the X axis (the planes the course's profiles
// are drawn in: XY for Y and X, XZ for Z).

// Where texturing needs them: the texture v of a vertex and its normal as (radial, axial)
// components; RevolutionBuilder turns that into 3D for each angle.
struct RevolutionSurface {
    float v = 0.0F;
    glm::vec2 normal{0.0F};
};

// A run of vertices made by one RevolutionBuilder add call; only stitch looks inside.
struct RevolutionRing {
    unsigned first = 0;
    unsigned count = 0;
    bool onAxis = false;
};

// A ring builder for solids of revolution, Magnum-style: add cap vertices (on the axis) and
// rings, then stitch consecutive ones. Stitching `from` to `to` faces outward when the profile
// runs counter-clockwise in the (radius, height) half-plane, i.e. with the solid on its left:
// up the outside, down the inside, outward along a bottom cap, inward along a top cap.
// Every add call appends vertices, so make them in separate statements: the order in which
// the arguments of one call are evaluated is unspecified.
class RevolutionBuilder {
  public:
    // Plain: a ring is `sides` shared vertices and a cap vertex is one vertex: the watertight
    // solid. Textured: a ring has sides + 1 vertices (the seam column twice, u = 0 and u = 1)
    // and a cap vertex one vertex per wedge (u at the wedge's middle), each with a normal and
    // texture coordinates; only textured drawing uses it.
    enum class Style { Plain, Textured };

    using Surface = RevolutionSurface;
    using Ring = RevolutionRing;

    // Throws LoadError when sides is outside [kMinRevolutionSides, kMaxRevolutionSides].
    // startSide = -1 puts angle 0 on the negative side of the reference coordinate, so that a
    // profile drawn there keeps its own points as the first ring's vertices.
    RevolutionBuilder(Axis axis, int sides, Style style = Style::Plain, float startSide = 1.0F);

    Ring addCapVertex(float height, const Surface& surface = {});
    Ring addRing(float radius, float height, const Surface& surface = {});

    // A flat cap for textured solids: a centre vertex and a ring of the disc's own (the side's
    // ring has other normals), normal `outward` (+1 or -1) along the axis and planar texture
    // coordinates, so an image lies on the disc unmirrored seen from outside. Plain style: the
    // same as addCapVertex and addRing.
    Ring addDiscCentre(float height, float outward);
    Ring addDiscRing(float radius, float height, float outward);

    // Triangles between two consecutive rings (or a cap vertex and a ring): two per side
    // between rings, one per side in a fan. Stitching two cap vertices adds nothing.
    void stitch(const Ring& from, const Ring& to);

    [[nodiscard]] int sides() const { return static_cast<int>(sides_); }
    [[nodiscard]] Mesh finish() &&;

  private:
    [[nodiscard]] glm::vec3 direction(unsigned step) const;  // unit radial direction at angle step
    [[nodiscard]] glm::vec3 toSpace(glm::vec2 radialAxial, unsigned step) const;
    void addVertex(const glm::vec3& position, const glm::vec3& normal, const glm::vec2& texcoord);

    glm::vec3 axis_;
    glm::vec3 first_;   // radial direction at angle 0
    glm::vec3 second_;  // axis x first_: radial direction a quarter turn on
    unsigned sides_;
    Style style_;
    Mesh mesh_;
};

struct RevolutionOptions {
    Axis axis = Axis::Y;
    int sides = 32;
};

// The solid of revolution of a profile (seed section 2.2): off-axis points become rings of
// `sides` vertices, points on the axis (within 1e-5 of the profile's size) single vertices,
// and an end point off the axis gets a cap: a centre vertex, its projection on the axis, and
// a fan. The profile may run either way along the axis, and in and out. With its end caps and
// the axis it must enclose one region without crossing itself; the orientation is decided once
// for that whole region (by the sign of its swept volume), so a part lying inside another is a
// cavity facing inward. Consecutive duplicate points are dropped. A profile touching the axis
// between its ends makes one closed shell per part, sharing that axis vertex. The result has no
// repeated vertices, no degenerate or unused ones, and every edge is shared by exactly two
// triangles in opposite directions. No normals: see normals.hpp.
//
// Throws LoadError for a profile that cannot make a solid: a coordinate that is not finite,
// fewer than two distinct points, every point on the axis, points that do not lie in one plane
// through the axis (each within 15 degrees of it, turning about the axis), points on both sides
// of the axis in that plane, a part that encloses no volume, a part whose two ends meet on the
// axis, a point visited twice, a profile crossing, touching or folding back on itself or its
// caps, a side count outside [kMinRevolutionSides, kMaxRevolutionSides], or more than
// kMaxRevolutionVertices vertices.
[[nodiscard]] Mesh revolve(std::span<const glm::vec3> profile, const RevolutionOptions& options);

// The same solid for textured drawing, with normals and texture coordinates: u = 0 .. 1 with
// the angle (seam column duplicated), v by arc length along the profile, 0 at its lowest end
// and 1 at its highest (v = 1 is the image's top row once the renderer flips the rows on upload,
// so the image stands upright with +axis up). Normals are smooth along the profile (mean of the
// adjacent segments' normals) and along the axis at points on it, which get one vertex per
// wedge. Flat caps get discs of their own with planar texture coordinates. Not watertight;
// accepts and rejects exactly the profiles revolve() does.
[[nodiscard]] Mesh revolveTextured(std::span<const glm::vec3> profile,
                                   const RevolutionOptions& options);

}  // namespace igstudio
