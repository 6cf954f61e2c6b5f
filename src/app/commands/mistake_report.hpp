#pragma once

#include <string>

#include "app/commands/headless_view.hpp"
#include "app/commands/image_difference.hpp"
#include "render/image.hpp"

namespace igstudio {

// The line compare prints after a state's difference, naming the mistake from the reference's
// terms at pixels where the pictures differ: "mistake: your colour is the reference's without
// light 1's specular term"; where no one term explains it, "mistake: none of the equation's
// terms alone explains the difference; at the worst pixel X,Y:" and that pixel's inspection
// with the user's colour, as `inspect:` prints it. `view` shows the state `yours` and
// `reference` were drawn in.
[[nodiscard]] std::string mistakeReport(HeadlessView& view, const RgbaImage& yours,
                                        const RgbaImage& reference,
                                        const ImageDifference& difference, int tolerance);

}  // namespace igstudio
