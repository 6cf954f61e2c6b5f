#include "core/polygon_triangulation.hpp"

#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <thread>

namespace igstudio {
namespace {

constexpr std::uint64_t kPolygonsPerThread = std::uint64_t{1} << 19;

// Newell's normal: twice the vector area, for any polygon, planar or not.
glm::dvec3 newellNormal(std::span<const glm::vec3> corners) {
    glm::dvec3 normal(0.0);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 a = corners[i];
        const glm::dvec3 b = corners[(i + 1) % corners.size()];
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                             (a.x - b.x) * (a.y + b.y));
    }
    return normal;
}

// The corners in the polygon's plane, counter-clockwise seen from its normal's side.
std::vector<glm::dvec2> inPlane(std::span<const glm::vec3> corners, const glm::dvec3& normal) {
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, n));
    const glm::dvec3 v = glm::cross(n, u);
    std::vector<glm::dvec2> points;
    points.reserve(corners.size());
    for (const glm::vec3& c : corners) {
        const glm::dvec3 p = c;
        points.emplace_back(glm::dot(p, u), glm::dot(p, v));
    }
    return points;
}

double cross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool insideTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b,
                    const glm::dvec2& c) {
    return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

// Whether the direction from `at` towards `towards` lies strictly inside the angle a
// counter-clockwise triangle has at its corner `at`, between its sides to `next` and `previous`.
bool intoCorner(const glm::dvec2& at, const glm::dvec2& next, const glm::dvec2& previous,
                const glm::dvec2& towards) {
    return cross(at, next, towards) > 0.0 && cross(at, towards, previous) > 0.0;
}

// Whether a polygon corner `p`, with neighbours `before` and `after`, keeps the candidate ear
// (a, b, c) from being cut off. A corner inside or on the ear does; but a polygon with a hole
// written with a bridge (outer loop, across to the hole, round it the other way, back: as
// LightWave writes them) passes twice through each end of the bridge, and the second pass of a
// corner of the ear blocks it only when one of its edges runs into the ear.
bool blocksEar(const glm::dvec2& p, const glm::dvec2& before, const glm::dvec2& after,
               const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const glm::dvec2* corners[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        if (p == *corners[k]) {
            const glm::dvec2& next = *corners[(k + 1) % 3];
            const glm::dvec2& previous = *corners[(k + 2) % 3];
            return intoCorner(p, next, previous, before) || intoCorner(p, next, previous, after);
        }
    }
    return insideTriangle(p, a, b, c);
}

bool segmentsCross(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                   const glm::dvec2& d) {
    const double d1 = cross(c, d, a);
    const double d2 = cross(c, d, b);
    const double d3 = cross(a, b, c);
    const double d4 = cross(a, b, d);
    return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
           ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

bool simple(const std::vector<glm::dvec2>& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) {
                continue;  // neighbours through the closing edge
            }
            if (segmentsCross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) {
                return false;
            }
        }
    }
    return true;
}

// Every turn the same way round the normal: the fan from any corner is inside the polygon.
bool convex(std::span<const glm::vec3> corners, const glm::dvec3& normal) {
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 a = corners[i];
        const glm::dvec3 b = corners[(i + 1) % n];
        const glm::dvec3 c = corners[(i + 2) % n];
        if (glm::dot(glm::cross(b - a, c - b), normal) < 0.0) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::vector<glm::uvec3> earClip(std::span<const glm::vec3> corners) {
    const glm::dvec3 normal = newellNormal(corners);
    if (!(glm::length(normal) > 0.0) || !std::isfinite(glm::length(normal))) {
        return {};
    }
    const std::vector<glm::dvec2> points = inPlane(corners, normal);
    if (!simple(points)) {
        return {};
    }
    std::vector<unsigned> left(points.size());
    for (std::size_t i = 0; i < left.size(); ++i) {
        left[i] = static_cast<unsigned>(i);
    }
    std::vector<glm::uvec3> triangles;
    triangles.reserve(points.size() - 2);
    // A simple polygon of n > 3 corners always has an ear; each pass finds one or gives up
    // (collinear corners can leave only flat "ears", which are clipped last).
    while (left.size() > 3) {
        const std::size_t n = left.size();
        std::size_t ear = n;
        for (std::size_t i = 0; i < n && ear == n; ++i) {
            const glm::dvec2& a = points[left[(i + n - 1) % n]];
            const glm::dvec2& b = points[left[i]];
            const glm::dvec2& c = points[left[(i + 1) % n]];
            if (cross(a, b, c) <= 0.0) {
                continue;  // reflex or flat corner
            }
            bool empty = true;
            for (std::size_t k = 0; k < n && empty; ++k) {
                const unsigned other = left[k];
                if (other != left[(i + n - 1) % n] && other != left[i] &&
                    other != left[(i + 1) % n]) {
                    empty = !blocksEar(points[other], points[left[(k + n - 1) % n]],
                                       points[left[(k + 1) % n]], a, b, c);
                }
            }
            if (empty) {
                ear = i;
            }
        }
        if (ear == n) {
            ear = 0;  // only flat corners remain: clip any
        }
        triangles.emplace_back(left[(ear + n - 1) % n], left[ear], left[(ear + 1) % n]);
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(ear));
    }
    triangles.emplace_back(left[0], left[1], left[2]);
    return triangles;
}

namespace {

// The fan (a, b, c), (a, c, d) of a quad is right when both triangles face the same way: b and d
// lie on either side of the diagonal a-c. The fast path for quads, which most polygon files are.
bool quadFanIsRight(std::span<const glm::vec3> positions, const glm::uvec3& first,
                    const glm::uvec3& second) {
    const glm::vec3 a = positions[first.x];
    const glm::vec3 ac = positions[first.z] - a;
    const glm::vec3 one = glm::cross(positions[first.y] - a, ac);
    const glm::vec3 two = glm::cross(ac, positions[second.z] - a);
    return glm::dot(one, two) > 0.0F;
}

void retriangulate(std::span<const glm::vec3> positions, std::span<glm::uvec3> fan,
                   std::vector<unsigned>& indices, std::vector<glm::vec3>& corners) {
    indices.assign({fan[0].x, fan[0].y});
    for (const glm::uvec3& t : fan) {
        indices.push_back(t.z);
    }
    corners.clear();
    for (unsigned index : indices) {
        corners.push_back(positions[index]);
    }
    if (convex(corners, newellNormal(corners))) {
        return;
    }
    const std::vector<glm::uvec3> ears = earClip(corners);
    if (ears.size() != fan.size()) {
        return;
    }
    for (std::size_t i = 0; i < ears.size(); ++i) {
        fan[i] = {indices[ears[i].x], indices[ears[i].y], indices[ears[i].z]};
    }
}

}  // namespace

void checkRun(std::span<const glm::vec3> positions, std::span<glm::uvec3> triangles,
              const FannedPolygon& run) {
    std::vector<unsigned> indices;
    std::vector<glm::vec3> corners;
    const std::size_t size = run.corners - 2;
    auto at = static_cast<std::size_t>(run.firstTriangle);
    for (std::uint64_t k = 0; k < run.count; ++k, at += size) {
        if (size == 2 && quadFanIsRight(positions, triangles[at], triangles[at + 1])) {
            continue;
        }
        retriangulate(positions, triangles.subspan(at, size), indices, corners);
    }
}

void triangulateConcavePolygons(std::span<const glm::vec3> positions,
                                std::span<glm::uvec3> triangles,
                                std::span<const FannedPolygon> polygons) {
    for (const FannedPolygon& run : polygons) {
        // A file of a million quads checks them on two threads: the pass reads the whole
        // triangle array and the positions again, and would otherwise add to the load time.
        if (run.count < kPolygonsPerThread) {
            checkRun(positions, triangles, run);
            continue;
        }
        FannedPolygon first = run;
        first.count = run.count / 2;
        FannedPolygon second = run;
        second.count = run.count - first.count;
        second.firstTriangle += first.count * (run.corners - 2);
        std::thread helper([&] { checkRun(positions, triangles, second); });
        checkRun(positions, triangles, first);
        helper.join();
    }
}

}  // namespace igstudio
