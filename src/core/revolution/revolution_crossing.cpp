#include "core/revolution/revolution_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <string>

namespace igstudio {
namespace {

constexpr std::size_t kNoPoint = static_cast<std::size_t>(-1);

// One side of the closed curve: a profile segment, or a cap joining an end to the axis.
struct Segment {
    glm::dvec2 from{0.0};
    glm::dvec2 to{0.0};
    std::size_t fromSource = kNoPoint;  // kNoPoint: the cap's end on the axis
    std::size_t toSource = kNoPoint;
    std::size_t chain = 0;  // position along the curve: neighbours share an end
    [[nodiscard]] double low() const { return std::min(from.y, to.y); }
    [[nodiscard]] double high() const { return std::max(from.y, to.y); }
};

double cross(const glm::dvec2& a, const glm::dvec2& b) {
    return a.x * b.y - a.y * b.x;
}

double orientation(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross(b - a, c - a);
}

double distanceToSegment(const glm::dvec2& p, const Segment& s) {
    const glm::dvec2 d = s.to - s.from;
    const double squared = glm::dot(d, d);
    const double t = squared > 0.0 ? std::clamp(glm::dot(p - s.from, d) / squared, 0.0, 1.0) : 0.0;
    return glm::distance(p, s.from + t * d);
}

bool properlyCross(const Segment& a, const Segment& b) {
    const double d1 = orientation(b.from, b.to, a.from);
    const double d2 = orientation(b.from, b.to, a.to);
    const double d3 = orientation(a.from, a.to, b.from);
    const double d4 = orientation(a.from, a.to, b.to);
    return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
           ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

bool meet(const Segment& a, const Segment& b, double tolerance) {
    return properlyCross(a, b) || distanceToSegment(a.from, b) <= tolerance ||
           distanceToSegment(a.to, b) <= tolerance || distanceToSegment(b.from, a) <= tolerance ||
           distanceToSegment(b.to, a) <= tolerance;
}

// An end the two segments share (within the tolerance), as the other ends seen from it.
struct SharedEnd {
    bool found = false;
    glm::dvec2 at{0.0};
    Segment rest1;  // each segment as running from the shared end
    Segment rest2;
};

SharedEnd sharedEnd(const Segment& a, const Segment& b, double tolerance) {
    for (int i = 0; i < 2; ++i) {
        const glm::dvec2& p = i == 0 ? a.from : a.to;
        const glm::dvec2& otherA = i == 0 ? a.to : a.from;
        for (int j = 0; j < 2; ++j) {
            const glm::dvec2& q = j == 0 ? b.from : b.to;
            const glm::dvec2& otherB = j == 0 ? b.to : b.from;
            if (glm::distance(p, q) <= tolerance) {
                SharedEnd shared;
                shared.found = true;
                shared.at = p;
                shared.rest1.from = p;
                shared.rest1.to = otherA;
                shared.rest2.from = p;
                shared.rest2.to = otherB;
                return shared;
            }
        }
    }
    return {};
}

// Two segments from one end that run along each other for more than the tolerance.
bool runAlong(const SharedEnd& shared, double tolerance) {
    const glm::dvec2 a = shared.rest1.to - shared.at;
    const glm::dvec2 b = shared.rest2.to - shared.at;
    return glm::dot(a, b) > 0.0 && (distanceToSegment(shared.rest1.to, shared.rest2) <= tolerance ||
                                    distanceToSegment(shared.rest2.to, shared.rest1) <= tolerance);
}

std::string segmentName(std::span<const glm::vec3> profile, const Segment& s) {
    if (s.fromSource == kNoPoint) {
        return "the cap from the axis to " + profilePointName(profile, s.toSource);
    }
    if (s.toSource == kNoPoint) {
        return "the cap from " + profilePointName(profile, s.fromSource) + " to the axis";
    }
    return "the segment from " + profilePointName(profile, s.fromSource) + " to " +
           profilePointName(profile, s.toSource);
}

std::vector<Segment> closedCurve(const std::vector<ProfilePoint>& points) {
    std::vector<Segment> segments;
    auto add = [&](glm::dvec2 from, glm::dvec2 to, std::size_t fromSource, std::size_t toSource) {
        segments.push_back({from, to, fromSource, toSource, segments.size()});
    };
    const ProfilePoint& first = points.front();
    const ProfilePoint& last = points.back();
    if (!first.onAxis) {
        add({0.0, first.at.y}, glm::dvec2(first.at), kNoPoint, first.source);
    }
    for (std::size_t i = 1; i < points.size(); ++i) {
        add(glm::dvec2(points[i - 1].at), glm::dvec2(points[i].at), points[i - 1].source,
            points[i].source);
    }
    if (!last.onAxis) {
        add(glm::dvec2(last.at), {0.0, last.at.y}, last.source, kNoPoint);
    }
    return segments;
}

void check(std::span<const glm::vec3> profile, const Segment& a, const Segment& b,
           double tolerance) {
    if (!meet(a, b, tolerance)) {
        return;
    }
    const SharedEnd shared = sharedEnd(a, b, tolerance);
    const bool neighbours = a.chain + 1 == b.chain || b.chain + 1 == a.chain;
    if (shared.found && !runAlong(shared, tolerance) && (neighbours || shared.at.x == 0.0)) {
        return;  // only the common corner, or an end both have on the axis
    }
    if (neighbours && shared.found) {
        const std::size_t corner = a.chain < b.chain ? a.toSource : b.toSource;
        failProfile("the profile folds back on itself at " + profilePointName(profile, corner) +
                    ": the segments before and after it overlap, which would make walls of no "
                    "thickness");
    }
    failProfile("the profile crosses itself: " + segmentName(profile, a) + " and " +
                segmentName(profile, b) +
                " meet, so the solid would pass through itself; a profile and its end caps must "
                "enclose one region without crossing");
}

}  // namespace

void rejectSelfCrossing(std::span<const glm::vec3> profile, const std::vector<ProfilePoint>& points,
                        double tolerance) {
    std::vector<Segment> segments = closedCurve(points);
    std::sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) {
        return a.low() < b.low() || (a.low() == b.low() && a.chain < b.chain);
    });
    for (std::size_t i = 0; i < segments.size(); ++i) {
        for (std::size_t j = i + 1; j < segments.size(); ++j) {
            if (segments[j].low() > segments[i].high() + tolerance) {
                break;
            }
            check(profile, segments[i], segments[j], tolerance);
        }
    }
}

}  // namespace igstudio
