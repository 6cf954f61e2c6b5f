#include "core/solids.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <utility>

#include "core/normals.hpp"
#include "core/revolution/revolution.hpp"

namespace igstudio {
namespace {

using Builder = RevolutionBuilder;

int atLeast3(int sides) {
    return std::max(sides, 3);
}

// A point of the unit circle in the (radial, axial) half-plane, `band` bands up from the south
// pole; exact zeros at the poles.
glm::vec2 meridianPoint(int band, int rings) {
    if (band == 0) {
        return {0.0F, -1.0F};
    }
    if (band == rings) {
        return {0.0F, 1.0F};
    }
    const double latitude = std::numbers::pi * (static_cast<double>(band) / rings - 0.5);
    return {static_cast<float>(std::cos(latitude)), static_cast<float>(std::sin(latitude))};
}

void useNormalisedPositions(Mesh& mesh) {
    mesh.normals.resize(mesh.positions.size());
    std::transform(mesh.positions.begin(), mesh.positions.end(), mesh.normals.begin(),
                   [](const glm::vec3& p) { return glm::normalize(p); });
}

Mesh withVertexNormals(Mesh mesh) {
    ensureVertexNormals(mesh);
    return mesh;
}

}  // namespace

Mesh makeCone(int sides) {
    Builder lathe(Axis::Y, atLeast3(sides));
    const Builder::Ring base = lathe.addCapVertex(-1.0F);
    const Builder::Ring rim = lathe.addRing(1.0F, -1.0F);
    lathe.stitch(base, rim);
    lathe.stitch(rim, lathe.addCapVertex(1.0F));
    return withVertexNormals(std::move(lathe).finish());
}

Mesh makeCylinder(int sides) {
    Builder lathe(Axis::Y, atLeast3(sides));
    const Builder::Ring bottom = lathe.addRing(1.0F, -1.0F);
    const Builder::Ring top = lathe.addRing(1.0F, 1.0F);
    lathe.stitch(lathe.addCapVertex(-1.0F), bottom);
    lathe.stitch(bottom, top);
    lathe.stitch(top, lathe.addCapVertex(1.0F));
    return withVertexNormals(std::move(lathe).finish());
}

Mesh makeSphere(int sides, int rings) {
    rings = std::max(rings, 2);
    Builder lathe(Axis::Y, atLeast3(sides));
    Builder::Ring previous = lathe.addCapVertex(-1.0F);
    for (int band = 1; band < rings; ++band) {
        const glm::vec2 point = meridianPoint(band, rings);
        const Builder::Ring ring = lathe.addRing(point.x, point.y);
        lathe.stitch(previous, ring);
        previous = ring;
    }
    lathe.stitch(previous, lathe.addCapVertex(1.0F));
    Mesh mesh = std::move(lathe).finish();
    useNormalisedPositions(mesh);
    return mesh;
}

Mesh makeTexturedCylinder(int sides) {
    Builder lathe(Axis::Y, atLeast3(sides), Builder::Style::Textured);
    const glm::vec2 radial{1.0F, 0.0F};
    // Each call adds vertices, so they are sequenced one per statement.
    const Builder::Ring bottomCentre = lathe.addDiscCentre(-1.0F, -1.0F);
    lathe.stitch(bottomCentre, lathe.addDiscRing(1.0F, -1.0F, -1.0F));
    const Builder::Ring bottom = lathe.addRing(1.0F, -1.0F, {0.0F, radial});
    lathe.stitch(bottom, lathe.addRing(1.0F, 1.0F, {1.0F, radial}));
    const Builder::Ring topDisc = lathe.addDiscRing(1.0F, 1.0F, 1.0F);
    lathe.stitch(topDisc, lathe.addDiscCentre(1.0F, 1.0F));
    return std::move(lathe).finish();
}

Mesh makeTexturedSphere(int sides, int rings) {
    rings = std::max(rings, 2);
    Builder lathe(Axis::Y, atLeast3(sides), Builder::Style::Textured);
    auto v = [rings](int band) { return static_cast<float>(band) / static_cast<float>(rings); };
    // On the unit sphere a point's (radial, axial) coordinates are its normal's.
    Builder::Ring previous = lathe.addCapVertex(-1.0F, {v(0), meridianPoint(0, rings)});
    for (int band = 1; band < rings; ++band) {
        const glm::vec2 point = meridianPoint(band, rings);
        const Builder::Ring ring = lathe.addRing(point.x, point.y, {v(band), point});
        lathe.stitch(previous, ring);
        previous = ring;
    }
    lathe.stitch(previous, lathe.addCapVertex(1.0F, {v(rings), meridianPoint(rings, rings)}));
    Mesh mesh = std::move(lathe).finish();
    useNormalisedPositions(mesh);
    return mesh;
}

Mesh makeChessBoard() {
    Mesh mesh;
    mesh.positions = {
        {-1.0F, -1.0F, 0.0F}, {1.0F, -1.0F, 0.0F}, {1.0F, 1.0F, 0.0F}, {-1.0F, 1.0F, 0.0F}};
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.normals.assign(4, glm::vec3(0.0F, 0.0F, 1.0F));
    // u with x and v with y: v = 1 is the image's top row once the renderer has flipped it.
    mesh.texcoords = {{0.0F, 0.0F}, {1.0F, 0.0F}, {1.0F, 1.0F}, {0.0F, 1.0F}};
    return mesh;
}

}  // namespace igstudio
