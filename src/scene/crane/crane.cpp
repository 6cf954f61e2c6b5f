#include "scene/crane/crane.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "scene/crane/crane_builder.hpp"
#include "scene/crane/crane_dimensions.hpp"
#include "scene/graph_export.hpp"

namespace igstudio {
namespace {

using namespace crane_dimensions;

std::array<Dof, Crane::kDofCount> makeDofs() {
    return {
        Dof({.name = "slewing",
             .kind = DofKind::rotation,
             .atLimit = DofLimit::wrap,
             .min = 0.0,
             .max = 360.0,
             .initial = 30.0,
             .step = 5.0,
             .speed = 15.0,
             .speedStep = 5.0,
             .maxSpeed = 120.0}),
        Dof({.name = "trolley travel",
             .kind = DofKind::translation,
             .atLimit = DofLimit::pingPong,
             .min = 0.25,
             .max = kJibTip - kTrolleyHalfLength - 0.01,
             .initial = 0.9,
             .step = 0.05,
             .speed = 0.15,
             .speedStep = 0.05,
             .maxSpeed = 1.0}),
        Dof({.name = "hook height",
             .kind = DofKind::translation,
             .atLimit = DofLimit::pingPong,
             .min = kFoundationHeight + 0.03,
             .max = kJibBottom - kTrolleyHeight - kMinCable - kHookTop,
             .initial = 1.0,
             .step = 0.05,
             .speed = 0.2,
             .speedStep = 0.05,
             .maxSpeed = 1.5}),
    };
}

}  // namespace

Crane::Crane(const PrimitiveMeshes& meshes) : root_(buildCraneGraph(meshes)), dofs_(makeDofs()) {}

Dof& Crane::dof(int index) {
    if (index < 0 || index >= kDofCount) {
        throw std::out_of_range("crane DOF index " + std::to_string(index));
    }
    return dofs_[static_cast<std::size_t>(index)];
}

const Dof& Crane::dof(int index) const {
    if (index < 0 || index >= kDofCount) {
        throw std::out_of_range("crane DOF index " + std::to_string(index));
    }
    return dofs_[static_cast<std::size_t>(index)];
}

void Crane::advance(double seconds) {
    for (Dof& dof : dofs_) {
        dof.advance(seconds);
    }
}

void Crane::reset() {
    for (Dof& dof : dofs_) {
        dof.reset();
    }
}

void Crane::appendDrawItems(std::vector<DrawItem>& out, const glm::mat4& parent) const {
    igstudio::appendDrawItems(*root_, dofs_, parent, out);
}

void Crane::appendNodeFrames(std::vector<NodeFrame>& out, const glm::mat4& parent) const {
    igstudio::appendNodeFrames(*root_, dofs_, parent, out);
}

Bounds Crane::envelope() const {
    // Slewing turns about the y axis, so a vertex's height and its distance from that axis do
    // not depend on DOF 1. DOF 2 and DOF 3 move vertices affinely: the height is linear and
    // the distance convex in them, so both are extreme at the ends of their ranges.
    Crane pose = *this;
    pose.dofs_[kSlewing].setValue(0.0);
    float radius = 0.0F;
    Bounds heights;
    const Dof& trolley = dofs_[kTrolleyTravel];
    const Dof& hookHeight = dofs_[kHookHeight];
    for (const double travel : {trolley.min(), trolley.max()}) {
        for (const double hook : {hookHeight.min(), hookHeight.max()}) {
            pose.dofs_[kTrolleyTravel].setValue(travel);
            pose.dofs_[kHookHeight].setValue(hook);
            std::vector<DrawItem> items;
            pose.appendDrawItems(items);
            for (const DrawItem& item : items) {
                for (const glm::vec3& position : item.mesh->positions) {
                    const glm::vec3 world(item.model * glm::vec4(position, 1.0F));
                    radius = std::max(radius, std::hypot(world.x, world.z));
                    heights.extend(world);
                }
            }
        }
    }
    Bounds box;
    if (!heights.empty) {
        box.extend(glm::vec3(-radius, heights.min.y, -radius));
        box.extend(glm::vec3(radius, heights.max.y, radius));
    }
    return box;
}

std::optional<glm::mat4> Crane::worldMatrix(std::string_view nodeName) const {
    return findWorldMatrix(*root_, dofs_, nodeName);
}

std::string Crane::toDot() const {
    return graphToDot(*root_, dofs_, "crane", "Tower crane: the model graph of object 7");
}

}  // namespace igstudio
