#include "app/commands/mistake_report.hpp"

#include <glm/vector_relational.hpp>

#include "scene/mistake_explanation.hpp"

namespace igstudio {

namespace {

// Enough pixels to tell the candidates apart, few enough that their picks take little time.
constexpr std::size_t kPixelsInspected = 48;
// How far from the background colour a pixel of the reference is taken to show the model (the
// pixels where both pictures agree are looked for among those).
constexpr float kNotBackground = 2.0F / 255.0F;

glm::vec3 colourAt(const RgbaImage& image, int x, int y) {
    const std::uint8_t* pixel = image.at(x, y);
    return glm::vec3(pixel[0], pixel[1], pixel[2]) / 255.0F;
}

// Whether the pixel shows the reference's lit equation (not the background, an axis, a
// selection or an unlit style), so that its terms can explain it.
bool showsTheEquation(const std::optional<Inspection>& inspection) {
    return inspection && !inspection->axis && !inspection->shown && inspection->filled &&
           inspection->shading != InspectedShading::Unlit;
}

}  // namespace

std::string mistakeReport(HeadlessView& view, const RgbaImage& yours, const RgbaImage& reference,
                          const ImageDifference& difference, int tolerance) {
    const Frame frame = view.viewer().buildFrame();
    // Some pixels of each kind, spread over the picture, inspected as `inspect:` does.
    const auto inspected = [&](const std::vector<glm::ivec2>& candidates) {
        std::vector<DifferingPixel> pixels;
        const std::size_t step = std::max<std::size_t>(1, candidates.size() / kPixelsInspected);
        for (std::size_t i = step / 2; i < candidates.size(); i += step) {
            const glm::ivec2 at = candidates[i];
            const std::optional<Inspection> inspection = view.inspect(frame, at.x, at.y);
            // The user's colour at the pixel's centre, not the anti-aliased picture's, which
            // mixes in the background at the edges.
            const std::optional<glm::vec3> yoursAtCentre = view.userPixel(frame, at.x, at.y);
            if (showsTheEquation(inspection) && yoursAtCentre) {
                pixels.push_back({*inspection, colourAt(reference, at.x, at.y), *yoursAtCentre});
            }
        }
        return pixels;
    };
    std::vector<glm::ivec2> onTheModel;
    for (const glm::ivec2 at : pixelsWithin(yours, reference, tolerance)) {
        if (glm::any(glm::greaterThan(glm::abs(colourAt(reference, at.x, at.y) - frame.background),
                                      glm::vec3(kNotBackground)))) {
            onTheModel.push_back(at);
        }
    }
    if (const std::optional<std::string> mistake =
            explainDifference(frame, inspected(pixelsOver(yours, reference, tolerance)),
                              inspected(onTheModel), tolerance)) {
        return "mistake: " + *mistake + "\n";
    }
    std::optional<Inspection> worst = view.inspect(frame, difference.worstX, difference.worstY);
    if (worst) {
        worst->yours = view.userPixel(frame, difference.worstX, difference.worstY);
    }
    return "mistake: none of the equation's terms alone explains the difference; at the worst "
           "pixel " +
           std::to_string(difference.worstX) + "," + std::to_string(difference.worstY) + ":\n" +
           describeInspection(worst) + "\n";
}

}  // namespace igstudio
