// frameFor splits a big batch of points between two threads: the framing must be exactly the
// one the same points give in batches too small to be split.
#include "scene/framing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <random>
#include <vector>

namespace igstudio {
namespace {

std::vector<glm::vec3> scatteredPoints(std::size_t count) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> along(-3.0F, 3.0F);
    std::vector<glm::vec3> points;
    points.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        // A lumpy cloud, longer in x, with a few far points that set the extremes.
        const float x = along(random) * (i % 997 == 0 ? 2.5F : 1.0F);
        points.emplace_back(x, 0.5F * along(random), 0.3F * along(random) + 0.1F * x * x);
    }
    return points;
}

ViewAxes turnedAxes() {
    const glm::dvec3 back = glm::normalize(glm::dvec3(0.4, 0.5, 1.0));
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), back));
    return ViewAxes{right, glm::cross(back, right), back};
}

// The points as one batch, or in batches of `size`.
PointVisitor inBatches(const std::vector<glm::vec3>& points, std::size_t size,
                       const glm::dmat4& model) {
    return [&points, size, model](const std::function<void(const PointBatch&)>& visit) {
        for (std::size_t first = 0; first < points.size(); first += size) {
            const std::size_t count = std::min(size, points.size() - first);
            visit(PointBatch{std::span(points).subspan(first, count), model, glm::dvec3(0.5)});
        }
    };
}

TEST(Framing, ABigBatchFramesExactlyAsSmallBatchesDo) {
    const std::vector<glm::vec3> points = scatteredPoints(600'000);
    const glm::dmat4 turned = glm::rotate(glm::dmat4(1.0), 0.7, glm::dvec3(0.0, 1.0, 0.2)) *
                              glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 2.0, 1.0));
    for (const glm::dmat4& model : {glm::dmat4(1.0), turned}) {
        const std::optional<Framed> whole =
            frameFor(inBatches(points, points.size(), model), glm::dvec3(0.2, 0.0, 0.1),
                     turnedAxes(), 4.0 / 3.0);
        const std::optional<Framed> pieces = frameFor(
            inBatches(points, 1000, model), glm::dvec3(0.2, 0.0, 0.1), turnedAxes(), 4.0 / 3.0);
        ASSERT_TRUE(whole.has_value());
        ASSERT_TRUE(pieces.has_value());
        EXPECT_EQ(whole->target, pieces->target);
        EXPECT_EQ(whole->distance, pieces->distance);
        EXPECT_TRUE(std::isfinite(whole->distance));
        EXPECT_GT(whole->distance, 0.0);
    }
}

}  // namespace
}  // namespace igstudio
