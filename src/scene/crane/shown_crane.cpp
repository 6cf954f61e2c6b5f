#include "scene/crane/shown_crane.hpp"

#include <cmath>
#include <numbers>

#include "scene/dof_colours.hpp"
#include "scene/primitive_meshes.hpp"

namespace igstudio {

namespace {

// The crane's envelope is much wider than any one pose, so it is framed to reach nearly to the
// border (it cannot be cut while it moves) and then moved back only as far as keeps the pose
// itself within the usual fill.
constexpr double kEnvelopeFill = 0.94;
constexpr double kEnvelopeReach = 0.98;
constexpr double kPoseFill = 0.86;
// Its members are thin (its lattice's chords are 0.028 wide, its framed box's diagonal about 5:
// the whole slewing envelope); a quarter of the usual length keeps its normals readable.
constexpr float kCraneNormalLengthFraction = 0.01F;

// The envelope of poses is a cylinder about the tower (slewing turns the jib all the way round)
// that `box` holds: polygons around its top and bottom circles that contain them. The framing is
// as tight as the cylinder and does not change as the crane moves.
std::vector<glm::vec3> envelopePoints(const Bounds& box) {
    constexpr int kSides = 64;
    const double radius =
        0.5 * static_cast<double>(box.max.x - box.min.x) / std::cos(std::numbers::pi / kSides);
    const glm::dvec3 axis = glm::dvec3(box.min) * 0.5 + glm::dvec3(box.max) * 0.5;
    std::vector<glm::vec3> points;
    for (int side = 0; side < kSides; ++side) {
        const double angle = 2.0 * std::numbers::pi * side / kSides;
        const auto x = static_cast<float>(axis.x + radius * std::cos(angle));
        const auto z = static_cast<float>(axis.z + radius * std::sin(angle));
        points.emplace_back(x, box.min.y, z);
        points.emplace_back(x, box.max.y, z);
    }
    return points;
}

}  // namespace

ShownCrane::ShownCrane() : crane_(makePrimitiveMeshes()), envelope_(crane_.envelope()) {}

std::vector<DrawItem> ShownCrane::items(const Showing& showing) const {
    std::vector<DrawItem> items;
    crane_.appendDrawItems(items);
    for (DrawItem& part : items) {
        part.litInOwnColour = true;
        part.model = showing.turn * part.model;
    }
    return items;
}

Bounds ShownCrane::framingBounds(const Showing& showing) const {
    if (envelope_.empty) {
        return envelope_;
    }
    // The turn is a signed permutation of the axes, so the turned box's corners bound it exactly.
    Bounds bounds;
    extendByCorners(bounds, envelope_, showing.turn);
    return bounds;
}

std::optional<Framed> ShownCrane::frame(const Showing& showing,
                                        const FramingRequest& request) const {
    // The envelope's cylinder stands along the crane's own tower; it is turned with the crane.
    const std::vector<glm::vec3> corners = envelopePoints(envelope_);
    const glm::dmat4 turn(showing.turn);
    const PointVisitor envelope = [&](const std::function<void(const PointBatch&)>& visit) {
        for (const glm::dvec3& offset : request.offsets) {
            visit(PointBatch{corners, turn, offset});
        }
    };
    std::optional<Framed> framed = frameFor(envelope, request.centre, request.axes, request.aspect,
                                            FramingGoal{kEnvelopeFill, kEnvelopeReach});
    if (framed) {
        const std::vector<DrawItem> parts = items(showing);
        const PointVisitor pose = verticesOf(parts, request.offsets);
        for (int step = 0; step < 8; ++step) {
            const double fill = framedFill(pose, *framed, request.axes, request.aspect);
            if (!(fill > kPoseFill)) {
                break;
            }
            framed->distance *= fill / kPoseFill;
        }
    }
    return framed;
}

void ShownCrane::appendNodeAxes(const Showing& showing, const glm::mat4& place,
                                std::vector<NodeAxes>& out) const {
    std::vector<NodeFrame> frames;
    crane_.appendNodeFrames(frames, place * showing.turn);
    for (const NodeFrame& frame : frames) {
        out.push_back(NodeAxes{frame.world, frame.dof
                                                ? std::optional<glm::vec3>(dofColour(*frame.dof))
                                                : std::nullopt});
    }
}

float ShownCrane::normalLength(const Showing& showing) const {
    return kCraneNormalLengthFraction * framedDiagonal(framingBounds(showing));
}

}  // namespace igstudio
