#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/revolution/revolution.hpp"

namespace igstudio {

// A profile checked and cut into the closed parts revolve() builds; shared by the plain and
// the textured solid so that both accept and reject the same profiles.

struct ProfilePoint {
    glm::vec2 at{0.0F};  // (radius, height); radius exactly 0 on the axis
    bool onAxis = false;
    std::size_t source = 0;  // index in the caller's profile, for messages
    float v = 0.0F;  // texture v by arc length: 0 at the lowest profile end, 1 at the highest
};

// One closed part: the first and last points lie on the axis and all others off it, in the
// counter-clockwise order RevolutionBuilder::stitch needs (the solid on the left).
struct ProfileShell {
    std::vector<ProfilePoint> points;
    bool flatStart = false;  // the first point is a cap centre, not a point of the profile
    bool flatEnd = false;    // likewise for the last point
};

struct RevolutionProfile {
    std::vector<ProfileShell> shells;
    float startSide = 1.0F;  // the side of the axis the profile is on: +1 or -1
    float tolerance = 0.0F;  // distances below it are zero: 1e-5 of the profile's size
};

// "point 3 (1, 2, 0)": a profile point named for messages.
[[nodiscard]] std::string profilePointName(std::span<const glm::vec3> profile, std::size_t index);

// Throws LoadError with "solid of revolution: " and the message.
[[noreturn]] void failProfile(const std::string& message);

// In double: two profile points up to the float limit apart overflow a float distance.
[[nodiscard]] double profileDistance(const glm::vec2& a, const glm::vec2& b);

// Throws LoadError with a message naming the offending points (see revolve()).
[[nodiscard]] RevolutionProfile analyseProfile(std::span<const glm::vec3> profile, Axis axis);

}  // namespace igstudio
