#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <string>
#include <utility>

#include "core/load_error.hpp"
#include "core/revolution/revolution.hpp"

namespace igstudio {
namespace {

glm::vec3 unitAxis(Axis axis) {
    switch (axis) {
        case Axis::X:
            return {1.0F, 0.0F, 0.0F};
        case Axis::Y:
            return {0.0F, 1.0F, 0.0F};
        case Axis::Z:
            return {0.0F, 0.0F, 1.0F};
    }
    return {0.0F, 1.0F, 0.0F};
}

// The reference coordinate's direction: the profile's half-plane (see revolution.hpp).
glm::vec3 referenceDirection(Axis axis) {
    return axis == Axis::X ? glm::vec3(0.0F, 1.0F, 0.0F) : glm::vec3(1.0F, 0.0F, 0.0F);
}

unsigned checkedSides(int sides) {
    if (sides < kMinRevolutionSides || sides > kMaxRevolutionSides) {
        throw LoadError("solid of revolution: the number of sides must be between " +
                        std::to_string(kMinRevolutionSides) + " and " +
                        std::to_string(kMaxRevolutionSides) + ", not " + std::to_string(sides));
    }
    return static_cast<unsigned>(sides);
}

}  // namespace

RevolutionBuilder::RevolutionBuilder(Axis axis, int sides, Style style, float startSide)
    : axis_(unitAxis(axis)),
      first_(referenceDirection(axis) * (startSide < 0.0F ? -1.0F : 1.0F)),
      second_(glm::cross(axis_, first_)),
      sides_(checkedSides(sides)),
      style_(style) {}

glm::vec3 RevolutionBuilder::direction(unsigned step) const {
    // Step `sides_` is step 0 again: the seam column's copies get bit-identical positions.
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(step % sides_) / sides_;
    return static_cast<float>(std::cos(angle)) * first_ +
           static_cast<float>(std::sin(angle)) * second_;
}

glm::vec3 RevolutionBuilder::toSpace(glm::vec2 radialAxial, unsigned step) const {
    return radialAxial.x * direction(step) + radialAxial.y * axis_;
}

void RevolutionBuilder::addVertex(const glm::vec3& position, const glm::vec3& normal,
                                  const glm::vec2& texcoord) {
    mesh_.positions.push_back(position);
    if (style_ == Style::Textured) {
        mesh_.normals.push_back(normal);
        mesh_.texcoords.push_back(texcoord);
    }
}

RevolutionBuilder::Ring RevolutionBuilder::addCapVertex(float height, const Surface& surface) {
    const Ring ring{static_cast<unsigned>(mesh_.positions.size()),
                    style_ == Style::Textured ? sides_ : 1U, true};
    const glm::vec3 position = height * axis_;
    if (style_ == Style::Plain) {
        addVertex(position, {}, {});
        return ring;
    }
    // One vertex per wedge, with the normal and u of the wedge's middle, so that a pole is not
    // a single vertex pulled towards one side of the texture.
    const double step = 2.0 * std::numbers::pi / sides_;
    for (unsigned j = 0; j < sides_; ++j) {
        const double angle = (j + 0.5) * step;
        const glm::vec3 radial = static_cast<float>(std::cos(angle)) * first_ +
                                 static_cast<float>(std::sin(angle)) * second_;
        addVertex(position, surface.normal.x * radial + surface.normal.y * axis_,
                  {(static_cast<float>(j) + 0.5F) / static_cast<float>(sides_), surface.v});
    }
    return ring;
}

RevolutionBuilder::Ring RevolutionBuilder::addRing(float radius, float height,
                                                   const Surface& surface) {
    const unsigned count = style_ == Style::Textured ? sides_ + 1 : sides_;
    const Ring ring{static_cast<unsigned>(mesh_.positions.size()), count, false};
    for (unsigned j = 0; j < count; ++j) {
        addVertex(radius * direction(j) + height * axis_, toSpace(surface.normal, j),
                  {static_cast<float>(j) / static_cast<float>(sides_), surface.v});
    }
    return ring;
}

RevolutionBuilder::Ring RevolutionBuilder::addDiscCentre(float height, float outward) {
    if (style_ == Style::Plain) {
        return addCapVertex(height);
    }
    const Ring ring{static_cast<unsigned>(mesh_.positions.size()), 1U, true};
    addVertex(height * axis_, outward * axis_, {0.5F, 0.5F});
    return ring;
}

RevolutionBuilder::Ring RevolutionBuilder::addDiscRing(float radius, float height, float outward) {
    if (style_ == Style::Plain) {
        return addRing(radius, height);
    }
    const Ring ring{static_cast<unsigned>(mesh_.positions.size()), sides_ + 1, false};
    for (unsigned j = 0; j <= sides_; ++j) {
        const glm::vec3 radial = direction(j);
        // Seen from outside the disc, first_ points right and outward * second_ up; v grows
        // upwards because v = 1 is the image's top row (rows are flipped on upload).
        const glm::vec2 texcoord{0.5F + 0.5F * glm::dot(radial, first_),
                                 0.5F + 0.5F * outward * glm::dot(radial, second_)};
        addVertex(radius * radial + height * axis_, outward * axis_, texcoord);
    }
    return ring;
}

void RevolutionBuilder::stitch(const Ring& from, const Ring& to) {
    if (from.onAxis && to.onAxis) {
        return;
    }
    auto at = [](const Ring& ring, unsigned j) { return ring.first + j % ring.count; };
    for (unsigned j = 0; j < sides_; ++j) {
        const unsigned a0 = at(from, j);
        const unsigned a1 = at(from, j + 1);
        const unsigned b0 = at(to, j);
        const unsigned b1 = at(to, j + 1);
        if (from.onAxis) {
            mesh_.triangles.emplace_back(a0, b1, b0);
        } else if (to.onAxis) {
            mesh_.triangles.emplace_back(a0, a1, b0);
        } else {
            mesh_.triangles.emplace_back(a0, a1, b1);
            mesh_.triangles.emplace_back(a0, b1, b0);
        }
    }
}

Mesh RevolutionBuilder::finish() && {
    return std::move(mesh_);
}

}  // namespace igstudio
