#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "scene/camera.hpp"
#include "scene/draw_item.hpp"
#include "scene/frame.hpp"
#include "scene/framing.hpp"

namespace igstudio {

// How the viewer shows every object: turned so that the model's up axis points along +Y, its
// meshes drawn in one fill style (the textured styles draw a mesh's seam variant, if it has one).
struct Showing {
    glm::mat4 turn{1.0F};
    FillStyle style = FillStyle::Solid;
};

// What the camera is to frame: copies of the object at `offsets` (world space), seen along
// `axes` in a view of `aspect` (width over height), the target starting from `centre`.
struct FramingRequest {
    std::span<const glm::dvec3> offsets;
    glm::dvec3 centre{0.0};
    ViewAxes axes;
    double aspect = 1.0;
};

// What the viewer shows: a mesh (ShownMesh), the crane (ShownCrane) or an n x n array of one of
// them (ShownArray). The viewer asks it, and never which object it is, for everything that differs
// between them: what a frame draws, how the camera frames it, the frames view's axes and the
// normals' length. A new kind of object is a new implementation, not a new case in the viewer.
class ShownObject {
  public:
    ShownObject() = default;
    virtual ~ShownObject() = default;
    ShownObject(const ShownObject&) = delete;
    ShownObject& operator=(const ShownObject&) = delete;

    // The name the status line, the panel and an exported file's default name give it.
    [[nodiscard]] virtual const std::string& name() const = 0;
    // What it draws: its parts turned by showing.turn, each with its mesh for showing.style. Each
    // item's pickObject says which copy of an array it belongs to and its firstTriangle where its
    // triangles start in that copy's numbering; only ShownArray sets them (a single object is
    // numbered by the array of one the viewer shows it in).
    [[nodiscard]] virtual std::vector<DrawItem> items(const Showing& showing) const = 0;
    // The box the camera frames: by default the box of its items.
    [[nodiscard]] virtual Bounds framingBounds(const Showing& showing) const;
    // Where the camera looks from and at to frame copies of it (frameFor in scene/framing.hpp):
    // by default so that every vertex of every copy is in view, a sphere filling the view as a
    // sphere and not as the box around it. None when there is nothing to frame.
    [[nodiscard]] virtual std::optional<Framed> frame(const Showing& showing,
                                                      const FramingRequest& request) const;
    // The frames view's axes of it placed by `place`: by default one node, the model's own
    // origin and axes.
    virtual void appendNodeAxes(const Showing& showing, const glm::mat4& place,
                                std::vector<NodeAxes>& out) const;
    // The normals view's line length and the frames view's axes length (of an undriven node), in
    // world units: by default fractions of the diagonal of the framed box, long enough to read and
    // short enough not to cover the model.
    [[nodiscard]] virtual float normalLength(const Showing& showing) const;
    [[nodiscard]] virtual float nodeAxesLength(const Showing& showing) const;
    // Where the camera turns to orbit when copy `copy` of it is picked: none where there is one
    // copy (the camera keeps its target).
    [[nodiscard]] virtual std::optional<glm::vec3> pickedCentre(const Showing& showing,
                                                                std::uint32_t copy) const;
};

// Extends `bounds` by the eight corners of `box` carried by `model`.
void extendByCorners(Bounds& bounds, const Bounds& box, const glm::mat4& model);
// The box around `items`, each mesh's cached box carried by its model matrix.
[[nodiscard]] Bounds boundsOfItems(const std::vector<DrawItem>& items);
// Twice the framed box's radius (2 for an empty box), the length the views' lines are fractions of.
[[nodiscard]] float framedDiagonal(const Bounds& framed);
// Visits every vertex of `items` once per offset, what the default framing frames; `items` and
// `offsets` must outlive the visitor.
[[nodiscard]] PointVisitor verticesOf(const std::vector<DrawItem>& items,
                                      std::span<const glm::dvec3> offsets);

}  // namespace igstudio
