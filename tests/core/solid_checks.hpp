#pragma once

// Test-only checks of what a closed solid must be; used by the revolution and solids tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh.hpp"

namespace igstudio::testing {

// Signed volume by the divergence theorem: the sum of the tetrahedra from the origin.
inline double enclosedVolume(const Mesh& mesh, const std::vector<std::size_t>& triangles) {
    double volume = 0.0;
    for (std::size_t i : triangles) {
        const glm::uvec3& t = mesh.triangles[i];
        const glm::dvec3 a = mesh.positions[t.x];
        const glm::dvec3 b = mesh.positions[t.y];
        const glm::dvec3 c = mesh.positions[t.z];
        volume += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return volume;
}

inline double enclosedVolume(const Mesh& mesh) {
    std::vector<std::size_t> all(mesh.triangles.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    return enclosedVolume(mesh, all);
}

inline std::uint64_t edgeKey(unsigned from, unsigned to) {
    return (static_cast<std::uint64_t>(from) << 32U) | to;
}

// Triangles grouped into parts connected through edges (not through lone vertices).
inline std::vector<std::vector<std::size_t>> edgeConnectedParts(const Mesh& mesh) {
    std::vector<std::size_t> parent(mesh.triangles.size());
    std::iota(parent.begin(), parent.end(), std::size_t{0});
    auto root = [&](std::size_t i) {
        while (parent[i] != i) {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    };
    // Each undirected edge with the triangle it came from; equal edges end up side by side.
    std::vector<std::pair<std::uint64_t, std::size_t>> edges;
    edges.reserve(3 * mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        for (const auto& [a, b] : {std::pair{t.x, t.y}, std::pair{t.y, t.z}, std::pair{t.z, t.x}}) {
            edges.emplace_back(edgeKey(std::min(a, b), std::max(a, b)), i);
        }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t k = 1; k < edges.size(); ++k) {
        if (edges[k].first == edges[k - 1].first) {
            parent[root(edges[k].second)] = root(edges[k - 1].second);
        }
    }
    std::vector<std::vector<std::size_t>> parts;
    std::vector<std::size_t> index(mesh.triangles.size(), SIZE_MAX);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        std::size_t& slot = index[root(i)];
        if (slot == SIZE_MAX) {
            slot = parts.size();
            parts.emplace_back();
        }
        parts[slot].push_back(i);
    }
    return parts;
}

// Every invariant of revolve()'s solids; `what` names the case in failure messages.
inline void expectWatertightSolid(const Mesh& mesh, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(describeInvalidMesh(mesh), "");
    ASSERT_FALSE(mesh.triangles.empty());
    const double size = std::max(1e-30, static_cast<double>(computeBounds(mesh).radius()));

    // No repeated vertices: no two closer than a millionth of the size.
    std::vector<std::size_t> order(mesh.positions.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return mesh.positions[a].x < mesh.positions[b].x;
    });
    const double close = 1e-6 * size;
    std::size_t repeated = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (std::size_t j = i + 1; j < order.size(); ++j) {
            const glm::dvec3 a = mesh.positions[order[i]];
            const glm::dvec3 b = mesh.positions[order[j]];
            if (b.x - a.x > close) {
                break;
            }
            repeated += glm::distance(a, b) <= close ? 1 : 0;
        }
    }
    EXPECT_EQ(repeated, 0U) << "vertices repeated";

    // No degenerate triangles, no unused vertices, each directed edge once with its opposite.
    std::vector<bool> used(mesh.positions.size(), false);
    std::vector<std::uint64_t> directed;
    directed.reserve(3 * mesh.triangles.size());
    std::size_t degenerate = 0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a = mesh.positions[t.x];
        const glm::dvec3 b = mesh.positions[t.y];
        const glm::dvec3 c = mesh.positions[t.z];
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        degenerate +=
            (t.x == t.y || t.y == t.z || t.z == t.x || area <= 1e-12 * size * size) ? 1 : 0;
        used[t.x] = used[t.y] = used[t.z] = true;
        directed.insert(directed.end(), {edgeKey(t.x, t.y), edgeKey(t.y, t.z), edgeKey(t.z, t.x)});
    }
    EXPECT_EQ(degenerate, 0U) << "degenerate triangles";
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "unused vertices";
    std::sort(directed.begin(), directed.end());
    std::size_t badEdges = 0;
    for (std::size_t k = 0; k < directed.size(); ++k) {
        const std::uint64_t edge = directed[k];
        const bool repeated = k > 0 && directed[k - 1] == edge;
        const std::uint64_t opposite =
            edgeKey(static_cast<unsigned>(edge & 0xFFFFFFFFU), static_cast<unsigned>(edge >> 32U));
        const bool paired = std::binary_search(directed.begin(), directed.end(), opposite);
        badEdges += (repeated || !paired) ? 1 : 0;
    }
    EXPECT_EQ(badEdges, 0U) << "edges not shared by exactly two opposite triangles";

    // Each part is a sphere (Euler characteristic 2) enclosing volume: outward, or inward
    // where it is a cavity; the whole encloses positive volume.
    EXPECT_GT(enclosedVolume(mesh), 0.0) << "inside out or flat";
    for (const std::vector<std::size_t>& part : edgeConnectedParts(mesh)) {
        std::vector<unsigned> vertices;
        for (std::size_t i : part) {
            const glm::uvec3& t = mesh.triangles[i];
            vertices.insert(vertices.end(), {t.x, t.y, t.z});
        }
        std::sort(vertices.begin(), vertices.end());
        const auto v =
            static_cast<long>(std::unique(vertices.begin(), vertices.end()) - vertices.begin());
        const auto f = static_cast<long>(part.size());
        EXPECT_EQ(f % 2, 0);
        EXPECT_EQ(v - 3 * f / 2 + f, 2) << "Euler characteristic of a part";
        EXPECT_GT(std::abs(enclosedVolume(mesh, part)), 1e-12 * size * size * size) << "flat part";
    }
}

// How many of the mesh's edge-connected parts face inward: cavities.
inline std::size_t inwardParts(const Mesh& mesh) {
    std::size_t inward = 0;
    for (const std::vector<std::size_t>& part : edgeConnectedParts(mesh)) {
        inward += enclosedVolume(mesh, part) < 0.0 ? 1 : 0;
    }
    return inward;
}

}  // namespace igstudio::testing
