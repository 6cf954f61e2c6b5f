#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <optional>
#include <string_view>

namespace igstudio {

// Which axis of the model points up (f3d's --up). The viewer turns the model so that this axis
// points along the view's up, +Y, so the camera keeps orbiting about the vertical.
enum class UpAxis { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };

inline constexpr std::array<UpAxis, 6> kUpAxes = {UpAxis::PlusX,  UpAxis::MinusX, UpAxis::PlusY,
                                                  UpAxis::MinusY, UpAxis::PlusZ,  UpAxis::MinusZ};

// "+X", "-X", ... "-Z": the spelling of --up and of the View > Up axis items.
[[nodiscard]] std::string_view upAxisName(UpAxis axis);
// The upper-case spelling, or also x/y/z in lower case; nullopt for anything else.
[[nodiscard]] std::optional<UpAxis> parseUpAxis(std::string_view text);
// The rotation that turns `axis` onto +Y: an exact signed permutation (entries 0, 1 and -1).
[[nodiscard]] glm::mat4 upAxisRotation(UpAxis axis);

}  // namespace igstudio
