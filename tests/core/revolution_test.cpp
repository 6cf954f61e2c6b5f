#include "core/revolution/revolution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "core/load_error.hpp"
#include "solid_checks.hpp"

namespace igstudio {
namespace revolution_test {

using testing::enclosedVolume;
using testing::expectWatertightSolid;

// The pawn of the seed, section 2.2, bottom to top in the XY plane, for the Y axis.
const std::vector<glm::vec3> kPawn = {{1.0F, -1.4F, 0.0F}, {1.0F, -1.1F, 0.0F}, {0.5F, -0.7F, 0.0F},
                                      {0.4F, -0.4F, 0.0F}, {0.4F, 0.5F, 0.0F},  {0.5F, 0.6F, 0.0F},
                                      {0.3F, 0.6F, 0.0F},  {0.5F, 0.8F, 0.0F},  {0.55F, 1.0F, 0.0F},
                                      {0.5F, 1.2F, 0.0F},  {0.3F, 1.4F, 0.0F}};

constexpr std::array kAxes = {Axis::X, Axis::Y, Axis::Z};
constexpr std::array kSideCounts = {3, 4, 5, 7, 16, 64, 500};

// A (radius, height) profile placed in the plane the given axis's profiles are drawn in.
std::vector<glm::vec3> placed(const std::vector<glm::vec2>& radiusHeight, Axis axis) {
    std::vector<glm::vec3> points;
    for (const glm::vec2& p : radiusHeight) {
        switch (axis) {
            case Axis::X:
                points.emplace_back(p.y, p.x, 0.0F);
                break;
            case Axis::Y:
                points.emplace_back(p.x, p.y, 0.0F);
                break;
            case Axis::Z:
                points.emplace_back(p.x, 0.0F, p.y);
                break;
        }
    }
    return points;
}

std::vector<glm::vec2> halfPlaneOf(const std::vector<glm::vec3>& yProfile) {
    std::vector<glm::vec2> result;
    for (const glm::vec3& p : yProfile) {
        result.emplace_back(std::hypot(p.x, p.z), p.y);
    }
    return result;
}

template <typename T>
std::vector<T> reversed(std::vector<T> points) {
    std::reverse(points.begin(), points.end());
    return points;
}

// The region a (radius, height) profile and the axis enclose, as a polygon: the profile, closed
// by its caps and the axis. By Pappus' theorem its solid of revolution has volume
// 2 pi x area x centroid radius = 2 pi x the integral of r dA, taken here by the shoelace
// formula (independent of revolve's own sum over segments).
double pappusVolume(const std::vector<glm::vec2>& profile) {
    std::vector<glm::dvec2> polygon;
    if (profile.front().x != 0.0F) {
        polygon.emplace_back(0.0, profile.front().y);
    }
    polygon.insert(polygon.end(), profile.begin(), profile.end());
    if (profile.back().x != 0.0F) {
        polygon.emplace_back(0.0, profile.back().y);
    }
    double moment = 0.0;  // 6 x the integral of r dA
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2& a = polygon[i];
        const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
        moment += (a.x + b.x) * (a.x * b.y - b.x * a.y);
    }
    return 2.0 * std::numbers::pi * std::abs(moment) / 6.0;
}

// The same for the mesh, whose rings are regular polygons of `sides` sides: their area is
// sides x sin(2 pi / sides) / (2 pi) times the circle's, and so is the solid's volume.
double meshVolume(const std::vector<glm::vec2>& profile, int sides) {
    const double n = sides;
    return pappusVolume(profile) * n * std::sin(2.0 * std::numbers::pi / n) /
           (2.0 * std::numbers::pi);
}

// The solid as geometry, independent of vertex numbering: each triangle as its three
// positions starting from the smallest, sorted.
using Corner = std::tuple<float, float, float>;
std::vector<std::array<Corner, 3>> geometry(const Mesh& mesh) {
    std::vector<std::array<Corner, 3>> triangles;
    for (const glm::uvec3& t : mesh.triangles) {
        std::array<Corner, 3> corners;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3& p = mesh.positions[t[k]];
            corners[static_cast<std::size_t>(k)] = {p.x, p.y, p.z};
        }
        std::rotate(corners.begin(), std::min_element(corners.begin(), corners.end()),
                    corners.end());
        triangles.push_back(corners);
    }
    std::sort(triangles.begin(), triangles.end());
    return triangles;
}

std::string errorOf(const std::vector<glm::vec3>& profile, RevolutionOptions options = {}) {
    try {
        static_cast<void>(revolve(profile, options));
    } catch (const LoadError& error) {
        return error.what();
    }
    return "";
}

TEST(ParseAxis, AcceptsEachAxisInEitherCase) {
    EXPECT_EQ(parseAxis("x"), Axis::X);
    EXPECT_EQ(parseAxis("X"), Axis::X);
    EXPECT_EQ(parseAxis("y"), Axis::Y);
    EXPECT_EQ(parseAxis("Y"), Axis::Y);
    EXPECT_EQ(parseAxis("z"), Axis::Z);
    EXPECT_EQ(parseAxis("Z"), Axis::Z);
    for (const char* bad : {"", "w", "xy", " x", "x ", "1"}) {
        EXPECT_EQ(parseAxis(bad), std::nullopt) << bad;
    }
    EXPECT_EQ(axisName(Axis::Z), 'Z');
}

TEST(Revolve, TwoPointsOffTheAxisMakeACylinderWithExactVertices) {
    const Mesh mesh = revolve(std::vector<glm::vec3>{{1, -1, 0}, {1, 1, 0}}, {Axis::Y, 4});
    ASSERT_EQ(mesh.vertexCount(), 10U);  // 2 rings of 4, 2 cap centres
    ASSERT_EQ(mesh.triangleCount(), 16U);
    EXPECT_FALSE(mesh.hasNormals());
    // Angle 0 is the profile's own point; positive angles turn about +Y (x towards -z).
    const std::vector<glm::vec3> expected = {{0, -1, 0}, {1, -1, 0}, {0, -1, -1}, {-1, -1, 0},
                                             {0, -1, 1}, {1, 1, 0},  {0, 1, -1},  {-1, 1, 0},
                                             {0, 1, 1},  {0, 1, 0}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR(glm::distance(mesh.positions[i], expected[i]), 0.0F, 1e-6F) << i;
    }
    // The first cap's fan, then the side's two triangles per wedge.
    EXPECT_EQ(mesh.triangles[0], glm::uvec3(0, 2, 1));
    EXPECT_EQ(mesh.triangles[4], glm::uvec3(1, 2, 6));
    EXPECT_EQ(mesh.triangles[5], glm::uvec3(1, 6, 5));
    // A square prism of half-diagonal 1 and height 2.
    EXPECT_NEAR(enclosedVolume(mesh), 4.0, 1e-5);
    expectWatertightSolid(mesh, "cylinder");
}

TEST(Revolve, AnEndOnTheAxisIsTheApexNotARing) {
    const Mesh cone = revolve(std::vector<glm::vec3>{{1, 0, 0}, {0, 2, 0}}, {Axis::Y, 3});
    EXPECT_EQ(cone.vertexCount(), 5U);  // centre, 3 ring vertices, apex
    EXPECT_EQ(cone.triangleCount(), 6U);
    EXPECT_EQ(cone.positions.back(), glm::vec3(0, 2, 0));
    expectWatertightSolid(cone, "cone");

    // Both ends on the axis, as in a cup: no cap centres at all.
    const std::vector<glm::vec3> closed = {{0, 0, 0}, {1, 0.5F, 0}, {1, 1.5F, 0}, {0, 2, 0}};
    const Mesh mesh = revolve(closed, {Axis::Y, 5});
    EXPECT_EQ(mesh.vertexCount(), 2U * 5U + 2U);
    EXPECT_EQ(mesh.triangleCount(), 4U * 5U);
    EXPECT_EQ(mesh.positions.front(), glm::vec3(0, 0, 0));
    EXPECT_EQ(mesh.positions.back(), glm::vec3(0, 2, 0));
    expectWatertightSolid(mesh, "closed profile");
}

TEST(Revolve, PointsWithinTheToleranceOfTheAxisLieOnIt) {
    const float nearly = 1e-7F;  // far below 1e-5 of the profile's size of 2
    const Mesh mesh =
        revolve(std::vector<glm::vec3>{{nearly, 0, 0}, {1, 1, 0}, {nearly, 2, 0}}, {Axis::Y, 6});
    EXPECT_EQ(mesh.vertexCount(), 8U);
    EXPECT_EQ(mesh.positions.front(), glm::vec3(0, 0, 0));
    expectWatertightSolid(mesh, "nearly on the axis");
}

TEST(Revolve, EitherDirectionGivesTheSameOutwardSolid) {
    for (Axis axis : kAxes) {
        const std::vector<glm::vec3> profile = placed(halfPlaneOf(kPawn), axis);
        for (int sides : {3, 8, 31}) {
            const Mesh up = revolve(profile, {axis, sides});
            const Mesh down = revolve(reversed(profile), {axis, sides});
            EXPECT_EQ(geometry(up), geometry(down)) << axisName(axis) << sides;
            EXPECT_GT(enclosedVolume(down), 0.0);
        }
    }
}

TEST(Revolve, EachAxisGivesTheSameSolidTurnedOntoIt) {
    const std::vector<glm::vec2> pawn = halfPlaneOf(kPawn);
    const Mesh onY = revolve(placed(pawn, Axis::Y), {Axis::Y, 12});
    for (Axis axis : {Axis::X, Axis::Z}) {
        const Mesh mesh = revolve(placed(pawn, axis), {axis, 12});
        ASSERT_EQ(mesh.vertexCount(), onY.vertexCount());
        EXPECT_EQ(mesh.triangles, onY.triangles);
        EXPECT_NEAR(enclosedVolume(mesh), enclosedVolume(onY), 1e-5);
        const int along = axis == Axis::X ? 0 : 2;
        const Bounds bounds = computeBounds(mesh);
        EXPECT_FLOAT_EQ(bounds.min[along], -1.4F);
        EXPECT_FLOAT_EQ(bounds.max[along], 1.4F);
    }
}

TEST(Revolve, RadiusIsTheFullDistanceToTheAxis) {
    // Like peon.ply's first point, off the XY plane.
    std::vector<glm::vec3> profile = kPawn;
    profile[0].z = 0.13F;
    const Mesh mesh = revolve(profile, {Axis::Y, 8});
    // Vertex 0 is the bottom centre; the first ring follows, angle 0 first.
    EXPECT_EQ(mesh.positions[0], glm::vec3(0.0F, -1.4F, 0.0F));
    EXPECT_NEAR(mesh.positions[1].x, std::hypot(1.0F, 0.13F), 1e-6F);
    EXPECT_EQ(mesh.positions[1].z, 0.0F);
    for (unsigned j = 1; j <= 8; ++j) {
        const glm::vec3 p = mesh.positions[j];
        EXPECT_NEAR(std::hypot(p.x, p.z), std::hypot(1.0F, 0.13F), 1e-6F);
    }
    expectWatertightSolid(mesh, "pawn off the plane");
}

TEST(Revolve, AProfileOnTheNegativeSideKeepsItsOwnPoints) {
    std::vector<glm::vec3> profile;
    for (const glm::vec3& p : kPawn) {
        profile.emplace_back(-p.x, p.y, p.z);
    }
    const Mesh mesh = revolve(profile, {Axis::Y, 5});
    // Ring k's angle-0 vertex is profile point k.
    for (std::size_t k = 0; k < profile.size(); ++k) {
        EXPECT_NEAR(glm::distance(mesh.positions[1 + 5 * k], profile[k]), 0.0F, 1e-6F) << k;
    }
    expectWatertightSolid(mesh, "negative side");
}

TEST(Revolve, ConsecutiveDuplicatePointsAreDropped) {
    std::vector<glm::vec3> doubled;
    for (const glm::vec3& p : kPawn) {
        doubled.insert(doubled.end(), {p, p});
    }
    doubled.push_back(kPawn.back() + glm::vec3(1e-7F, 0, 0));
    EXPECT_EQ(revolve(doubled, {Axis::Y, 7}).positions, revolve(kPawn, {Axis::Y, 7}).positions);
}

TEST(Revolve, AProfileTouchingTheAxisMidwayMakesShellsSharingThatVertex) {
    const std::vector<glm::vec3> hourglass = {{1, 0, 0}, {0, 1, 0}, {1, 2, 0}};
    const Mesh mesh = revolve(hourglass, {Axis::Y, 6});
    EXPECT_EQ(mesh.vertexCount(), 2U * 6U + 3U);  // 2 rings, 2 cap centres, 1 shared apex
    EXPECT_EQ(mesh.triangleCount(), 4U * 6U);
    EXPECT_EQ(testing::edgeConnectedParts(mesh).size(), 2U);
    expectWatertightSolid(mesh, "hourglass");

    // Running along the axis between two parts: no faces there.
    const std::vector<glm::vec3> beads = {{1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {1, 3, 0}, {1, 4, 0}};
    const Mesh apart = revolve(beads, {Axis::Y, 5});
    EXPECT_EQ(apart.vertexCount(), 3U * 5U + 4U);
    EXPECT_EQ(testing::edgeConnectedParts(apart).size(), 2U);
    expectWatertightSolid(apart, "beads");

    // One part going up, the next coming back down around it: the first is a cavity.
    const std::vector<glm::vec2> zigzag = {{0, 0},    {1, 1},       {0, 2},
                                           {2, 1.5F}, {0.8F, 0.5F}, {0, -1}};
    const Mesh hollow = revolve(placed(zigzag, Axis::Y), {Axis::Y, 9});
    expectWatertightSolid(hollow, "zigzag");
    EXPECT_EQ(testing::inwardParts(hollow), 1U);
    EXPECT_NEAR(enclosedVolume(hollow), meshVolume(zigzag, 9), 1e-5);
}

TEST(Revolve, TheArrowheadIsASolidWithAConicalHollow) {
    // Issue 23: area 1, centroid radius 1, so 2 pi by Pappus; not the outer shell plus the inner.
    const std::vector<glm::vec2> arrowhead = {{0, 0}, {1, 1}, {0, 2}, {2, 1}, {0, 0}};
    EXPECT_NEAR(pappusVolume(arrowhead), 2.0 * std::numbers::pi, 1e-12);
    for (int sides : {3, 32, 5000}) {
        for (const auto& points : {arrowhead, reversed(arrowhead)}) {
            const Mesh mesh = revolve(placed(points, Axis::Y), {Axis::Y, sides});
            expectWatertightSolid(mesh, "arrowhead N=" + std::to_string(sides));
            EXPECT_EQ(testing::inwardParts(mesh), 1U);
            EXPECT_NEAR(enclosedVolume(mesh), meshVolume(arrowhead, sides), 1e-5);
        }
    }
    const Mesh fine = revolve(placed(arrowhead, Axis::Y), {Axis::Y, 5000});
    EXPECT_NEAR(enclosedVolume(fine), 2.0 * std::numbers::pi, 1e-3);
}

TEST(Revolve, SelfCrossingAndFoldedProfilesAreRefused) {
    const std::vector<std::pair<std::vector<glm::vec3>, std::string>> cases = {
        // Issue 23's crescent and fold.
        {{{1, 0, 0}, {2, 1, 0}, {2, 0, 0}, {1, 1, 0}},
         "crosses itself: the segment from point 0 (1, 0, 0) to point 1 (2, 1, 0) and the "
         "segment from point 2 (2, 0, 0) to point 3 (1, 1, 0) meet"},
        {{{1, 0, 0}, {1, 1, 0}, {1, 0.5F, 0}}, "folds back on itself at point 1 (1, 1, 0)"},
        // A segment crossing the cap of the first point.
        {{{1, 0, 0}, {1, 1, 0}, {0.5F, -1, 0}}, "the cap from the axis to point 0 (1, 0, 0)"},
        // Touching an earlier segment off the axis is a crossing too.
        {{{0, 0, 0}, {1, 1, 0}, {0, 2, 0}, {2, 1.5F, 0}, {0.5F, 0.5F, 0}, {0, -1, 0}},
         "crosses itself"},
        // A fold along the axis's direction at the top of a part.
        {{{1, 0, 0}, {1, 2, 0}, {1, 1, 0}, {0, 3, 0}}, "folds back on itself at point 1"},
    };
    for (const auto& [profile, expected] : cases) {
        const std::string message = errorOf(profile);
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        EXPECT_THROW(static_cast<void>(revolveTextured(profile, {})), LoadError) << expected;
    }
}

// Points at the same radius and height but turned about the axis are off the plane, not repeats
// to drop: the cube's corners, in their order, about Z (two such points each time) are refused.
TEST(Revolve, PointsRepeatingRadiusAndHeightAtAnotherAngleAreOffThePlane) {
    const std::vector<glm::vec3> corners = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                            {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
    EXPECT_NE(errorOf(corners, {Axis::Z, 8}).find("does not lie in a plane containing the Z axis"),
              std::string::npos)
        << errorOf(corners, {Axis::Z, 8});
    // A point given twice where it is is still a repeat, dropped.
    const Mesh repeated =
        revolve(std::vector<glm::vec3>{{1, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {Axis::Y, 8});
    expectWatertightSolid(repeated, "a repeated point");
}

TEST(Revolve, AProfileMustLieInAPlaneContainingTheAxis) {
    // Issue 23: in the YZ plane, crossing the Y axis; the XY twin is refused the same way.
    const std::vector<glm::vec3> yz = {{0, 0, 1}, {0, 1, 1}, {0, 2, -1}, {0, 3, -1}};
    EXPECT_NE(errorOf(yz).find("both sides of the Y axis in its plane (point 0 (0, 0, 1) and "
                               "point 2 (0, 2, -1))"),
              std::string::npos)
        << errorOf(yz);
    const std::vector<glm::vec3> xy = {{1, 0, 0}, {1, 1, 0}, {-1, 2, 0}, {-1, 3, 0}};
    EXPECT_NE(errorOf(xy).find("both sides of the Y axis"), std::string::npos);
    // On one side in the YZ plane is as good as in the XY plane.
    const Mesh inYz = revolve(std::vector<glm::vec3>{{0, 0, 1}, {0, 1, 1}}, {Axis::Y, 8});
    expectWatertightSolid(inYz, "YZ plane");
    EXPECT_NEAR(enclosedVolume(inYz), 8.0 * std::sin(2.0 * std::numbers::pi / 8.0) / 2.0, 1e-5);
    // Points turned about the axis away from each other: no plane holds them.
    const std::vector<glm::vec3> twisted = {{1, 0, 0.5F}, {0.5F, 1, -0.5F}, {0, 2, 0}};
    EXPECT_NE(errorOf(twisted).find("does not lie in a plane containing the Y axis: point 0 (1, "
                                    "0, 0.5) is 36 degrees off"),
              std::string::npos)
        << errorOf(twisted);
    const std::vector<glm::vec3> quarter = {{-1, 0, 0}, {0, 1, 0.5F}, {-0.5F, 2, 0}};
    EXPECT_NE(errorOf(quarter).find("point 1 (0, 1, 0.5) is 90 degrees off"), std::string::npos)
        << errorOf(quarter);
    // A slip of a few degrees is still the plane.
    const std::vector<glm::vec3> slipped = {{1, 0, 0.1F}, {1, 1, -0.1F}, {0, 2, 0}};
    expectWatertightSolid(revolve(slipped, {Axis::Y, 10}), "slipped");
}

TEST(Revolve, ProfilesThatMakeNoSolidAreClearErrors) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<std::pair<std::vector<glm::vec3>, std::string>> cases = {
        {{}, "at least 2 distinct points; this one has 0"},
        {{{1, 0, 0}}, "at least 2 distinct points; this one has 1"},
        {{{1, 0, 0}, {1, 0, 0}, {1, 0, 0}}, "has 1 (of 3 given)"},
        {{{0, 0, 0}, {0, 1, 0}, {0, 3, 0}}, "every point of the profile lies on the Y axis"},
        {{{1, 0, 0}, {-1, 1, 0}}, "both sides of the Y axis"},
        {{{1, 0, 0}, {nan, 1, 0}}, "point 1 (nan, 1, 0) has a coordinate that is not a finite"},
        {{{1, 0, inf}, {1, 1, 0}}, "point 0 (1, 0, inf)"},
        {{{0, 0, 0}, {1, 0, 0}}, "encloses no volume"},
        {{{0.5F, 1, 0}, {1, 1, 0}, {2, 1, 0}}, "encloses no volume"},
        {{{0.5F, 1, 0}, {1, 1.000001F, 0}, {2, 1, 0}}, "encloses no volume"},
        {{{1, 0, 0}, {1, 1, 0}, {0.5F, 0, 0}}, "same point of the axis"},
        {{{1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {2, 1, 0}, {1, 3, 0}}, "same place twice"},
    };
    for (const auto& [profile, expected] : cases) {
        const std::string message = errorOf(profile);
        EXPECT_NE(message.find("solid of revolution: "), std::string::npos) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << message;
        EXPECT_THROW(static_cast<void>(revolveTextured(profile, {})), LoadError) << expected;
    }
    EXPECT_NE(errorOf(kPawn, {Axis::Y, 2}).find("between 3 and 100000, not 2"), std::string::npos);
    EXPECT_NE(errorOf(kPawn, {Axis::Y, -5}).find("not -5"), std::string::npos);
    EXPECT_NE(errorOf(kPawn, {Axis::Y, 100001}).find("not 100001"), std::string::npos);
    std::vector<glm::vec3> staircase;
    for (int i = 0; i < 600; ++i) {
        staircase.emplace_back(1.0F + 0.001F * static_cast<float>(i), static_cast<float>(i), 0.0F);
    }
    EXPECT_NE(errorOf(staircase, {Axis::Y, 100000}).find("more than the 50000000 allowed"),
              std::string::npos);
    const Mesh most = revolve(std::vector<glm::vec3>{{1, 0, 0}, {1, 0, 1}}, {Axis::Z, 100000});
    EXPECT_EQ(most.vertexCount(), 200002U);
    EXPECT_EQ(most.triangleCount(), 400000U);
    // Long and thin is still a solid: flatness is judged against the part's own extent.
    expectWatertightSolid(revolve(staircase, {Axis::Y, 3}), "staircase");
    const std::vector<glm::vec3> thinDisc = {{1, 0, 0}, {1, 1e-3F, 0}};
    expectWatertightSolid(revolve(thinDisc, {Axis::Y, 3}), "thin disc");
    // The pawn lies on the X axis's positive y side only as a point set in XY: it crosses it.
    EXPECT_NE(errorOf(kPawn, {Axis::X, 8}).find("both sides of the X axis"), std::string::npos);
}

TEST(Revolve, InvariantsHoldForThePawnOnEveryAxisInBothDirections) {
    for (Axis axis : kAxes) {
        const std::vector<glm::vec3> profile = placed(halfPlaneOf(kPawn), axis);
        for (const auto& points : {profile, reversed(profile)}) {
            for (int sides : kSideCounts) {
                const Mesh mesh = revolve(points, {axis, sides});
                EXPECT_EQ(mesh.vertexCount(), static_cast<std::size_t>(11 * sides + 2));
                EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(2 * 11 * sides));
                expectWatertightSolid(mesh, std::string("pawn about ") + axisName(axis) +
                                                " N=" + std::to_string(sides));
            }
        }
    }
}

// Random profiles going up the axis, with ends and middle points on the axis now and then:
// they cannot cross themselves.
std::vector<glm::vec2> randomProfile(std::mt19937& random, bool touchAxis = true) {
    std::uniform_int_distribution<int> count(2, 14);
    std::uniform_real_distribution<float> radius(0.05F, 2.0F);
    std::uniform_real_distribution<float> up(0.05F, 0.5F);
    std::uniform_real_distribution<float> chance(0.0F, 1.0F);
    const int m = count(random);
    std::vector<glm::vec2> points;
    float height = -1.0F;
    for (int i = 0; i < m; ++i) {
        const bool end = i == 0 || i == m - 1;
        const bool onAxis = touchAxis && chance(random) < (end ? 0.3F : 0.08F);
        points.emplace_back(onAxis ? 0.0F : radius(random), height);
        height += up(random);
    }
    return points;
}

// The profile placed for the axis, each point turned about it by its own angle in [-turn, turn]
// on the given side.
std::vector<glm::vec3> turned(const std::vector<glm::vec2>& halfPlane, Axis axis, float side,
                              float turn, std::mt19937& random) {
    std::uniform_real_distribution<float> azimuth(-turn, turn);
    std::vector<glm::vec3> profile;
    for (const glm::vec3& p : placed(halfPlane, axis)) {
        const float a = azimuth(random);
        const float c = std::cos(a) * side;
        const float s = std::sin(a);
        switch (axis) {
            case Axis::X:
                profile.emplace_back(p.x, c * p.y, s * p.y);
                break;
            case Axis::Y:
                profile.emplace_back(c * p.x, p.y, s * p.x);
                break;
            case Axis::Z:
                profile.emplace_back(c * p.x, s * p.x, p.z);
                break;
        }
    }
    return profile;
}

// Turning a point about the axis keeps its distance to it: the half-plane profile, in float.
std::vector<glm::vec2> radiusHeight(const std::vector<glm::vec3>& profile, Axis axis) {
    const int along = axis == Axis::X ? 0 : axis == Axis::Y ? 1 : 2;
    std::vector<glm::vec2> points;
    for (const glm::vec3& p : profile) {
        const double squared = glm::dot(glm::dvec3(p), glm::dvec3(p)) -
                               static_cast<double>(p[along]) * static_cast<double>(p[along]);
        points.emplace_back(static_cast<float>(std::sqrt(std::max(0.0, squared))), p[along]);
    }
    return points;
}

TEST(Revolve, InvariantsHoldForRandomProfiles) {
    std::mt19937 random(20191);
    std::uniform_int_distribution<std::size_t> pick(0, kSideCounts.size() - 1);
    int built = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::vector<glm::vec2> halfPlane = randomProfile(random);
        const Axis axis = kAxes[static_cast<std::size_t>(trial) % kAxes.size()];
        const float side = trial % 2 == 0 ? 1.0F : -1.0F;
        // Within a few degrees of the profile's plane, as a hand-made file may be.
        const std::vector<glm::vec3> profile = turned(halfPlane, axis, side, 0.1F, random);
        const int sides = kSideCounts[pick(random)];
        try {
            const Mesh forward = revolve(profile, {axis, sides});
            const Mesh backward = revolve(reversed(profile), {axis, sides});
            ++built;
            expectWatertightSolid(forward, "random profile " + std::to_string(trial));
            expectWatertightSolid(backward, "reversed random profile " + std::to_string(trial));
            EXPECT_EQ(geometry(forward), geometry(backward)) << trial;
            EXPECT_EQ(testing::inwardParts(forward), 0U) << trial;
            const double expected = meshVolume(radiusHeight(profile, axis), sides);
            EXPECT_NEAR(enclosedVolume(forward), expected, 1e-4 * expected) << trial;
        } catch (const LoadError& error) {
            // Only profiles whose every point is on the axis may be refused here.
            EXPECT_NE(std::string(error.what()).find("every point"), std::string::npos)
                << trial << ": " << error.what();
        }
    }
    EXPECT_GT(built, 275);
}

TEST(Revolve, RandomSelfCrossingProfilesAreRefused) {
    // Up the axis and back down through the same heights but the lowest, outside the way up at
    // the top and inside it lower down: the way down crosses the way up between two heights.
    std::mt19937 random(2323);
    std::uniform_int_distribution<std::size_t> pick(0, kSideCounts.size() - 1);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<glm::vec2> up = randomProfile(random, false);
        while (up.size() < 4) {
            up = randomProfile(random, false);
        }
        std::uniform_int_distribution<std::size_t> switchAt(1, up.size() - 3);
        const std::size_t below = switchAt(random);
        std::vector<glm::vec2> profile = up;
        for (std::size_t k = up.size() - 2; k > 0; --k) {
            const float radius = k > below ? up[k].x + 0.3F : 0.5F * up[k].x;
            profile.emplace_back(radius, up[k].y);
        }
        const Axis axis = kAxes[static_cast<std::size_t>(trial) % kAxes.size()];
        const std::vector<glm::vec3> points = placed(profile, axis);
        const std::string message = errorOf(points, {axis, kSideCounts[pick(random)]});
        EXPECT_NE(message.find("crosses itself"), std::string::npos) << trial << ": " << message;
        EXPECT_NE(errorOf(reversed(points), {axis, 5}).find("crosses itself"), std::string::npos)
            << trial;
    }
}

TEST(Revolve, RandomNestedProfilesMakeOneSolidWithAHollow) {
    // Up the outside from the axis at 0 to the axis at the top, then down the inside to the
    // axis or to a cap: the solid is the region between, by Pappus.
    std::mt19937 random(1509);
    std::uniform_int_distribution<int> count(1, 8);
    std::uniform_real_distribution<float> outer(1.5F, 2.0F);
    std::uniform_real_distribution<float> inner(0.1F, 1.2F);
    std::uniform_real_distribution<float> chance(0.0F, 1.0F);
    std::uniform_int_distribution<std::size_t> pick(0, kSideCounts.size() - 1);
    for (int trial = 0; trial < 200; ++trial) {
        const float top = 3.0F;
        std::vector<glm::vec2> profile = {{0.0F, 0.0F}};
        std::vector<float> heights(static_cast<std::size_t>(count(random)));
        for (float& h : heights) {
            h = 0.5F + (top - 1.0F) * chance(random);
        }
        heights.push_back(0.5F);
        heights.push_back(top - 0.5F);
        std::sort(heights.begin(), heights.end());
        for (float h : heights) {
            profile.emplace_back(outer(random), h);
        }
        profile.emplace_back(0.0F, top);
        std::vector<float> down(static_cast<std::size_t>(count(random)));
        for (float& h : down) {
            h = 0.7F + (top - 1.4F) * chance(random);
        }
        std::sort(down.begin(), down.end(), std::greater<>());
        for (float h : down) {
            profile.emplace_back(inner(random), h);
        }
        if (chance(random) < 0.5F) {
            profile.emplace_back(0.0F, 0.6F);  // back on the axis, else a cap ends it
        }
        const Axis axis = kAxes[static_cast<std::size_t>(trial) % kAxes.size()];
        const int sides = kSideCounts[pick(random)];
        const std::string what = "nested " + std::to_string(trial);
        for (const auto& points : {profile, reversed(profile)}) {
            const Mesh mesh = revolve(placed(points, axis), {axis, sides});
            expectWatertightSolid(mesh, what);
            EXPECT_EQ(testing::inwardParts(mesh), 1U) << what;
            const double expected = meshVolume(profile, sides);
            EXPECT_NEAR(enclosedVolume(mesh), expected, 1e-4 * expected) << what;
        }
    }
}

TEST(Revolve, RandomProfilesOffThePlaneOfTheAxisAreRefused) {
    std::mt19937 random(777);
    int refused = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<glm::vec2> halfPlane = randomProfile(random, false);
        if (halfPlane.size() < 3) {
            continue;
        }
        const Axis axis = kAxes[static_cast<std::size_t>(trial) % kAxes.size()];
        // Points turned up to 80 degrees each way: some pair is more than 30 degrees apart.
        std::vector<glm::vec3> profile = turned(halfPlane, axis, 1.0F, 1.4F, random);
        const std::vector<glm::vec3> flat = turned(halfPlane, axis, 1.0F, 0.0F, random);
        // Make sure of it: the last point a right angle away from the first.
        const std::size_t last = profile.size() - 1;
        const std::vector<glm::vec3> quarter = turned({halfPlane[last]}, axis, 1.0F, 0.0F, random);
        const int along = axis == Axis::X ? 0 : axis == Axis::Y ? 1 : 2;
        const int first = axis == Axis::X ? 1 : 0;
        const int second = 3 - along - first;
        profile[0] = flat[0];
        profile[last] = quarter[0];
        std::swap(profile[last][first], profile[last][second]);
        const std::string message = errorOf(profile, {axis, 8});
        EXPECT_NE(message.find(std::string("does not lie in a plane containing the ") +
                               axisName(axis) + " axis"),
                  std::string::npos)
            << trial << ": " << message;
        ++refused;
    }
    EXPECT_GT(refused, 150);
}

TEST(RevolutionBuilder, BuildsACapsuleFromCapsRingsAndStitches) {
    RevolutionBuilder lathe(Axis::Z, 4);
    EXPECT_EQ(lathe.sides(), 4);
    const RevolutionBuilder::Ring south = lathe.addCapVertex(-2.0F);
    const RevolutionBuilder::Ring low = lathe.addRing(1.0F, -1.0F);
    const RevolutionBuilder::Ring high = lathe.addRing(1.0F, 1.0F);
    const RevolutionBuilder::Ring north = lathe.addCapVertex(2.0F);
    EXPECT_EQ(low.first, 1U);
    EXPECT_EQ(low.count, 4U);
    EXPECT_TRUE(north.onAxis);
    lathe.stitch(south, north);  // nothing between two points of the axis
    lathe.stitch(south, low);
    lathe.stitch(low, high);
    lathe.stitch(high, north);
    const Mesh capsule = std::move(lathe).finish();
    EXPECT_EQ(capsule.vertexCount(), 10U);
    EXPECT_EQ(capsule.triangleCount(), 16U);
    EXPECT_EQ(capsule.positions[1], glm::vec3(1, 0, -1));  // angle 0 on +x, turning towards +y
    EXPECT_NEAR(glm::distance(capsule.positions[2], glm::vec3(0, 1, -1)), 0.0F, 1e-6F);
    expectWatertightSolid(capsule, "capsule");
    EXPECT_THROW(RevolutionBuilder(Axis::Y, 2), LoadError);
}

TEST(RevolutionBuilder, TexturedRingsHaveASeamAndCapsOneVertexPerWedge) {
    RevolutionBuilder lathe(Axis::X, 5, RevolutionBuilder::Style::Textured);
    const RevolutionBuilder::Ring pole = lathe.addCapVertex(-1.0F, {1.0F, {0.0F, -1.0F}});
    const RevolutionBuilder::Ring ring = lathe.addRing(1.0F, 0.0F, {0.5F, {1.0F, 0.0F}});
    EXPECT_EQ(pole.count, 5U);
    EXPECT_EQ(ring.count, 6U);
    lathe.stitch(pole, ring);
    const Mesh mesh = std::move(lathe).finish();
    EXPECT_EQ(mesh.triangleCount(), 5U);
    EXPECT_EQ(mesh.normals[0], glm::vec3(-1, 0, 0));
    EXPECT_EQ(mesh.texcoords[5], glm::vec2(0.0F, 0.5F));
    EXPECT_EQ(mesh.texcoords[10], glm::vec2(1.0F, 0.5F));
    EXPECT_EQ(mesh.positions[5], mesh.positions[10]);
    EXPECT_EQ(mesh.normals[5], glm::vec3(0, 1, 0));  // angle 0 is +y for the X axis
}

TEST(RevolveTextured, SeamColumnIsDuplicatedWithUZeroAndOne) {
    const int sides = 6;
    const Mesh mesh =
        revolveTextured(std::vector<glm::vec3>{{1, -1, 0}, {1, 1, 0}}, {Axis::Y, sides});
    // Two discs (centre + sides + 1) and two side rings (sides + 1).
    ASSERT_EQ(mesh.vertexCount(), static_cast<std::size_t>(4 * sides + 6));
    EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(4 * sides));
    EXPECT_EQ(describeInvalidMesh(mesh), "");
    ASSERT_TRUE(mesh.hasTexcoords());
    ASSERT_TRUE(mesh.hasNormals());
    // The side rings follow the bottom disc.
    for (unsigned ring : {static_cast<unsigned>(sides + 2), static_cast<unsigned>(2 * sides + 3)}) {
        EXPECT_EQ(mesh.positions[ring], mesh.positions[ring + sides]);
        EXPECT_EQ(mesh.texcoords[ring].x, 0.0F);
        EXPECT_EQ(mesh.texcoords[ring + sides].x, 1.0F);
        EXPECT_EQ(mesh.normals[ring], mesh.normals[ring + sides]);
    }
    EXPECT_EQ(mesh.texcoords[sides + 2].y, 0.0F);      // bottom of the side
    EXPECT_EQ(mesh.texcoords[2 * sides + 3].y, 1.0F);  // top
}

TEST(RevolveTextured, VRunsByArcLengthFromTheBottomAndPolesHaveAVertexPerWedge) {
    const int sides = 8;
    // Both ends on the axis; lengths 1, 2, 1 along the profile.
    const std::vector<glm::vec3> profile = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0}};
    for (const auto& points : {profile, reversed(profile)}) {
        const Mesh mesh = revolveTextured(points, {Axis::Y, sides});
        ASSERT_EQ(mesh.vertexCount(), static_cast<std::size_t>(2 * sides + 2 * (sides + 1)));
        EXPECT_EQ(mesh.triangleCount(), static_cast<std::size_t>(4 * sides));
        EXPECT_GT(enclosedVolume(mesh), 0.0);
        for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
            const glm::vec3& p = mesh.positions[i];
            const float expectedV = p.y == 0.0F ? (p.x == 0.0F && p.z == 0.0F ? 0.0F : 0.25F)
                                                : (p.x == 0.0F && p.z == 0.0F ? 1.0F : 0.75F);
            EXPECT_FLOAT_EQ(mesh.texcoords[i].y, expectedV) << i;
            EXPECT_NEAR(glm::length(mesh.normals[i]), 1.0F, 1e-5F) << i;
        }
        // Poles face along the axis, each pole vertex at the middle of its wedge in u.
        for (int j = 0; j < sides; ++j) {
            EXPECT_EQ(mesh.normals[static_cast<std::size_t>(j)], glm::vec3(0, -1, 0));
            EXPECT_EQ(mesh.normals[mesh.vertexCount() - 1 - static_cast<std::size_t>(j)],
                      glm::vec3(0, 1, 0));
        }
        EXPECT_FLOAT_EQ(mesh.texcoords[0].x, 0.5F / sides);
        EXPECT_FLOAT_EQ(mesh.texcoords[sides - 1].x, 1.0F - 0.5F / sides);
    }
}

TEST(RevolveTextured, PartsMeetingOnTheAxisEachGetPolesAndVAcrossTheWholeProfile) {
    const int sides = 5;
    const std::vector<glm::vec3> hourglass = {{-1, 0, 0}, {0, 1, 0}, {-1, 2, 0}};
    const Mesh mesh = revolveTextured(hourglass, {Axis::Y, sides});
    EXPECT_EQ(describeInvalidMesh(mesh), "");
    // Per part: a disc (centre + sides + 1), a side ring (sides + 1), a pole (sides).
    EXPECT_EQ(mesh.vertexCount(), static_cast<std::size_t>(2 * (1 + 3 * sides + 2)));
    EXPECT_GT(enclosedVolume(mesh), 0.0);
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const bool onAxis = p.x == 0.0F && p.z == 0.0F;
        if (onAxis && p.y == 1.0F) {
            EXPECT_FLOAT_EQ(mesh.texcoords[i].y, 0.5F);  // the waist: half-way along
        }
        if (!onAxis && mesh.normals[i].y == 0.0F) {
            ADD_FAILURE() << "side normal without slope at " << i;
        }
    }
}

TEST(RevolveTextured, VIsMonotoneAlongThePawnAndNormalsFaceOutward) {
    for (Axis axis : kAxes) {
        const std::vector<glm::vec3> profile = placed(halfPlaneOf(kPawn), axis);
        for (const auto& points : {profile, reversed(profile)}) {
            const Mesh mesh = revolveTextured(points, {axis, 16});
            EXPECT_EQ(describeInvalidMesh(mesh), "");
            EXPECT_GT(enclosedVolume(mesh), 0.0);
            const int along = axis == Axis::X ? 0 : axis == Axis::Y ? 1 : 2;
            // Along the side rings (after the bottom disc) v rises strictly.
            const std::size_t firstRing = 1 + 17;
            float previous = -1.0F;
            for (std::size_t k = 0; k < kPawn.size(); ++k) {
                const std::size_t vertex = firstRing + k * 17;
                const float v = mesh.texcoords[vertex].y;
                EXPECT_GT(v, previous);
                EXPECT_GE(v, 0.0F);
                EXPECT_LE(v, 1.0F);
                previous = v;
                EXPECT_FLOAT_EQ(mesh.positions[vertex][along], kPawn[k].y);
            }
            for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
                const glm::uvec3& tri = mesh.triangles[t];
                const glm::vec3 a = mesh.positions[tri.x];
                const glm::vec3 face =
                    glm::cross(mesh.positions[tri.y] - a, mesh.positions[tri.z] - a);
                for (int c = 0; c < 3; ++c) {
                    // Smooth normals may lean but never point into the solid's side.
                    EXPECT_GT(glm::dot(face, mesh.normals[tri[c]]), 0.0F) << t;
                }
            }
        }
    }
}

}  // namespace revolution_test
}  // namespace igstudio
