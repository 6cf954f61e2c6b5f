#include "core/revolution/revolution.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/load_error.hpp"
#include "core/revolution/revolution_profile.hpp"

namespace igstudio {
namespace {

using Ring = RevolutionBuilder::Ring;

// An upper bound for either style: every point a ring or a disc of sides + 2 vertices.
void checkVertexBudget(const RevolutionProfile& shape, int sides) {
    long long points = 0;
    for (const ProfileShell& shell : shape.shells) {
        points += static_cast<long long>(shell.points.size());
    }
    const long long vertices = points * (static_cast<long long>(sides) + 2);
    if (vertices > kMaxRevolutionVertices) {
        throw LoadError(
            "solid of revolution: " + std::to_string(points) + " profile points times " +
            std::to_string(sides) + " sides would make about " + std::to_string(vertices) +
            " vertices, more than the " + std::to_string(kMaxRevolutionVertices) + " allowed");
    }
}

// Cap and apex vertices by height, so a profile that touches the axis between two parts
// gives them one shared vertex there instead of two at the same place.
class AxisVertices {
  public:
    AxisVertices(RevolutionBuilder& builder, float tolerance)
        : builder_(builder), tolerance_(tolerance) {}

    Ring at(float height) {
        const auto near = vertices_.lower_bound(height - tolerance_);
        if (near != vertices_.end() && near->first <= height + tolerance_) {
            return near->second;
        }
        const Ring ring = builder_.addCapVertex(height);
        vertices_.emplace(height, ring);
        return ring;
    }

  private:
    RevolutionBuilder& builder_;
    float tolerance_;
    std::map<float, Ring> vertices_;
};

// The outward unit normal, as (radial, axial), of a segment run with the solid on its left.
glm::vec2 outwardNormal(const ProfilePoint& from, const ProfilePoint& to) {
    const glm::dvec2 d = glm::dvec2(to.at) - glm::dvec2(from.at);
    return glm::vec2(glm::normalize(glm::dvec2(d.y, -d.x)));
}

// Smooth normals at the off-axis points of a shell: the mean of the adjacent segments'
// normals, leaving out flat caps (their edge is a crease, drawn by the disc's own vertices).
std::vector<glm::vec2> smoothNormals(const ProfileShell& shell) {
    const std::vector<ProfilePoint>& points = shell.points;
    const std::size_t last = points.size() - 1;
    std::vector<glm::vec2> normals(points.size(), glm::vec2(0.0F));
    for (std::size_t i = 1; i < last; ++i) {
        const bool useBefore = !(i == 1 && shell.flatStart);
        const bool useAfter = !(i + 1 == last && shell.flatEnd);
        const glm::vec2 before = outwardNormal(points[i - 1], points[i]);
        const glm::vec2 after = outwardNormal(points[i], points[i + 1]);
        glm::vec2 sum =
            (useBefore ? before : glm::vec2(0.0F)) + (useAfter ? after : glm::vec2(0.0F));
        // A profile folding straight back on itself has opposite normals: keep one.
        const float length = glm::length(sum);
        normals[i] = length > 1e-6F ? sum / length : (useBefore ? before : after);
    }
    // On the axis the mean of the faces around is along the axis, whatever their slope: a
    // pole's normal leaning into one wedge would shade the pole as a cone.
    auto alongAxis = [](const glm::vec2& n) { return glm::vec2(0.0F, n.y < 0.0F ? -1.0F : 1.0F); };
    normals.front() = alongAxis(outwardNormal(points[0], points[1]));
    normals.back() = alongAxis(outwardNormal(points[last - 1], points[last]));
    return normals;
}

void addTexturedShell(RevolutionBuilder& builder, const ProfileShell& shell) {
    const std::vector<ProfilePoint>& points = shell.points;
    const std::size_t last = points.size() - 1;
    const std::vector<glm::vec2> normals = smoothNormals(shell);
    auto surface = [&](std::size_t i) {
        return RevolutionBuilder::Surface{points[i].v, normals[i]};
    };

    Ring previous;
    if (shell.flatStart) {
        const float outward = normals.front().y < 0.0F ? -1.0F : 1.0F;
        const Ring centre = builder.addDiscCentre(points[0].at.y, outward);
        builder.stitch(centre, builder.addDiscRing(points[1].at.x, points[1].at.y, outward));
        previous = builder.addRing(points[1].at.x, points[1].at.y, surface(1));
    } else {
        const Ring apex = builder.addCapVertex(points[0].at.y, surface(0));
        previous = builder.addRing(points[1].at.x, points[1].at.y, surface(1));
        builder.stitch(apex, previous);
    }
    for (std::size_t i = 2; i < last; ++i) {
        const Ring ring = builder.addRing(points[i].at.x, points[i].at.y, surface(i));
        builder.stitch(previous, ring);
        previous = ring;
    }
    if (shell.flatEnd) {
        const float outward = normals.back().y < 0.0F ? -1.0F : 1.0F;
        const float radius = points[last - 1].at.x;
        const float height = points[last - 1].at.y;
        const Ring disc = builder.addDiscRing(radius, height, outward);
        builder.stitch(disc, builder.addDiscCentre(points[last].at.y, outward));
    } else {
        builder.stitch(previous, builder.addCapVertex(points[last].at.y, surface(last)));
    }
}

}  // namespace

std::optional<Axis> parseAxis(std::string_view text) {
    if (text == "x" || text == "X") {
        return Axis::X;
    }
    if (text == "y" || text == "Y") {
        return Axis::Y;
    }
    if (text == "z" || text == "Z") {
        return Axis::Z;
    }
    return std::nullopt;
}

char axisName(Axis axis) {
    switch (axis) {
        case Axis::X:
            return 'X';
        case Axis::Y:
            return 'Y';
        case Axis::Z:
            return 'Z';
    }
    return '?';
}

Mesh revolve(std::span<const glm::vec3> profile, const RevolutionOptions& options) {
    const RevolutionProfile shape = analyseProfile(profile, options.axis);
    checkVertexBudget(shape, options.sides);
    RevolutionBuilder builder(options.axis, options.sides, RevolutionBuilder::Style::Plain,
                              shape.startSide);
    AxisVertices axisVertices(builder, shape.tolerance);
    for (const ProfileShell& shell : shape.shells) {
        const std::vector<ProfilePoint>& points = shell.points;
        Ring previous = axisVertices.at(points.front().at.y);
        for (std::size_t i = 1; i + 1 < points.size(); ++i) {
            const Ring ring = builder.addRing(points[i].at.x, points[i].at.y);
            builder.stitch(previous, ring);
            previous = ring;
        }
        builder.stitch(previous, axisVertices.at(points.back().at.y));
    }
    return std::move(builder).finish();
}

Mesh revolveTextured(std::span<const glm::vec3> profile, const RevolutionOptions& options) {
    const RevolutionProfile shape = analyseProfile(profile, options.axis);
    checkVertexBudget(shape, options.sides);
    RevolutionBuilder builder(options.axis, options.sides, RevolutionBuilder::Style::Textured,
                              shape.startSide);
    for (const ProfileShell& shell : shape.shells) {
        addTexturedShell(builder, shell);
    }
    return std::move(builder).finish();
}

}  // namespace igstudio
