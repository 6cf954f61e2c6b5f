#include "core/crease_normals.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <numeric>
#include <utility>

#include "core/normals.hpp"

namespace igstudio {
namespace {

// The triangles around each vertex, as (triangle << 2 | corner) entries grouped by vertex.
struct CornerLists {
    std::vector<std::uint32_t> start;  // vertex v: entries [start[v], start[v + 1])
    std::vector<std::uint64_t> entries;
};

CornerLists cornersByVertex(const Mesh& mesh) {
    CornerLists lists;
    lists.start.assign(mesh.positions.size() + 1, 0);
    for (const glm::uvec3& t : mesh.triangles) {
        for (int c = 0; c < 3; ++c) {
            ++lists.start[t[c] + 1];
        }
    }
    std::partial_sum(lists.start.begin(), lists.start.end(), lists.start.begin());
    lists.entries.resize(lists.start.back());
    std::vector<std::uint32_t> next(lists.start.begin(), lists.start.end() - 1);
    for (std::uint64_t i = 0; i < mesh.triangles.size(); ++i) {
        for (std::uint64_t c = 0; c < 3; ++c) {
            lists.entries[next[mesh.triangles[i][static_cast<glm::length_t>(c)]]++] = i << 2 | c;
        }
    }
    return lists;
}

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

}  // namespace

void splitAtCreases(Mesh& mesh, float degrees) {
    if (!(degrees > 0.0F)) {
        return;
    }
    const float cosine = std::cos(std::min(degrees, 180.0F) * std::numbers::pi_v<float> / 180.0F);
    const std::vector<glm::vec3> faces = faceNormals(mesh);
    const CornerLists lists = cornersByVertex(mesh);
    const auto original = static_cast<std::uint32_t>(mesh.positions.size());
    std::vector<glm::vec3> normals(original, kFallbackNormal);
    std::vector<std::uint32_t> from;  // for each vertex added, the vertex it copies

    // Per vertex, scratch reused: each corner's (other vertex, corner) pairs, its group.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> around;
    std::vector<std::uint32_t> parent;
    std::vector<std::uint32_t> groupVertex;
    std::vector<glm::vec3> groupSum;
    std::vector<unsigned> groupSize;
    for (std::uint32_t v = 0; v < original; ++v) {
        const std::uint32_t first = lists.start[v];
        const std::uint32_t count = lists.start[v + 1] - first;
        if (count == 0) {
            continue;
        }
        const auto entry = [&](std::uint32_t k) { return lists.entries[first + k]; };
        const auto faceOf = [&](std::uint32_t k) { return faces[entry(k) >> 2]; };
        // Two corners of v are joined across the edge (v, w) they share, when their faces turn
        // by no more than the angle.
        // (The corners of vertices already done may name their copies: compare originals.)
        const auto originalOf = [&](std::uint32_t vertex) {
            return vertex < original ? vertex : from[vertex - original];
        };
        around.clear();
        for (std::uint32_t k = 0; k < count; ++k) {
            const glm::uvec3& t = mesh.triangles[entry(k) >> 2];
            const auto c = static_cast<glm::length_t>(entry(k) & 3U);
            around.emplace_back(originalOf(t[(c + 1) % 3]), k);
            around.emplace_back(originalOf(t[(c + 2) % 3]), k);
        }
        std::sort(around.begin(), around.end());
        parent.resize(count);
        std::iota(parent.begin(), parent.end(), 0U);
        for (std::size_t i = 0; i + 1 < around.size(); ++i) {
            if (around[i].first != around[i + 1].first || around[i].first == v) {
                continue;
            }
            const glm::vec3 a = faceOf(around[i].second);
            const glm::vec3 b = faceOf(around[i + 1].second);
            const bool degenerate = a == glm::vec3(0.0F) || b == glm::vec3(0.0F);
            if (degenerate || glm::dot(a, b) >= cosine) {
                parent[findRoot(parent, around[i].second)] = findRoot(parent, around[i + 1].second);
            }
        }
        // The group of the first corner keeps v; each other group gets a copy of it.
        constexpr std::uint32_t kNone = 0xFFFFFFFFU;
        groupVertex.assign(count, kNone);
        groupSum.assign(count, glm::vec3(0.0F));
        groupSize.assign(count, 0U);
        for (std::uint32_t k = 0; k < count; ++k) {
            const std::uint32_t root = findRoot(parent, k);
            groupSum[root] += faceOf(k);
            ++groupSize[root];
            if (groupVertex[root] == kNone) {
                groupVertex[root] = k == 0 ? v : original + static_cast<std::uint32_t>(from.size());
                if (k != 0) {
                    from.push_back(v);
                    normals.push_back(kFallbackNormal);
                }
            }
            const std::uint64_t corner = entry(k);
            mesh.triangles[corner >> 2][static_cast<glm::length_t>(corner & 3U)] =
                groupVertex[root];
        }
        for (std::uint32_t k = 0; k < count; ++k) {
            if (groupSize[k] > 0) {
                const glm::vec3 mean = groupSum[k] / static_cast<float>(groupSize[k]);
                normals[groupVertex[k]] =
                    glm::length(mean) > 1e-6F ? glm::normalize(mean) : kFallbackNormal;
            }
        }
    }
    for (const std::uint32_t source : from) {
        mesh.positions.push_back(mesh.positions[source]);
        if (mesh.hasColors()) {
            mesh.colors.push_back(mesh.colors[source]);
        }
        if (mesh.hasTexcoords()) {
            mesh.texcoords.push_back(mesh.texcoords[source]);
        }
    }
    if (!from.empty()) {
        if (mesh.topologyVertex.empty()) {
            mesh.topologyVertex.resize(original);
            std::iota(mesh.topologyVertex.begin(), mesh.topologyVertex.end(), 0U);
        }
        for (const std::uint32_t source : from) {
            mesh.topologyVertex.push_back(mesh.topologyVertex[source]);
        }
    }
    mesh.normals = std::move(normals);
}

}  // namespace igstudio
