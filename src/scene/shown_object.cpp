#include "scene/shown_object.hpp"

#include <algorithm>
#include <functional>

#include "core/mesh_cache.hpp"

namespace igstudio {

namespace {

// The normals and the frames' axes, as fractions of the diagonal of the box the camera frames.
constexpr float kNormalLengthFraction = 0.04F;
constexpr float kNodeAxesLengthFraction = 0.05F;

}  // namespace

void extendByCorners(Bounds& bounds, const Bounds& box, const glm::mat4& model) {
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) != 0 ? box.max.x : box.min.x,
                          (corner & 2) != 0 ? box.max.y : box.min.y,
                          (corner & 4) != 0 ? box.max.z : box.min.z);
        bounds.extend(glm::vec3(model * glm::vec4(p, 1.0F)));
    }
}

Bounds boundsOfItems(const std::vector<DrawItem>& items) {
    Bounds bounds;
    for (const DrawItem& item : items) {
        if (!item.mesh) {
            continue;
        }
        // From the mesh's cache: a frame asks for these bounds once per copy of an array.
        const Bounds local = item.mesh->derived().bounds(*item.mesh);
        if (local.empty) {
            continue;
        }
        extendByCorners(bounds, local, item.model);
    }
    return bounds;
}

float framedDiagonal(const Bounds& framed) {
    return framed.empty ? 2.0F : 2.0F * std::max(framed.radius(), 1e-6F);
}

PointVisitor verticesOf(const std::vector<DrawItem>& items, std::span<const glm::dvec3> offsets) {
    return [&items, offsets](const std::function<void(const PointBatch&)>& visit) {
        for (const glm::dvec3& offset : offsets) {
            for (const DrawItem& item : items) {
                if (item.mesh) {
                    visit(PointBatch{item.mesh->positions, glm::dmat4(item.model), offset});
                }
            }
        }
    };
}

Bounds ShownObject::framingBounds(const Showing& showing) const {
    return boundsOfItems(items(showing));
}

std::optional<Framed> ShownObject::frame(const Showing& showing,
                                         const FramingRequest& request) const {
    const std::vector<DrawItem> parts = items(showing);
    return frameFor(verticesOf(parts, request.offsets), request.centre, request.axes,
                    request.aspect);
}

void ShownObject::appendNodeAxes(const Showing& showing, const glm::mat4& place,
                                 std::vector<NodeAxes>& out) const {
    out.push_back(NodeAxes{place * showing.turn, std::nullopt});
}

float ShownObject::normalLength(const Showing& showing) const {
    return kNormalLengthFraction * framedDiagonal(framingBounds(showing));
}

float ShownObject::nodeAxesLength(const Showing& showing) const {
    return kNodeAxesLengthFraction * framedDiagonal(framingBounds(showing));
}

std::optional<glm::vec3> ShownObject::pickedCentre(const Showing& /*showing*/,
                                                   std::uint32_t /*copy*/) const {
    return std::nullopt;
}

}  // namespace igstudio
