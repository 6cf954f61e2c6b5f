#include "core/topology.hpp"

#include <algorithm>
#include <deque>

namespace igstudio {

namespace {

struct HalfEdgeKey {
    std::uint64_t key;  // (min << 32) | max
    std::uint32_t triangle;
};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
    const std::uint64_t low = std::min(a, b);
    const std::uint64_t high = std::max(a, b);
    return (low << 32U) | high;
}

std::vector<HalfEdgeKey> sortedHalfEdges(const Mesh& mesh) {
    std::vector<HalfEdgeKey> edges;
    edges.reserve(mesh.triangles.size() * 3);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        edges.push_back({edgeKey(tri.x, tri.y), t});
        edges.push_back({edgeKey(tri.y, tri.z), t});
        edges.push_back({edgeKey(tri.z, tri.x), t});
    }
    std::sort(edges.begin(), edges.end(), [](const HalfEdgeKey& a, const HalfEdgeKey& b) {
        return a.key != b.key ? a.key < b.key : a.triangle < b.triangle;
    });
    return edges;
}

}  // namespace

std::vector<glm::uvec2> uniqueEdges(const Mesh& mesh) {
    std::vector<std::uint64_t> keys;
    keys.reserve(mesh.triangles.size() * 3);
    for (const glm::uvec3& tri : mesh.triangles) {
        keys.push_back(edgeKey(tri.x, tri.y));
        keys.push_back(edgeKey(tri.y, tri.z));
        keys.push_back(edgeKey(tri.z, tri.x));
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<glm::uvec2> edges;
    edges.reserve(keys.size());
    for (const std::uint64_t key : keys) {
        const auto low = static_cast<std::uint32_t>(key >> 32U);
        const auto high = static_cast<std::uint32_t>(key & 0xFFFFFFFFU);
        if (low != high) {
            edges.emplace_back(low, high);
        }
    }
    return edges;
}

std::vector<std::uint8_t> chessColouring(const Mesh& mesh) {
    const std::size_t count = mesh.triangles.size();
    const std::vector<HalfEdgeKey> halfEdges = sortedHalfEdges(mesh);

    // Compressed adjacency: triangles that share an edge key are neighbours.
    std::vector<std::uint32_t> degree(count + 1, 0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    pairs.reserve(halfEdges.size());
    for (std::size_t begin = 0; begin < halfEdges.size();) {
        std::size_t end = begin + 1;
        while (end < halfEdges.size() && halfEdges[end].key == halfEdges[begin].key) {
            ++end;
        }
        for (std::size_t i = begin; i + 1 < end; ++i) {
            pairs.emplace_back(halfEdges[i].triangle, halfEdges[i + 1].triangle);
        }
        begin = end;
    }
    for (const auto& [a, b] : pairs) {
        ++degree[a + 1];
        ++degree[b + 1];
    }
    for (std::size_t i = 1; i <= count; ++i) {
        degree[i] += degree[i - 1];
    }
    std::vector<std::uint32_t> neighbours(degree[count]);
    std::vector<std::uint32_t> fill(degree.begin(), degree.end() - 1);
    for (const auto& [a, b] : pairs) {
        neighbours[fill[a]++] = b;
        neighbours[fill[b]++] = a;
    }

    constexpr std::uint8_t kUnvisited = 0xFF;
    std::vector<std::uint8_t> colour(count, kUnvisited);
    std::deque<std::uint32_t> queue;
    for (std::uint32_t start = 0; start < count; ++start) {
        if (colour[start] != kUnvisited) {
            continue;
        }
        colour[start] = 0;
        queue.push_back(start);
        while (!queue.empty()) {
            const std::uint32_t t = queue.front();
            queue.pop_front();
            for (std::uint32_t n = degree[t]; n < degree[t + 1]; ++n) {
                const std::uint32_t other = neighbours[n];
                if (colour[other] == kUnvisited) {
                    colour[other] = static_cast<std::uint8_t>(1U - colour[t]);
                    queue.push_back(other);
                }
            }
        }
    }
    return colour;
}

}  // namespace igstudio
