#pragma once

#include <string>

namespace igstudio {

enum class DofKind { rotation, translation };

// What animation does when the value reaches a limit.
enum class DofLimit {
    wrap,      // an angle: max is the same pose as min, so it carries on from min
    pingPong,  // turns back and travels the other way
};

// Everything that defines a degree of freedom, in its own units (degrees for rotations, model
// units for translations; speeds and steps per second and per key press).
struct DofSpec {
    std::string name;
    DofKind kind = DofKind::rotation;
    DofLimit atLimit = DofLimit::pingPong;
    double min = 0.0;
    double max = 1.0;
    double initial = 0.0;
    double step = 0.1;        // change of the value per key press
    double speed = 0.1;       // animation speed, units per second
    double speedStep = 0.05;  // change of the speed per key press
    double maxSpeed = 1.0;    // speeds are kept in [0, maxSpeed]
};

// One degree of freedom of an articulated model. The value always lies in [min, max] (in
// [min, max) for a wrapping one). Animation is a pure function of the elapsed time: the state is
// a position on a closed path (min -> max -> min for ping-pong, min -> max for wrap), so
// advance(a) then advance(b) lands where advance(a + b) does, whatever the frame rate.
class Dof {
  public:
    explicit Dof(DofSpec spec);

    [[nodiscard]] const std::string& name() const { return spec_.name; }
    [[nodiscard]] DofKind kind() const { return spec_.kind; }
    [[nodiscard]] DofLimit atLimit() const { return spec_.atLimit; }
    [[nodiscard]] bool wraps() const { return spec_.atLimit == DofLimit::wrap; }
    [[nodiscard]] double min() const { return spec_.min; }
    [[nodiscard]] double max() const { return spec_.max; }
    [[nodiscard]] double step() const { return spec_.step; }
    [[nodiscard]] double speedStep() const { return spec_.speedStep; }
    [[nodiscard]] double maxSpeed() const { return spec_.maxSpeed; }
    [[nodiscard]] double value() const { return value_; }
    [[nodiscard]] double speed() const { return speed_; }
    // +1 while a ping-pong DOF animates towards max, -1 towards min; always +1 when wrapping.
    [[nodiscard]] int direction() const { return direction_; }

    // Wraps a wrapping DOF into [min, max); clamps any other into [min, max]. NaN is ignored, and
    // so is an infinite angle.
    void setValue(double value);
    void stepUp() { setValue(value_ + spec_.step); }
    void stepDown() { setValue(value_ - spec_.step); }

    // Clamped into [0, maxSpeed]; NaN is ignored.
    void setSpeed(double speed);
    void speedUp() { setSpeed(speed_ + spec_.speedStep); }
    void speedDown() { setSpeed(speed_ - spec_.speedStep); }

    // Moves the value by speed * seconds along its path; negative or NaN durations do nothing.
    void advance(double seconds);

    // Back to the initial value, speed and direction.
    void reset();

  private:
    DofSpec spec_;
    double value_ = 0.0;
    double speed_ = 0.0;
    int direction_ = 1;
};

[[nodiscard]] const char* toString(DofKind kind);

}  // namespace igstudio
