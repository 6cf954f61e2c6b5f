#include "scene/shown_array.hpp"

#include <algorithm>
#include <glm/ext/matrix_transform.hpp>

namespace igstudio {

namespace {

// Array neighbours are this many bounding radii apart: 2 would let their bounding spheres touch,
// and an oblique view foreshortens the gap, so 3 keeps them apart on screen.
constexpr float kArraySpacing = 3.0F;

}  // namespace

ShownArray::ShownArray(const ShownObject& object, int rows)
    : object_(object), rows_(std::max(rows, 1)) {}

std::uint32_t ShownArray::copies() const {
    return static_cast<std::uint32_t>(rows_ * rows_);
}

float ShownArray::step(const Showing& showing) const {
    const float radius = object_.framingBounds(showing).radius();
    return kArraySpacing * (radius > 0.0F ? radius : 1.0F);
}

glm::vec3 ShownArray::offset(std::uint32_t copy, float step) const {
    const auto row = static_cast<int>(copy) / rows_;
    const auto column = static_cast<int>(copy) % rows_;
    const float half = 0.5F * step * static_cast<float>(rows_ - 1);
    return {static_cast<float>(column) * step - half, half - static_cast<float>(row) * step, 0.0F};
}

std::vector<DrawItem> ShownArray::items(const Showing& showing) const {
    const std::vector<DrawItem> parts = object_.items(showing);
    const float distance = step(showing);
    std::vector<DrawItem> items;
    for (std::uint32_t copy = 0; copy < copies(); ++copy) {
        const glm::mat4 place = glm::translate(glm::mat4(1.0F), offset(copy, distance));
        std::uint32_t firstTriangle = 0;
        for (DrawItem item : parts) {
            if (!item.mesh) {
                continue;
            }
            item.model = place * item.model;
            item.pickObject = copy;
            item.firstTriangle = firstTriangle;
            firstTriangle += static_cast<std::uint32_t>(item.mesh->triangleCount());
            items.push_back(std::move(item));
        }
    }
    return items;
}

Bounds ShownArray::framingBounds(const Showing& showing) const {
    Bounds bounds = object_.framingBounds(showing);
    if (rows_ > 1 && !bounds.empty) {
        const float span = step(showing) * static_cast<float>(rows_ - 1);
        bounds.min -= glm::vec3(span * 0.5F, span * 0.5F, 0.0F);
        bounds.max += glm::vec3(span * 0.5F, span * 0.5F, 0.0F);
    }
    return bounds;
}

std::optional<Framed> ShownArray::frame(const Showing& showing,
                                        const FramingRequest& request) const {
    if (rows_ == 1 || object_.framingBounds(showing).empty) {
        return object_.frame(showing, request);
    }
    // The copies at the array's corners: the outline of n x n translated copies is the outline of
    // those four, so their points frame the whole array.
    const float distance = step(showing);
    const int last = rows_ - 1;
    std::vector<glm::dvec3> offsets;
    for (const glm::dvec3& at : request.offsets) {
        for (const int copy : {0, last, last * rows_, last * rows_ + last}) {
            offsets.push_back(at + glm::dvec3(offset(static_cast<std::uint32_t>(copy), distance)));
        }
    }
    FramingRequest corners = request;
    corners.offsets = offsets;
    return object_.frame(showing, corners);
}

void ShownArray::appendNodeAxes(const Showing& showing, const glm::mat4& place,
                                std::vector<NodeAxes>& out) const {
    const float distance = step(showing);
    for (std::uint32_t copy = 0; copy < copies(); ++copy) {
        object_.appendNodeAxes(showing, glm::translate(place, offset(copy, distance)), out);
    }
}

float ShownArray::normalLength(const Showing& showing) const {
    return object_.normalLength(showing);
}

float ShownArray::nodeAxesLength(const Showing& showing) const {
    return object_.nodeAxesLength(showing);
}

std::optional<glm::vec3> ShownArray::pickedCentre(const Showing& showing,
                                                  std::uint32_t copy) const {
    if (rows_ == 1) {
        return object_.pickedCentre(showing, copy);
    }
    const Bounds bounds = object_.framingBounds(showing);
    const glm::vec3 centre = bounds.empty ? glm::vec3(0.0F) : bounds.center();
    return centre + offset(copy, step(showing));
}

}  // namespace igstudio
