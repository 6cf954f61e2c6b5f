#include "scene/crane/crane.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <set>
#include <sstream>

#include "core/primitives.hpp"

namespace igstudio {
namespace crane_test {

// The exact box of the crane's current pose: every vertex of every part where it is drawn.
Bounds poseBounds(const Crane& crane) {
    std::vector<DrawItem> items;
    crane.appendDrawItems(items);
    Bounds bounds;
    for (const DrawItem& item : items) {
        for (const glm::vec3& position : item.mesh->positions) {
            bounds.extend(glm::vec3(item.model * glm::vec4(position, 1.0F)));
        }
    }
    return bounds;
}

constexpr int kSlewing = 0;
constexpr int kTrolley = 1;
constexpr int kHook = 2;

// Heights of the crane's frames above the ground, as documented in docs/hierarchical-model.md.
constexpr float kMastTop = 2.12F;
constexpr float kJibFrame = 2.18F;
constexpr float kFoundationTop = 0.12F;

PrimitiveMeshes cubeOnlyMeshes() {
    return {std::make_shared<const Mesh>(makeCube()), nullptr, nullptr, nullptr};
}

glm::vec3 apply(const glm::mat4& matrix, glm::vec3 point) {
    return glm::vec3(matrix * glm::vec4(point, 1.0F));
}

glm::mat4 nodeMatrix(const Crane& crane, std::string_view name) {
    const std::optional<glm::mat4> matrix = crane.worldMatrix(name);
    EXPECT_TRUE(matrix.has_value()) << name;
    return matrix.value_or(glm::mat4(1.0F));
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5F) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(Crane, HasAtLeastFiveLevelsAndThreeDofsOfBothKinds) {
    const Crane crane(cubeOnlyMeshes());
    EXPECT_GE(graphDepth(crane.root()), 5U);
    EXPECT_EQ(graphDepth(crane.root()), 9U);  // as docs/hierarchical-model.md says
    ASSERT_GE(Crane::kDofCount, 3);
    ASSERT_EQ(crane.dofs().size(), static_cast<std::size_t>(Crane::kDofCount));
    std::set<DofKind> kinds;
    for (const Dof& dof : crane.dofs()) {
        kinds.insert(dof.kind());
    }
    EXPECT_EQ(kinds.size(), 2U);
    EXPECT_EQ(crane.dof(kSlewing).kind(), DofKind::rotation);
    EXPECT_TRUE(crane.dof(kSlewing).wraps());
    EXPECT_EQ(crane.dof(kTrolley).kind(), DofKind::translation);
    EXPECT_EQ(crane.dof(kHook).kind(), DofKind::translation);
}

TEST(Crane, DofIndexOutOfRangeThrows) {
    Crane crane(cubeOnlyMeshes());
    EXPECT_THROW((void)crane.dof(-1), std::out_of_range);
    EXPECT_THROW((void)crane.dof(Crane::kDofCount), std::out_of_range);
}

TEST(Crane, EachStepMovesExactlyItsDof) {
    for (int index = 0; index < Crane::kDofCount; ++index) {
        for (const bool up : {true, false}) {
            Crane crane(cubeOnlyMeshes());
            std::vector<double> before;
            for (const Dof& dof : crane.dofs()) {
                before.push_back(dof.value());
            }
            up ? crane.dof(index).stepUp() : crane.dof(index).stepDown();
            for (int other = 0; other < Crane::kDofCount; ++other) {
                const double moved = crane.dof(other).value() - before[other];
                if (other == index) {
                    EXPECT_NEAR(moved, up ? crane.dof(index).step() : -crane.dof(index).step(),
                                1e-9);
                } else {
                    EXPECT_EQ(moved, 0.0);
                }
            }
        }
    }
}

TEST(Crane, StepsRespectThePhysicalLimits) {
    Crane crane(cubeOnlyMeshes());
    for (int i = 0; i < 1000; ++i) {
        crane.dof(kTrolley).stepUp();
        crane.dof(kHook).stepDown();
    }
    // Trolley at the jib tip, hook at its lowest.
    crane.dof(kSlewing).setValue(0.0);
    const float trolleyFront = apply(nodeMatrix(crane, "trolley body"), {1, 0, 0}).x;
    const float jibEnd = apply(nodeMatrix(crane, "jib tip"), {-1, 0, 0}).x;
    EXPECT_LE(trolleyFront, jibEnd);
    EXPECT_NEAR(crane.dof(kTrolley).value(), crane.dof(kTrolley).max(), 1e-12);
    const float hookBottom = nodeMatrix(crane, "hook block")[3].y;
    EXPECT_GT(hookBottom, Crane::kGroundY + kFoundationTop);
    EXPECT_NEAR(hookBottom, Crane::kGroundY + crane.dof(kHook).min(), 1e-5);

    for (int i = 0; i < 1000; ++i) {
        crane.dof(kTrolley).stepDown();
        crane.dof(kHook).stepUp();
    }
    // Trolley by the cab, hook just under the trolley with some cable left.
    const float trolleyBack = apply(nodeMatrix(crane, "trolley body"), {-1, 0, 0}).x;
    const float cabFront = apply(nodeMatrix(crane, "cab body"), {1, 0, 0}).x;
    EXPECT_GT(trolleyBack, cabFront);
    const float hookTop = apply(nodeMatrix(crane, "sheave block"), {0, 1, 0}).y;
    const float trolleyBottom = apply(nodeMatrix(crane, "trolley body"), {0, -1, 0}).y;
    EXPECT_LT(hookTop, trolleyBottom);
}

TEST(Crane, SlewingWrapsAroundAFullTurn) {
    Crane crane(cubeOnlyMeshes());
    crane.dof(kSlewing).setValue(357.0);
    crane.dof(kSlewing).stepUp();
    EXPECT_NEAR(crane.dof(kSlewing).value(), 2.0, 1e-9);
}

TEST(Crane, SpeedsNeverGoBelowZero) {
    Crane crane(cubeOnlyMeshes());
    for (int index = 0; index < Crane::kDofCount; ++index) {
        for (int i = 0; i < 100; ++i) {
            crane.dof(index).speedDown();
        }
        EXPECT_EQ(crane.dof(index).speed(), 0.0);
        crane.dof(index).speedUp();
        EXPECT_GT(crane.dof(index).speed(), 0.0);
    }
}

TEST(Crane, HookWorldMatrixMatchesTheHandComputedChain) {
    Crane crane(cubeOnlyMeshes());
    crane.dof(kSlewing).setValue(90.0);
    crane.dof(kTrolley).setValue(1.0);
    crane.dof(kHook).setValue(0.5);
    // ground, up the mast, slew, up to the jib, along the jib, down to the hook
    glm::mat4 expected = glm::translate(glm::mat4(1.0F), {0, Crane::kGroundY + kMastTop, 0});
    expected = glm::rotate(expected, glm::radians(90.0F), {0, 1, 0});
    expected = glm::translate(expected, {1.0F, kJibFrame - kMastTop, 0});
    expected = glm::translate(expected, {0, 0.5F - kJibFrame, 0});
    const glm::mat4 hook = nodeMatrix(crane, "hook block");
    for (int column = 0; column < 4; ++column) {
        for (int row = 0; row < 4; ++row) {
            EXPECT_NEAR(hook[column][row], expected[column][row], 1e-5F);
        }
    }
    // Slewing +90 degrees about y turns the jib from +x to -z.
    expectNear(apply(hook, {0, 0, 0}), {0, Crane::kGroundY + 0.5F, -1});
}

TEST(Crane, TrolleyAndSlewingWorldPositions) {
    Crane crane(cubeOnlyMeshes());
    crane.dof(kSlewing).setValue(180.0);
    crane.dof(kTrolley).setValue(0.8);
    expectNear(apply(nodeMatrix(crane, "trolley"), {0, 0, 0}),
               {-0.8F, Crane::kGroundY + kJibFrame, 0});
    expectNear(apply(nodeMatrix(crane, "slewing unit"), {0, 0, 0}),
               {0, Crane::kGroundY + kMastTop, 0});
    expectNear(apply(nodeMatrix(crane, "slewing unit"), {1, 0, 0}),
               {-1, Crane::kGroundY + kMastTop, 0});
}

TEST(Crane, TheCableSpansExactlyFromTrolleyToHook) {
    Crane crane(cubeOnlyMeshes());
    for (const double height : {crane.dof(kHook).min(), 0.7, 1.3, crane.dof(kHook).max()}) {
        crane.dof(kHook).setValue(height);
        const glm::mat4 cable = nodeMatrix(crane, "cable");
        expectNear(apply(cable, {0, 1, 0}), apply(nodeMatrix(crane, "trolley body"), {0, -1, 0}));
        expectNear(apply(cable, {0, -1, 0}), apply(nodeMatrix(crane, "sheave block"), {0, 1, 0}));
    }
}

TEST(Crane, EveryPoseFitsTheViewingBox) {
    Crane crane(makePrimitiveMeshes(12));
    for (const double yaw : {0.0, 30.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0}) {
        for (const bool far : {false, true}) {
            crane.dof(kSlewing).setValue(yaw);
            crane.dof(kTrolley).setValue(far ? 10.0 : 0.0);
            crane.dof(kHook).setValue(far ? 0.0 : 10.0);
            const Bounds bounds = poseBounds(crane);
            ASSERT_FALSE(bounds.empty);
            for (int axis = 0; axis < 3; ++axis) {
                EXPECT_GE(bounds.min[axis], -1.5F) << yaw;
                EXPECT_LE(bounds.max[axis], 1.5F) << yaw;
            }
            EXPECT_NEAR(bounds.min.y, Crane::kGroundY, 1e-5F);
        }
    }
}

TEST(Crane, TheEnvelopeHoldsEveryPoseAndFitsTheViewingBox) {
    Crane crane(makePrimitiveMeshes(12));
    const Bounds envelope = crane.envelope();
    ASSERT_FALSE(envelope.empty);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(envelope.min[axis], -1.5F);
        EXPECT_LE(envelope.max[axis], 1.5F);
    }
    for (const double yaw : {0.0, 17.0, 45.0, 123.0, 200.0, 290.0}) {
        for (const double travel : {0.0, 0.5, 0.9, 10.0}) {
            for (const double hook : {0.0, 1.0, 10.0}) {
                crane.dof(kSlewing).setValue(yaw);
                crane.dof(kTrolley).setValue(travel);
                crane.dof(kHook).setValue(hook);
                const Bounds pose = poseBounds(crane);
                for (int axis = 0; axis < 3; ++axis) {
                    EXPECT_GE(pose.min[axis], envelope.min[axis] - 1e-5F);
                    EXPECT_LE(pose.max[axis], envelope.max[axis] + 1e-5F);
                }
            }
        }
    }
    EXPECT_EQ(crane.envelope().min, envelope.min);  // does not depend on the pose
}

TEST(Crane, DrawItemsShareTheGivenMeshesAndHaveValidColours) {
    const PrimitiveMeshes meshes = cubeOnlyMeshes();
    const Crane crane(meshes);
    std::vector<DrawItem> items;
    crane.appendDrawItems(items);
    EXPECT_GT(items.size(), 100U);
    for (const DrawItem& item : items) {
        EXPECT_EQ(item.mesh, meshes.cube);
        EXPECT_EQ(item.pickObject, 0U);
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(item.colour[c], 0.0F);
            EXPECT_LE(item.colour[c], 1.0F);
        }
    }
}

// Back-face culling and outward normals rely on no instance being mirrored, in any pose.
TEST(Crane, NoInstanceIsMirroredOrDegenerate) {
    Crane crane(cubeOnlyMeshes());
    for (const double hook : {0.0, 1.0, 10.0}) {
        crane.dof(kHook).setValue(hook);
        std::vector<DrawItem> items;
        crane.appendDrawItems(items);
        for (const DrawItem& item : items) {
            EXPECT_GT(glm::determinant(glm::mat3(item.model)), 1e-9F);
        }
    }
}

TEST(Crane, UsesEachPrimitiveItIsGiven) {
    const PrimitiveMeshes meshes{std::make_shared<const Mesh>(makeCube()),
                                 std::make_shared<const Mesh>(makeCube()),
                                 std::make_shared<const Mesh>(makeTetrahedron()),
                                 std::make_shared<const Mesh>(makeTetrahedron())};
    const Crane crane(meshes);
    std::vector<DrawItem> items;
    crane.appendDrawItems(items);
    std::set<const Mesh*> used;
    for (const DrawItem& item : items) {
        used.insert(item.mesh.get());
    }
    EXPECT_EQ(used, (std::set<const Mesh*>{meshes.cube.get(), meshes.cylinder.get(),
                                           meshes.cone.get(), meshes.sphere.get()}));
}

TEST(Crane, TheStandardMeshesAreNamedInTheGraph) {
    const Crane crane(makePrimitiveMeshes(8));
    const std::string dot = crane.toDot();
    for (const char* mesh : {"mesh: cube", "mesh: cylinder", "mesh: cone", "mesh: sphere"}) {
        EXPECT_NE(dot.find(mesh), std::string::npos) << mesh;
    }
}

TEST(Crane, WithoutCylindersItFallsBackToCubesAndSaysSo) {
    const Crane crane(cubeOnlyMeshes());
    const std::string dot = crane.toDot();
    EXPECT_EQ(dot.find("mesh: cylinder"), std::string::npos);
    EXPECT_NE(dot.find("mesh: cube"), std::string::npos);
}

TEST(Crane, ParentMatrixAppliesToEveryItem) {
    const Crane crane(cubeOnlyMeshes());
    std::vector<DrawItem> plain;
    std::vector<DrawItem> moved;
    const glm::mat4 parent = glm::translate(glm::mat4(1.0F), {3, 0, 0});
    crane.appendDrawItems(plain);
    crane.appendDrawItems(moved, parent);
    ASSERT_EQ(plain.size(), moved.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
        const glm::mat4 expected = parent * plain[i].model;
        for (int column = 0; column < 4; ++column) {
            for (int row = 0; row < 4; ++row) {
                EXPECT_NEAR(moved[i].model[column][row], expected[column][row], 1e-5F);
            }
        }
    }
}

TEST(Crane, AnimationIsTimeBasedAndReproducible) {
    Crane halves(cubeOnlyMeshes());
    Crane whole = halves;
    halves.advance(0.5);
    halves.advance(0.5);
    whole.advance(1.0);
    for (int index = 0; index < Crane::kDofCount; ++index) {
        EXPECT_NEAR(halves.dof(index).value(), whole.dof(index).value(), 1e-9);
    }
    Crane frames(cubeOnlyMeshes());
    Crane jump = frames;
    for (int i = 0; i < 1200; ++i) {
        frames.advance(1.0 / 60.0);
    }
    jump.advance(20.0);
    for (int index = 0; index < Crane::kDofCount; ++index) {
        EXPECT_NEAR(frames.dof(index).value(), jump.dof(index).value(), 1e-9);
    }
}

TEST(Crane, AnimationTurnsBackAtTheEndOfTheJib) {
    Crane crane(cubeOnlyMeshes());
    Dof& trolley = crane.dof(kTrolley);
    trolley.setValue(trolley.max() - 0.1);
    trolley.setSpeed(0.5);
    crane.advance(1.0);  // 0.1 out to the tip, 0.4 back
    EXPECT_NEAR(trolley.value(), trolley.max() - 0.4, 1e-9);
    EXPECT_EQ(trolley.direction(), -1);
}

TEST(Crane, ADayOfAnimationStaysBoundedAndFinite) {
    Crane crane(cubeOnlyMeshes());
    for (int index = 0; index < Crane::kDofCount; ++index) {
        crane.dof(index).setSpeed(crane.dof(index).maxSpeed());
    }
    crane.advance(86400.0);
    for (int i = 0; i < 3000; ++i) {
        crane.advance(1.0 / 60.0);
        for (const Dof& dof : crane.dofs()) {
            ASSERT_TRUE(std::isfinite(dof.value()));
            ASSERT_GE(dof.value(), dof.min());
            ASSERT_LE(dof.value(), dof.max());
        }
    }
    const Bounds bounds = poseBounds(crane);
    EXPECT_TRUE(std::isfinite(bounds.radius()));
    EXPECT_LE(bounds.max.x, 1.5F);
}

TEST(Crane, CopiesHaveTheirOwnDofs) {
    Crane original(cubeOnlyMeshes());
    const double value = original.dof(kTrolley).value();
    Crane copy = original;
    copy.dof(kTrolley).stepUp();
    EXPECT_EQ(original.dof(kTrolley).value(), value);
    copy.reset();
    EXPECT_EQ(copy.dof(kTrolley).value(), value);
}

TEST(Crane, DotShowsTheLiveValuesAndIsDeterministic) {
    Crane crane(cubeOnlyMeshes());
    crane.dof(kSlewing).setValue(45.0);
    crane.dof(kHook).setValue(0.75);
    const std::string dot = crane.toDot();
    EXPECT_EQ(dot, crane.toDot());
    EXPECT_NE(dot.find("slewing = 45°"), std::string::npos);
    EXPECT_NE(dot.find("hook height = 0.75"), std::string::npos);
}

TEST(Crane, DotDescribesEveryNodeAndEveryDof) {
    const Crane crane(cubeOnlyMeshes());
    const std::string dot = crane.toDot();
    for (const SceneNode* node : distinctNodes(crane.root())) {
        EXPECT_NE(dot.find("<b>" + node->name + "</b>"), std::string::npos) << node->name;
    }
    EXPECT_NE(dot.find("DOF 1 rotation"), std::string::npos);
    EXPECT_NE(dot.find("DOF 2 translation"), std::string::npos);
    EXPECT_NE(dot.find("DOF 3 translation"), std::string::npos);
    EXPECT_NE(dot.find("[DOF 1 rotation slewing]"), std::string::npos);
    EXPECT_NE(dot.find("[DOF 2 translation trolley travel]"), std::string::npos);
    EXPECT_NE(dot.find("[DOF 3 translation hook height]"), std::string::npos);
}

// docs/crane-graph.{dot,svg,pdf} are made by `igstudio graph` from this same model; the DOT
// text is committed too so that a change to the model that is not regenerated fails here.
TEST(Crane, TheCommittedGraphIsTheModelsGraph) {
    const std::filesystem::path committed =
        std::filesystem::path(IGSTUDIO_SOURCE_DIR) / "docs/crane-graph.dot";
    std::ifstream file(committed, std::ios::binary);
    ASSERT_TRUE(file) << committed;
    std::ostringstream text;
    text << file.rdbuf();
    EXPECT_EQ(text.str(), Crane(makePrimitiveMeshes()).toDot())
        << "regenerate: igstudio graph -o docs/crane-graph.dot (and .svg, .pdf)";
}

}  // namespace crane_test
}  // namespace igstudio
