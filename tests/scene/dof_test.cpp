#include "scene/dof.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace igstudio {
namespace {

DofSpec pingPongSpec() {
    return {.name = "travel",
            .kind = DofKind::translation,
            .atLimit = DofLimit::pingPong,
            .min = 0.0,
            .max = 1.0,
            .initial = 0.8,
            .step = 0.1,
            .speed = 0.5,
            .speedStep = 0.25,
            .maxSpeed = 2.0};
}

DofSpec wrapSpec() {
    return {.name = "yaw",
            .kind = DofKind::rotation,
            .atLimit = DofLimit::wrap,
            .min = 0.0,
            .max = 360.0,
            .initial = 300.0,
            .step = 5.0,
            .speed = 90.0,
            .speedStep = 10.0,
            .maxSpeed = 720.0};
}

TEST(Dof, StartsAtItsInitialValueAndSpeed) {
    const Dof dof(pingPongSpec());
    EXPECT_EQ(dof.name(), "travel");
    EXPECT_EQ(dof.kind(), DofKind::translation);
    EXPECT_DOUBLE_EQ(dof.value(), 0.8);
    EXPECT_DOUBLE_EQ(dof.speed(), 0.5);
    EXPECT_EQ(dof.direction(), 1);
    EXPECT_FALSE(dof.wraps());
}

TEST(Dof, InitialValueOutsideTheLimitsIsClamped) {
    DofSpec spec = pingPongSpec();
    spec.initial = 7.0;
    EXPECT_DOUBLE_EQ(Dof(spec).value(), 1.0);
}

TEST(Dof, StepsClampAtTheLimitsOfAPingPongDof) {
    Dof dof(pingPongSpec());
    dof.stepUp();
    EXPECT_NEAR(dof.value(), 0.9, 1e-12);
    dof.stepUp();
    dof.stepUp();
    EXPECT_DOUBLE_EQ(dof.value(), 1.0);
    for (int i = 0; i < 30; ++i) {
        dof.stepDown();
    }
    EXPECT_DOUBLE_EQ(dof.value(), 0.0);
}

TEST(Dof, StepsWrapAnAngle) {
    Dof dof(wrapSpec());
    dof.setValue(355.0);
    dof.stepUp();
    EXPECT_NEAR(dof.value(), 0.0, 1e-12);
    dof.stepDown();
    EXPECT_NEAR(dof.value(), 355.0, 1e-12);
    dof.setValue(-725.0);
    EXPECT_NEAR(dof.value(), 355.0, 1e-9);
    dof.setValue(360.0);
    EXPECT_DOUBLE_EQ(dof.value(), 0.0);
}

TEST(Dof, NonFiniteInputsAreIgnoredOrClamped) {
    Dof dof(wrapSpec());
    dof.setValue(std::numeric_limits<double>::quiet_NaN());
    EXPECT_DOUBLE_EQ(dof.value(), 300.0);
    dof.setSpeed(std::numeric_limits<double>::quiet_NaN());
    EXPECT_DOUBLE_EQ(dof.speed(), 90.0);
    dof.setValue(std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(dof.value(), 300.0);
    Dof travel(pingPongSpec());
    travel.setValue(std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(travel.value(), 1.0);
    travel.setValue(-std::numeric_limits<double>::infinity());
    EXPECT_DOUBLE_EQ(travel.value(), 0.0);
    dof.advance(std::numeric_limits<double>::quiet_NaN());
    dof.advance(std::numeric_limits<double>::infinity());
    dof.advance(-1.0);
    EXPECT_TRUE(std::isfinite(dof.value()));
}

TEST(Dof, SpeedNeverGoesBelowZeroNorAboveItsMaximum) {
    Dof dof(pingPongSpec());
    dof.speedDown();
    EXPECT_DOUBLE_EQ(dof.speed(), 0.25);
    dof.speedDown();
    dof.speedDown();
    dof.speedDown();
    EXPECT_DOUBLE_EQ(dof.speed(), 0.0);
    for (int i = 0; i < 100; ++i) {
        dof.speedUp();
    }
    EXPECT_DOUBLE_EQ(dof.speed(), 2.0);
}

TEST(Dof, ZeroSpeedDoesNotMove) {
    Dof dof(pingPongSpec());
    dof.setSpeed(0.0);
    dof.advance(1000.0);
    EXPECT_DOUBLE_EQ(dof.value(), 0.8);
}

TEST(Dof, PingPongTurnsBackAtTheMaximum) {
    Dof dof(pingPongSpec());
    dof.advance(1.0);  // 0.8 -> 1.0 in 0.4 s, then 0.3 back down
    EXPECT_NEAR(dof.value(), 0.7, 1e-12);
    EXPECT_EQ(dof.direction(), -1);
}

TEST(Dof, PingPongTurnsBackAtTheMinimum) {
    Dof dof(pingPongSpec());
    dof.advance(1.0);
    dof.advance(2.0);  // 0.7 down to 0 in 1.4 s, then 0.3 back up
    EXPECT_NEAR(dof.value(), 0.3, 1e-12);
    EXPECT_EQ(dof.direction(), 1);
}

TEST(Dof, PingPongNeverSticksAtALimit) {
    Dof dof(pingPongSpec());
    dof.setValue(1.0);
    dof.advance(0.2);
    EXPECT_NEAR(dof.value(), 0.9, 1e-12);
}

TEST(Dof, AnAngleWrapsAroundDuringAnimation) {
    Dof dof(wrapSpec());
    dof.advance(1.0);
    EXPECT_NEAR(dof.value(), 30.0, 1e-9);
    EXPECT_EQ(dof.direction(), 1);
}

TEST(Dof, TwoHalfStepsEqualOneWholeStepAcrossLimits) {
    for (const DofSpec& spec : {pingPongSpec(), wrapSpec()}) {
        for (const double speed : {0.0, 0.1, 0.5, 1.3, 2.0}) {
            for (const double start : {0.0, 0.35, 0.8, 1.0}) {
                Dof halves(spec);
                halves.setValue(spec.min + start * (spec.max - spec.min));
                halves.setSpeed(speed * (spec.maxSpeed / 2.0));
                Dof whole = halves;
                halves.advance(0.5);
                halves.advance(0.5);
                whole.advance(1.0);
                EXPECT_NEAR(halves.value(), whole.value(), 1e-9) << spec.name << " " << speed;
                // Direction may differ only when both stand exactly on a limit.
                if (halves.direction() != whole.direction()) {
                    EXPECT_TRUE(std::abs(whole.value() - spec.min) < 1e-9 ||
                                std::abs(whole.value() - spec.max) < 1e-9);
                }
            }
        }
    }
}

TEST(Dof, ManySmallStepsEqualOneLargeStep) {
    Dof small(pingPongSpec());
    Dof large = small;
    for (int i = 0; i < 600; ++i) {
        small.advance(1.0 / 60.0);
    }
    large.advance(10.0);
    EXPECT_NEAR(small.value(), large.value(), 1e-9);
    EXPECT_EQ(small.direction(), large.direction());
}

TEST(Dof, ADayOfAnimationStaysBoundedAndFinite) {
    for (const DofSpec& spec : {pingPongSpec(), wrapSpec()}) {
        Dof dof(spec);
        dof.setSpeed(spec.maxSpeed);
        dof.advance(86400.0);
        for (int i = 0; i < 5000; ++i) {
            dof.advance(1.0 / 60.0);
            ASSERT_TRUE(std::isfinite(dof.value()));
            ASSERT_GE(dof.value(), spec.min);
            ASSERT_LE(dof.value(), spec.max);
            if (dof.wraps()) {
                ASSERT_LT(dof.value(), spec.max);
            }
        }
    }
}

TEST(Dof, TimesWhoseDistanceOverflowsStillLandOnTheCycle) {
    for (DofSpec spec : {pingPongSpec(), wrapSpec()}) {
        spec.speed = spec.maxSpeed;
        for (double seconds : {2e307, 1e308, std::numeric_limits<double>::max()}) {
            Dof dof(spec);
            dof.advance(seconds);
            EXPECT_TRUE(std::isfinite(dof.value())) << spec.name << " " << seconds;
            EXPECT_GE(dof.value(), dof.min());
            EXPECT_LE(dof.value(), dof.max());
        }
    }
}

TEST(Dof, ADegenerateRangeStaysPut) {
    DofSpec spec = pingPongSpec();
    spec.min = 0.5;
    spec.max = 0.5;
    Dof dof(spec);
    dof.advance(3.0);
    dof.stepUp();
    EXPECT_DOUBLE_EQ(dof.value(), 0.5);
}

TEST(Dof, ResetRestoresValueSpeedAndDirection) {
    Dof dof(pingPongSpec());
    dof.advance(1.0);
    dof.speedUp();
    dof.reset();
    EXPECT_DOUBLE_EQ(dof.value(), 0.8);
    EXPECT_DOUBLE_EQ(dof.speed(), 0.5);
    EXPECT_EQ(dof.direction(), 1);
}

TEST(Dof, KindNames) {
    EXPECT_STREQ(toString(DofKind::rotation), "rotation");
    EXPECT_STREQ(toString(DofKind::translation), "translation");
}

}  // namespace
}  // namespace igstudio
