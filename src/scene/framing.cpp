#include "scene/framing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <limits>
#include <span>
#include <vector>

#include "core/ply/ply_parallel.hpp"

namespace igstudio {

namespace {

// Points are kept as the extremes of each depth bin, at the bin's near edge: perspective
// enlarges a point by at most (bin depth / distance) more than it should, under 0.1% here.
constexpr int kBins = 1024;
constexpr int kSolveSteps = 60;
// Below this many points in a batch a second thread costs more than it saves.
constexpr std::size_t kPointsPerThread = 100'000;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The extremes of the points' view-plane coordinates (x in view-height units) in one depth bin.
struct Bin {
    double depth = -kInfinity;  // the bin's near edge, towards the eye from the target
    double lowX = kInfinity;
    double highX = -kInfinity;
    double lowY = kInfinity;
    double highY = -kInfinity;
};

class Extremes {
  public:
    Extremes(const glm::dvec3& centre, const ViewAxes& axes, double aspect)
        : centre_(centre), axes_(axes), aspect_(aspect) {}

    // View-plane x (divided by the aspect), y and depth towards the eye, from the centre.
    [[nodiscard]] glm::dvec3 local(const glm::dvec3& point) const {
        const glm::dvec3 offset = point - centre_;
        return {glm::dot(offset, axes_.right) / aspect_, glm::dot(offset, axes_.up),
                glm::dot(offset, axes_.back)};
    }

    // Calls use(local point) for every point the visitor gives.
    template <class Use>
    void forEachLocal(const PointVisitor& points, const Use& use) const {
        points([&](const PointBatch& batch) { forEachLocalIn(batch, batch.positions, use); });
    }

    // Gathers what `gather(partial, local point)` takes from every point into a Partial that
    // starts as `empty`. A batch of many points is split between two threads, each gathering
    // into a partial of its own, then merge(into, from): framing is part of a model's first
    // picture. Only minima and maxima are gathered, so the result does not depend on the split.
    template <class Partial, class Gather, class Merge>
    Partial gatherLocal(const PointVisitor& points, const Partial& empty, const Gather& gather,
                        const Merge& merge) const {
        Partial total = empty;
        points([&](const PointBatch& batch) {
            const std::span<const glm::vec3> all = batch.positions;
            if (all.size() < 2 * kPointsPerThread) {
                forEachLocalIn(batch, all, [&](const glm::dvec3& p) { gather(total, p); });
                return;
            }
            Partial second = empty;
            const std::size_t half = all.size() / 2;
            runInParallel(2, [&](std::size_t part) {
                Partial& into = part == 0 ? total : second;
                forEachLocalIn(batch, part == 0 ? all.first(half) : all.subspan(half),
                               [&](const glm::dvec3& p) { gather(into, p); });
            });
            merge(total, second);
        });
        return total;
    }

    std::vector<Bin> bins(const PointVisitor& points) {
        const glm::dvec2 depths = gatherLocal(
            points, glm::dvec2(-kInfinity, kInfinity),
            [](glm::dvec2& nearestAndFarthest, const glm::dvec3& p) {
                if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
                    nearestAndFarthest.x = std::max(nearestAndFarthest.x, p.z);
                    nearestAndFarthest.y = std::min(nearestAndFarthest.y, p.z);
                }
            },
            [](glm::dvec2& into, const glm::dvec2& from) {
                into = glm::dvec2(std::max(into.x, from.x), std::min(into.y, from.y));
            });
        const double nearest = depths.x;
        const double farthest = depths.y;
        if (!(nearest >= farthest)) {
            return {};
        }
        std::vector<Bin> empty(kBins);
        const double width = (nearest - farthest) / kBins;
        for (int i = 0; i < kBins; ++i) {
            empty[static_cast<std::size_t>(i)].depth =
                i + 1 == kBins ? nearest : farthest + width * (i + 1);
        }
        std::vector<Bin> bins = gatherLocal(
            points, empty,
            [&](std::vector<Bin>& into, const glm::dvec3& p) {
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                    return;
                }
                const double slot = width > 0.0 ? (p.z - farthest) / width : 0.0;
                Bin& bin = into[static_cast<std::size_t>(std::clamp(slot, 0.0, kBins - 1.0))];
                bin.lowX = std::min(bin.lowX, p.x);
                bin.highX = std::max(bin.highX, p.x);
                bin.lowY = std::min(bin.lowY, p.y);
                bin.highY = std::max(bin.highY, p.y);
            },
            [](std::vector<Bin>& into, const std::vector<Bin>& from) {
                for (std::size_t i = 0; i < into.size(); ++i) {
                    into[i].lowX = std::min(into[i].lowX, from[i].lowX);
                    into[i].highX = std::max(into[i].highX, from[i].highX);
                    into[i].lowY = std::min(into[i].lowY, from[i].lowY);
                    into[i].highY = std::max(into[i].highY, from[i].highY);
                }
            });
        std::erase_if(bins, [](const Bin& bin) { return bin.lowX > bin.highX; });
        return bins;
    }

  private:
    // use(local point) for `positions`, a part of `batch`.
    template <class Use>
    void forEachLocalIn(const PointBatch& batch, std::span<const glm::vec3> positions,
                        const Use& use) const {
        // Most models are shown unturned: the identity gives each point back exactly.
        if (batch.model == glm::dmat4(1.0)) {
            for (const glm::vec3& position : positions) {
                use(local(glm::dvec3(position) + batch.offset));
            }
            return;
        }
        for (const glm::vec3& position : positions) {
            use(local(glm::dvec3(batch.model * glm::dvec4(glm::dvec3(position), 1.0)) +
                      batch.offset));
        }
    }

    glm::dvec3 centre_;
    ViewAxes axes_;
    double aspect_;
};

// Perspective at distance d with the target moved by `shift` in the view plane: the picture's
// extent along one axis, in units of the view's half side (so 2 = edge to edge).
struct Extent {
    double low;
    double high;
};

Extent perspectiveExtent(const std::vector<Bin>& bins, double distance, double shift, bool alongX) {
    Extent extent{kInfinity, -kInfinity};
    const double tangent = Camera::halfFovTangent();
    for (const Bin& bin : bins) {
        const double scale = 1.0 / ((distance - bin.depth) * tangent);
        const double low = alongX ? bin.lowX : bin.lowY;
        const double high = alongX ? bin.highX : bin.highY;
        extent.low = std::min(extent.low, (low - shift) * scale);
        extent.high = std::max(extent.high, (high - shift) * scale);
    }
    return extent;
}

// The shift that centres the perspective picture along one axis (the extent's ends move
// monotonically with it).
double centringShift(const std::vector<Bin>& bins, double distance, double low, double high,
                     bool alongX) {
    for (int step = 0; step < kSolveSteps; ++step) {
        const double middle = 0.5 * (low + high);
        const Extent extent = perspectiveExtent(bins, distance, middle, alongX);
        if (extent.high + extent.low > 0.0) {
            low = middle;
        } else {
            high = middle;
        }
    }
    return 0.5 * (low + high);
}

// The picture at one distance, in units of the view's half side: `span` is half the larger
// extent (the fill), `reach` the farthest any point gets from the centre (1 = the border).
struct Fit {
    double perspectiveSpan;
    double perspectiveReach;
    double parallelSpan;
    double parallelReach;
    double shiftX;
    double shiftY;
    [[nodiscard]] double span() const { return std::max(perspectiveSpan, parallelSpan); }
    [[nodiscard]] double reach() const { return std::max(perspectiveReach, parallelReach); }
};

}  // namespace

std::optional<Framed> frameFor(const PointVisitor& points, const glm::dvec3& centre,
                               const ViewAxes& axes, double aspect, const FramingGoal& goal) {
    const double safeAspect = aspect > 0.0 && std::isfinite(aspect) ? aspect : 1.0;
    Extremes extremes(centre, axes, safeAspect);
    const std::vector<Bin> bins = extremes.bins(points);
    Bin all;
    for (const Bin& bin : bins) {
        all.depth = std::max(all.depth, bin.depth);
        all.lowX = std::min(all.lowX, bin.lowX);
        all.highX = std::max(all.highX, bin.highX);
        all.lowY = std::min(all.lowY, bin.lowY);
        all.highY = std::max(all.highY, bin.highY);
    }
    // Half of the larger span, in view-height units: what parallel projection sees.
    const double halfSpan = 0.5 * std::max(all.highX - all.lowX, all.highY - all.lowY);
    if (bins.empty() || !(halfSpan > 0.0) || !std::isfinite(halfSpan)) {
        return std::nullopt;
    }
    const double tangent = Camera::halfFovTangent();
    const auto fit = [&](double distance) {
        // Halfway between the shifts that centre each projection's picture: neither is off
        // centre by more than half their difference.
        const double shiftX = 0.5 * (centringShift(bins, distance, all.lowX, all.highX, true) +
                                     0.5 * (all.lowX + all.highX));
        const double shiftY = 0.5 * (centringShift(bins, distance, all.lowY, all.highY, false) +
                                     0.5 * (all.lowY + all.highY));
        const Extent x = perspectiveExtent(bins, distance, shiftX, true);
        const Extent y = perspectiveExtent(bins, distance, shiftY, false);
        const double scale = 1.0 / (distance * tangent);
        const double parallelReach = scale * std::max({shiftX - all.lowX, all.highX - shiftX,
                                                       shiftY - all.lowY, all.highY - shiftY});
        const double perspectiveReach = std::max({-x.low, x.high, -y.low, y.high});
        return Fit{0.5 * std::max(x.high - x.low, y.high - y.low),
                   perspectiveReach,
                   halfSpan * scale,
                   parallelReach,
                   shiftX,
                   shiftY};
    };
    // The distance at which a measure of the picture that falls with the distance is `wanted`.
    // The eye never comes closer than the nearest point.
    const auto distanceFor = [&](double wanted, auto measure) {
        double near = all.depth + 1e-9 * halfSpan;
        double far = all.depth + halfSpan / (wanted * tangent) * 4.0 + halfSpan;
        for (int step = 0; step < kSolveSteps; ++step) {
            const double middle = 0.5 * (near + far);
            if (measure(fit(middle)) > wanted) {
                near = middle;
            } else {
                far = middle;
            }
        }
        return far;
    };
    // The larger of the two projections' fills is aimed at; if that would bring a point of
    // either too near the border, the distance that keeps it inside wins.
    double distance = distanceFor(goal.fill, [](const Fit& f) { return f.span(); });
    if (fit(distance).reach() > goal.reach) {
        distance = distanceFor(goal.reach, [](const Fit& f) { return f.reach(); });
    }
    const Fit chosen = fit(distance);
    return Framed{centre + axes.right * (chosen.shiftX * safeAspect) + axes.up * chosen.shiftY,
                  distance};
}

double framedFill(const PointVisitor& points, const Framed& framed, const ViewAxes& axes,
                  double aspect) {
    const double safeAspect = aspect > 0.0 && std::isfinite(aspect) ? aspect : 1.0;
    const Extremes extremes(framed.target, axes, safeAspect);
    glm::dvec2 low(kInfinity);
    glm::dvec2 high(-kInfinity);
    glm::dvec2 lowParallel(kInfinity);
    glm::dvec2 highParallel(-kInfinity);
    extremes.forEachLocal(points, [&](const glm::dvec3& p) {
        const glm::dvec2 seen = glm::dvec2(p) / (framed.distance - p.z);
        low = glm::min(low, seen);
        high = glm::max(high, seen);
        lowParallel = glm::min(lowParallel, glm::dvec2(p));
        highParallel = glm::max(highParallel, glm::dvec2(p));
    });
    if (!(low.x <= high.x)) {
        return 0.0;
    }
    const glm::dvec2 perspective = (high - low) / Camera::halfFovTangent();
    const glm::dvec2 parallel =
        (highParallel - lowParallel) / (framed.distance * Camera::halfFovTangent());
    return 0.5 * std::max({perspective.x, perspective.y, parallel.x, parallel.y});
}

}  // namespace igstudio
