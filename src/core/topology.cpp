#include "core/topology.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <memory>
#include <utility>

#include "core/ply/ply_memory.hpp"

namespace igstudio {

namespace {

// The half-edges of a mesh grouped by their smaller vertex (a counting sort, linear time) and,
// within a group, sorted by (larger vertex, triangle): the uses of one undirected edge end up
// next to each other without sorting all 3T half-edges globally, which cost most of the time.
// Each entry packs (larger vertex << 32) | (triangle << 1) | (1 when it runs small to large);
// 2^31 triangles would need 24 GB of indices, so the shift cannot overflow in practice.
struct HalfEdgeGroups {
    std::vector<std::uint32_t> start;  // group of vertex v: entries [start[v], start[v + 1])
    // Every entry is written once by the grouping: left uninitialised until then, since zeroing
    // the biggest array of the pass first cost as much as filling it.
    std::unique_ptr<std::uint64_t[]> entries;
    std::size_t entryCount = 0;

    [[nodiscard]] static std::uint32_t other(std::uint64_t entry) {
        return static_cast<std::uint32_t>(entry >> 32U);
    }
    [[nodiscard]] static std::uint32_t triangle(std::uint64_t entry) {
        return static_cast<std::uint32_t>(entry & 0xFFFFFFFFU) >> 1U;
    }
    [[nodiscard]] static bool forward(std::uint64_t entry) { return (entry & 1U) != 0; }
};

constexpr std::size_t kInsertionSortLimit = 24;

void sortGroup(std::uint64_t* begin, std::uint64_t* end) {
    if (static_cast<std::size_t>(end - begin) > kInsertionSortLimit) {
        std::sort(begin, end);
        return;
    }
    for (std::uint64_t* i = begin + 1; i < end; ++i) {
        const std::uint64_t value = *i;
        std::uint64_t* j = i;
        for (; j > begin && *(j - 1) > value; --j) {
            *j = *(j - 1);
        }
        *j = value;
    }
}

enum class Degenerate { KeepTheirEdges, Skip };

// The triangle's corners as the topology sees them: vertices split only for their normals are
// one vertex (Mesh::topologyVertex).
glm::uvec3 topologyCorners(const Mesh& mesh, const glm::uvec3& t) {
    if (mesh.topologyVertex.empty()) {
        return t;
    }
    return {mesh.topologyVertex[t.x], mesh.topologyVertex[t.y], mesh.topologyVertex[t.z]};
}

// Calls visit(from, to, triangle) for each edge of each triangle, skipping edges whose two ends
// are the same vertex (they bound nothing) and, if asked, every triangle with a repeated index.
template <class Visit>
void forEachEdge(const Mesh& mesh, Degenerate degenerate, Visit&& visit) {
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 tri = topologyCorners(mesh, mesh.triangles[t]);
        if (degenerate == Degenerate::Skip &&
            (tri.x == tri.y || tri.y == tri.z || tri.z == tri.x)) {
            continue;
        }
        const std::uint32_t corners[4] = {tri.x, tri.y, tri.z, tri.x};
        for (int i = 0; i < 3; ++i) {
            if (corners[i] != corners[i + 1]) {
                visit(corners[i], corners[i + 1], t);
            }
        }
    }
}

// None when `stop` was requested before the grouping was done.
std::optional<HalfEdgeGroups> groupHalfEdges(const Mesh& mesh, Degenerate degenerate,
                                             const std::stop_token& stop = {}) {
    HalfEdgeGroups groups;
    resizeWithHugePages(groups.start, mesh.positions.size() + 1);
    forEachEdge(mesh, degenerate, [&](std::uint32_t a, std::uint32_t b, std::uint32_t) {
        ++groups.start[std::min(a, b) + 1];
    });
    for (std::size_t v = 1; v < groups.start.size(); ++v) {
        groups.start[v] += groups.start[v - 1];
    }
    if (stop.stop_requested()) {
        return std::nullopt;
    }
    groups.entryCount = groups.start.back();
    groups.entries = std::make_unique_for_overwrite<std::uint64_t[]>(groups.entryCount);
    // Fresh memory is slow to touch here (see ply_memory.hpp) and this is the biggest array.
    adviseHugePages(groups.entries.get(), groups.entryCount * sizeof(std::uint64_t));
    std::vector<std::uint32_t> next(groups.start.begin(), groups.start.end() - 1);
    forEachEdge(mesh, degenerate, [&](std::uint32_t a, std::uint32_t b, std::uint32_t t) {
        const std::uint64_t forward = a < b ? 1U : 0U;
        groups.entries[next[std::min(a, b)]++] =
            (std::uint64_t{std::max(a, b)} << 32U) | (std::uint64_t{t} << 1U) | forward;
    });
    if (stop.stop_requested()) {
        return std::nullopt;
    }
    for (std::size_t v = 0; v + 1 < groups.start.size(); ++v) {
        sortGroup(groups.entries.get() + groups.start[v],
                  groups.entries.get() + groups.start[v + 1]);
    }
    return groups;
}

// Calls visit(smaller, larger, first, last) once per undirected edge, with [first, last) its
// entries (one per triangle using it, triangles in increasing order).
template <class Visit>
void forEachUndirectedEdge(const HalfEdgeGroups& groups, Visit&& visit) {
    for (std::uint32_t v = 0; v + 1 < groups.start.size(); ++v) {
        const std::uint32_t end = groups.start[v + 1];
        for (std::uint32_t first = groups.start[v]; first < end;) {
            const std::uint32_t other = HalfEdgeGroups::other(groups.entries[first]);
            std::uint32_t last = first + 1;
            while (last < end && HalfEdgeGroups::other(groups.entries[last]) == other) {
                ++last;
            }
            visit(v, other, first, last);
            first = last;
        }
    }
}

// A 64-bit scramble of a vertex index: not linear, so that a pattern of indices repeated
// across a mesh (a grid's rows, a solid of revolution's sides) does not repeat its values.
std::uint64_t scrambled(std::uint32_t vertex) {
    const std::uint64_t x = vertex * 0x9E3779B97F4A7C15ULL;
    return x ^ (x >> 29U);
}

// A quick test that can only say no. Give each directed edge a -> b the value
// h(a) h(b) (h(b) - h(a)), h scrambled: the value of b -> a is its negative, so on a closed,
// consistently oriented mesh, where each directed edge is matched by its reverse, the values
// add up to 0. A triangle's three edges add up to (h(a) - h(b))(h(b) - h(c))(h(c) - h(a)), in
// wrapping 64-bit arithmetic, where the identity holds as well. An open or wrongly turned edge
// leaves its value in the sum; an open mesh whose values cancel by chance only goes on to the
// full test. One streaming pass, a fraction of the grouping's time: most scanned models are
// open, and this answers them. A triangle with a repeated index adds 0, as the grouping skips it.
bool directedEdgesCancel(const Mesh& mesh) {
    std::uint64_t sum = 0;
    for (const glm::uvec3& corners : mesh.triangles) {
        const glm::uvec3 t = topologyCorners(mesh, corners);
        const std::uint64_t a = scrambled(t.x);
        const std::uint64_t b = scrambled(t.y);
        const std::uint64_t c = scrambled(t.z);
        sum += (a - b) * (b - c) * (c - a);
    }
    return sum == 0;
}

}  // namespace

std::vector<glm::uvec2> uniqueEdges(const Mesh& mesh) {
    const HalfEdgeGroups groups = *groupHalfEdges(mesh, Degenerate::KeepTheirEdges);
    std::vector<glm::uvec2> edges;
    edges.reserve(groups.entryCount / 2 + 1);
    forEachUndirectedEdge(groups, [&](std::uint32_t a, std::uint32_t b, std::uint32_t,
                                      std::uint32_t) { edges.emplace_back(a, b); });
    return edges;
}

std::vector<std::uint8_t> chessColouring(const Mesh& mesh) {
    const std::size_t count = mesh.triangles.size();
    const HalfEdgeGroups groups = *groupHalfEdges(mesh, Degenerate::KeepTheirEdges);

    // Compressed adjacency: consecutive triangles around an edge are neighbours.
    std::vector<std::uint32_t> offset;
    resizeWithHugePages(offset, count + 1);
    forEachUndirectedEdge(
        groups, [&](std::uint32_t, std::uint32_t, std::uint32_t first, std::uint32_t last) {
            for (std::uint32_t i = first; i + 1 < last; ++i) {
                ++offset[HalfEdgeGroups::triangle(groups.entries[i]) + 1];
                ++offset[HalfEdgeGroups::triangle(groups.entries[i + 1]) + 1];
            }
        });
    for (std::size_t i = 1; i <= count; ++i) {
        offset[i] += offset[i - 1];
    }
    std::vector<std::uint32_t> neighbours;
    resizeWithHugePages(neighbours, offset[count]);
    std::vector<std::uint32_t> fill;
    resizeWithHugePages(fill, count);
    std::copy(offset.begin(), offset.end() - 1, fill.begin());
    forEachUndirectedEdge(
        groups, [&](std::uint32_t, std::uint32_t, std::uint32_t first, std::uint32_t last) {
            for (std::uint32_t i = first; i + 1 < last; ++i) {
                const std::uint32_t a = HalfEdgeGroups::triangle(groups.entries[i]);
                const std::uint32_t b = HalfEdgeGroups::triangle(groups.entries[i + 1]);
                neighbours[fill[a]++] = b;
                neighbours[fill[b]++] = a;
            }
        });

    // Breadth-first; every triangle enters the queue once, so a plain array serves as the queue.
    constexpr std::uint8_t kUnvisited = 0xFF;
    std::vector<std::uint8_t> colour;
    resizeWithHugePages(colour, count, kUnvisited);
    std::vector<std::uint32_t> queue;
    resizeWithHugePages(queue, count);
    for (std::uint32_t start = 0; start < count; ++start) {
        if (colour[start] != kUnvisited) {
            continue;
        }
        colour[start] = 0;
        std::size_t head = 0;
        std::size_t tail = 0;
        queue[tail++] = start;
        while (head < tail) {
            const std::uint32_t t = queue[head++];
            for (std::uint32_t n = offset[t]; n < offset[t + 1]; ++n) {
                const std::uint32_t other = neighbours[n];
                if (colour[other] == kUnvisited) {
                    colour[other] = static_cast<std::uint8_t>(1U - colour[t]);
                    queue[tail++] = other;
                }
            }
        }
    }
    return colour;
}

bool isClosedAndConsistentlyOriented(const Mesh& mesh) {
    return *isClosedAndConsistentlyOriented(mesh, std::stop_token());
}

std::optional<bool> isClosedAndConsistentlyOriented(const Mesh& mesh, const std::stop_token& stop) {
    if (!directedEdgesCancel(mesh)) {
        return stop.stop_requested() ? std::nullopt : std::optional<bool>(false);
    }
    const std::optional<HalfEdgeGroups> groups = groupHalfEdges(mesh, Degenerate::Skip, stop);
    if (!groups) {
        return std::nullopt;
    }
    if (groups->entryCount == 0) {
        return false;
    }
    bool closed = true;
    forEachUndirectedEdge(
        *groups, [&](std::uint32_t, std::uint32_t, std::uint32_t first, std::uint32_t last) {
            closed = closed && last - first == 2 &&
                     HalfEdgeGroups::forward(groups->entries[first]) !=
                         HalfEdgeGroups::forward(groups->entries[first + 1]);
        });
    return closed;
}

std::optional<bool> isClosedAndFacingOutward(const Mesh& mesh, const std::stop_token& stop) {
    const std::optional<bool> closed = isClosedAndConsistentlyOriented(mesh, stop);
    if (!closed || stop.stop_requested()) {
        return std::nullopt;
    }
    return *closed && signedVolume(mesh) > 0.0;
}

double signedVolume(const Mesh& mesh) {
    // Each triangle spans a tetrahedron with the origin; their signed volumes add up to the
    // enclosed one. Double precision: a million small terms of both signs.
    double sixTimesVolume = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t.x]);
        const glm::dvec3 b(mesh.positions[t.y]);
        const glm::dvec3 c(mesh.positions[t.z]);
        sixTimesVolume += glm::dot(a, glm::cross(b, c));
    }
    return sixTimesVolume / 6.0;
}

}  // namespace igstudio
