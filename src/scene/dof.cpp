#include "scene/dof.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace igstudio {
namespace {

// x modulo period, in [0, period), also for negative x.
double positiveModulo(double x, double period) {
    const double r = std::fmod(x, period);
    const double shifted = r < 0.0 ? r + period : r;
    // fmod of a tiny negative number plus period can round up to period itself.
    return shifted >= period ? 0.0 : shifted;
}

}  // namespace

Dof::Dof(DofSpec spec) : spec_(std::move(spec)) {
    if (!(spec_.min <= spec_.max)) {
        spec_.max = spec_.min;
    }
    spec_.maxSpeed = std::max(0.0, spec_.maxSpeed);
    spec_.step = std::abs(spec_.step);
    spec_.speedStep = std::abs(spec_.speedStep);
    reset();
}

void Dof::reset() {
    value_ = spec_.min;
    speed_ = 0.0;
    direction_ = 1;
    setValue(spec_.initial);
    setSpeed(spec_.speed);
}

void Dof::setValue(double value) {
    if (std::isnan(value)) {
        return;
    }
    const double range = spec_.max - spec_.min;
    if (wraps() && range > 0.0) {
        // An infinite angle has no place on the circle: keep the current one.
        if (std::isfinite(value)) {
            value_ = spec_.min + positiveModulo(value - spec_.min, range);
        }
    } else {
        value_ = std::clamp(value, spec_.min, spec_.max);
    }
}

void Dof::setSpeed(double speed) {
    if (std::isnan(speed)) {
        return;
    }
    speed_ = std::clamp(speed, 0.0, spec_.maxSpeed);
}

void Dof::advance(double seconds) {
    const double range = spec_.max - spec_.min;
    if (!(seconds > 0.0) || !std::isfinite(seconds) || range <= 0.0) {
        return;
    }
    if (speed_ <= 0.0) {
        return;
    }
    // Only the time within one cycle moves the DOF: speed x a huge time would overflow to
    // infinity (wait:2e307), whose place on the cycle is NaN.
    const double cycle = (wraps() ? range : 2.0 * range) / speed_;
    const double distance = speed_ * positiveModulo(seconds, cycle);
    if (wraps()) {
        value_ = spec_.min + positiveModulo(value_ - spec_.min + distance, range);
        return;
    }
    // Unfold the ping-pong motion onto a circle of length 2 * range: [0, range) is the way
    // up, [range, 2 * range) the way down.
    const double offset = value_ - spec_.min;
    const double unfolded = direction_ > 0 ? offset : 2.0 * range - offset;
    const double position = positiveModulo(unfolded + distance, 2.0 * range);
    if (position < range) {
        value_ = spec_.min + position;
        direction_ = 1;
    } else {
        value_ = std::max(spec_.min, spec_.max - (position - range));
        direction_ = -1;
    }
}

const char* toString(DofKind kind) {
    return kind == DofKind::rotation ? "rotation" : "translation";
}

}  // namespace igstudio
