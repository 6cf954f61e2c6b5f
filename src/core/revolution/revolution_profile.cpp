#include "core/revolution/revolution_profile.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

#include "core/load_error.hpp"
#include "core/revolution/revolution_crossing.hpp"

namespace igstudio {

void failProfile(const std::string& message) {
    throw LoadError("solid of revolution: " + message);
}

std::string profilePointName(std::span<const glm::vec3> profile, std::size_t index) {
    const glm::vec3& p = profile[index];
    std::ostringstream text;
    text << "point " << index << " (" << p.x << ", " << p.y << ", " << p.z << ')';
    return text.str();
}

namespace {

// Relative to the profile's size; well above float rounding of coordinates near 1, well below
// any feature a modelled profile has.
constexpr double kRelativeTolerance = 1e-5;

// How far a point may turn about the axis away from the profile's plane: enough for a slip of
// the pen (peon.ply's first point is 7 degrees off), far less than a profile drawn in a plane
// that does not contain the axis.
constexpr double kMaxAngleOffPlane = 15.0;

int axisIndex(Axis axis) {
    switch (axis) {
        case Axis::X:
            return 0;
        case Axis::Y:
            return 1;
        case Axis::Z:
            return 2;
    }
    return 1;
}

// The coordinate whose sign says which side of the axis a point is on (see revolution.hpp).
int referenceIndex(Axis axis) {
    return axis == Axis::X ? 1 : 0;
}

// The volume a segment sweeps about the axis, divided by 2 pi: by Green's theorem the
// integral of r^2 / 2 dh along it. The mesh's true volume is this sum times the same constant
// for every ring (the area of a regular polygon of unit radius), so its sign is the mesh's.
double sweptVolume(const ProfilePoint& a, const ProfilePoint& b) {
    const double r0 = a.at.x;
    const double r1 = b.at.x;
    return (static_cast<double>(b.at.y) - a.at.y) * (r0 * r0 + r0 * r1 + r1 * r1) / 6.0;
}

std::vector<ProfilePoint> toHalfPlane(std::span<const glm::vec3> profile, Axis axis,
                                      double& tolerance) {
    const int along = axisIndex(axis);
    std::vector<ProfilePoint> points;
    points.reserve(profile.size());
    double maxRadius = 0.0;
    double minHeight = INFINITY;
    double maxHeight = -INFINITY;
    for (std::size_t i = 0; i < profile.size(); ++i) {
        const glm::vec3& p = profile[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            failProfile(profilePointName(profile, i) +
                        " has a coordinate that is not a finite number");
        }
        double squared = 0.0;
        for (int c = 0; c < 3; ++c) {
            if (c != along) {
                squared += static_cast<double>(p[c]) * p[c];
            }
        }
        const double radius = std::sqrt(squared);
        const double height = p[along];
        // Two coordinates near the float limit give a distance to the axis beyond it.
        if (radius > std::numeric_limits<float>::max()) {
            failProfile(profilePointName(profile, i) + " is too far from the axis");
        }
        maxRadius = std::max(maxRadius, radius);
        minHeight = std::min(minHeight, height);
        maxHeight = std::max(maxHeight, height);
        points.push_back(
            {{static_cast<float>(radius), static_cast<float>(height)}, false, i, 0.0F});
    }
    const double size = points.empty() ? 0.0 : std::max(maxRadius, maxHeight - minHeight);
    tolerance = kRelativeTolerance * size;
    for (ProfilePoint& point : points) {
        if (point.at.x <= tolerance) {
            point.at.x = 0.0F;
            point.onAxis = true;
        }
    }
    return points;
}

std::vector<ProfilePoint> withoutConsecutiveDuplicates(const std::vector<ProfilePoint>& points,
                                                       double tolerance) {
    std::vector<ProfilePoint> kept;
    for (const ProfilePoint& point : points) {
        if (kept.empty() || profileDistance(kept.back().at, point.at) > tolerance) {
            kept.push_back(point);
        }
    }
    return kept;
}

// The plane through the axis that the profile is drawn in, found as the principal direction of
// the off-axis points' directions from the axis (each point weighs the same, whatever its
// radius). Every point must lie within kMaxAngleOffPlane of that plane and all on one side of
// the axis in it; returns the side of the reference coordinate the profile's half of the plane
// is on, so that rings can start at the profile's own points when it is drawn there.
float sideOfAxis(std::span<const glm::vec3> profile, const std::vector<ProfilePoint>& points,
                 Axis axis, double tolerance) {
    const int along = axisIndex(axis);
    const int first = referenceIndex(axis);
    const int second = 3 - along - first;
    std::vector<glm::dvec2> offsets(points.size(), glm::dvec2(0.0));
    double xx = 0.0;
    double xy = 0.0;
    double yy = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (points[i].onAxis) {
            continue;
        }
        const glm::vec3& p = profile[points[i].source];
        offsets[i] = {p[first], p[second]};
        const glm::dvec2 unit = offsets[i] / static_cast<double>(points[i].at.x);
        xx += unit.x * unit.x;
        xy += unit.x * unit.y;
        yy += unit.y * unit.y;
    }
    const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
    glm::dvec2 direction{std::cos(angle), std::sin(angle)};
    const char* plane = axis == Axis::Z ? "XZ" : "XY";
    const std::size_t* positive = nullptr;
    const std::size_t* negative = nullptr;
    for (const ProfilePoint& point : points) {
        if (point.onAxis) {
            continue;
        }
        const glm::dvec2 offset = offsets[static_cast<std::size_t>(&point - points.data())];
        const double inPlane = glm::dot(offset, direction);
        const double offPlane = offset.x * direction.y - offset.y * direction.x;
        const double degrees =
            std::atan2(std::abs(offPlane), std::abs(inPlane)) * 180.0 / std::numbers::pi;
        if (std::abs(offPlane) > tolerance && degrees > kMaxAngleOffPlane) {
            failProfile(std::string("the profile does not lie in a plane containing the ") +
                        axisName(axis) + " axis: " + profilePointName(profile, point.source) +
                        " is " + std::to_string(static_cast<int>(std::lround(degrees))) +
                        " degrees off the plane through the axis nearest to its points (at most " +
                        std::to_string(static_cast<int>(kMaxAngleOffPlane)) +
                        " allowed), so revolving it would not turn the outline it draws into a "
                        "solid. Draw it "
                        "in a plane containing the axis, such as " +
                        plane + " for the " + axisName(axis) + " axis");
        }
        const std::size_t*& side = inPlane > 0.0 ? positive : negative;
        if (side == nullptr) {
            side = &point.source;
        }
    }
    if (positive != nullptr && negative != nullptr) {
        failProfile(std::string("the profile has points on both sides of the ") + axisName(axis) +
                    " axis in its plane (" + profilePointName(profile, *positive) + " and " +
                    profilePointName(profile, *negative) +
                    "); a profile must lie on one side of its axis");
    }
    if (negative != nullptr) {
        direction = -direction;
    }
    return direction.x < 0.0 ? -1.0F : 1.0F;
}

// Two points closer than the tolerance would become the same ring or cap vertex twice.
void rejectRevisits(std::span<const glm::vec3> profile, const std::vector<ProfilePoint>& points,
                    double tolerance) {
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return points[a].at.y < points[b].at.y; });
    for (std::size_t i = 0; i < order.size(); ++i) {
        const ProfilePoint& a = points[order[i]];
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const ProfilePoint& b = points[order[j]];
            if (b.at.y - a.at.y > tolerance) {
                break;
            }
            if (!a.onAxis && profileDistance(a.at, b.at) <= tolerance) {
                const auto [first, second] = std::minmax(a.source, b.source);
                failProfile("the profile passes through the same place twice (" +
                            profilePointName(profile, first) + " and " +
                            profilePointName(profile, second) +
                            "), which would make the solid pass through itself");
            }
        }
    }
}

// v by arc length along the profile, 0 at its lowest end and 1 at its highest, so images stand
// upright (v = 1 is the image's top row once the renderer has flipped the rows).
void assignTextureV(std::vector<ProfilePoint>& points) {
    std::vector<double> length(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) {
        length[i] = length[i - 1] + profileDistance(points[i - 1].at, points[i].at);
    }
    const double total = length.back();
    const bool risesAlong = points.back().at.y >= points.front().at.y;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double along = length[i] / total;
        points[i].v = static_cast<float>(risesAlong ? along : 1.0 - along);
    }
}

ProfilePoint projectionOnAxis(const ProfilePoint& point) {
    ProfilePoint projection = point;
    projection.at.x = 0.0F;
    projection.onAxis = true;
    return projection;
}

// Runs of points off the axis, each closed by the axis points around it or, at a profile end,
// by the end point's projection (the cap centre).
std::vector<ProfileShell> cutIntoShells(const std::vector<ProfilePoint>& points) {
    std::vector<ProfileShell> shells;
    std::size_t i = 0;
    while (i < points.size()) {
        if (points[i].onAxis) {
            ++i;
            continue;
        }
        const std::size_t begin = i;
        while (i < points.size() && !points[i].onAxis) {
            ++i;
        }
        ProfileShell shell;
        shell.flatStart = begin == 0;
        shell.flatEnd = i == points.size();
        shell.points.push_back(shell.flatStart ? projectionOnAxis(points[begin])
                                               : points[begin - 1]);
        shell.points.insert(shell.points.end(), points.begin() + static_cast<long>(begin),
                            points.begin() + static_cast<long>(i));
        shell.points.push_back(shell.flatEnd ? projectionOnAxis(points[i - 1]) : points[i]);
        shells.push_back(std::move(shell));
    }
    return shells;
}

// A part's swept volume over 2 pi, signed by the way it runs; refuses flat parts and parts whose
// caps would overlap.
double checkedPartVolume(std::span<const glm::vec3> profile, const ProfileShell& shell,
                         double tolerance) {
    const std::vector<ProfilePoint>& points = shell.points;
    double volume = 0.0;
    double perimeter = std::abs(static_cast<double>(points.back().at.y) - points.front().at.y);
    double maxRadius = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        volume += sweptVolume(points[i - 1], points[i]);
        perimeter += profileDistance(points[i - 1].at, points[i].at);
        maxRadius = std::max(maxRadius, static_cast<double>(points[i].at.x));
    }
    auto part = [&] {
        return "the part of the profile from " +
               profilePointName(profile, shell.points.front().source) + " to " +
               profilePointName(profile, shell.points.back().source);
    };
    // Its area is at most half its perimeter times its thickness, and every bit of area lies
    // within maxRadius of the axis: a part nowhere thicker than the tolerance is flat.
    if (std::abs(volume) <= 0.5 * tolerance * perimeter * maxRadius) {
        failProfile(part() + " encloses no volume: revolving it gives a flat surface, not a solid");
    }
    if (std::abs(shell.points.front().at.y - shell.points.back().at.y) <= tolerance) {
        failProfile(part() +
                    " starts and ends at the same point of the axis, so its caps would overlap");
    }
    return volume;
}

// The curve of all parts, closed along the axis, bounds one region once the profile is known
// not to cross itself: the sign of its swept volume says which way the whole curve runs round
// it. Every part is turned the same way, so a part inside another is a cavity, not a second
// solid.
void orientOutward(std::vector<ProfileShell>& shells, double volume) {
    if (volume >= 0.0) {
        return;
    }
    for (ProfileShell& shell : shells) {
        std::reverse(shell.points.begin(), shell.points.end());
        std::swap(shell.flatStart, shell.flatEnd);
    }
}

}  // namespace

double profileDistance(const glm::vec2& a, const glm::vec2& b) {
    return glm::distance(glm::dvec2(a), glm::dvec2(b));
}

RevolutionProfile analyseProfile(std::span<const glm::vec3> profile, Axis axis) {
    double tolerance = 0.0;
    const std::vector<ProfilePoint> all = toHalfPlane(profile, axis, tolerance);
    std::vector<ProfilePoint> points = withoutConsecutiveDuplicates(all, tolerance);
    if (points.size() < 2) {
        failProfile("a profile needs at least 2 distinct points; this one has " +
                    std::to_string(points.size()) + " (of " + std::to_string(profile.size()) +
                    " given)");
    }
    if (std::all_of(points.begin(), points.end(),
                    [](const ProfilePoint& point) { return point.onAxis; })) {
        failProfile(std::string("every point of the profile lies on the ") + axisName(axis) +
                    " axis, so revolving it gives no surface");
    }
    RevolutionProfile result;
    result.tolerance = static_cast<float>(tolerance);
    // Every point, duplicates too: points at the same radius and height but at another angle
    // about the axis (the cube's corners about Z) are off the plane, not repeats.
    result.startSide = sideOfAxis(profile, all, axis, tolerance);
    rejectRevisits(profile, points, tolerance);
    assignTextureV(points);
    result.shells = cutIntoShells(points);
    double volume = 0.0;
    for (const ProfileShell& shell : result.shells) {
        volume += checkedPartVolume(profile, shell, tolerance);
    }
    rejectSelfCrossing(profile, points, tolerance);
    orientOutward(result.shells, volume);
    return result;
}

}  // namespace igstudio
