#pragma once

#include <cstddef>

// The crane's dimensions, shared by the code that builds its graph and the code that sets its
// DOF limits, so that the limits follow the parts.
namespace igstudio::crane_dimensions {

// Height of the ground (the bottom of the foundation) in model coordinates: it centres the
// crane vertically in [-1.5, 1.5].
constexpr float kGroundY = -1.39F;

// Dimensions in model units, heights measured from the ground. Derived values are computed so
// that the parts meet exactly (the cable spans trolley to hook, the jib ends at its tip).
constexpr float kFoundationHalfWidth = 0.34F;
constexpr float kFoundationHeight = 0.12F;

constexpr float kMastHalfWidth = 0.07F;  // chord axes at (+-w, +-w)
constexpr float kChordRadius = 0.014F;
constexpr float kBraceRadius = 0.008F;
constexpr float kSectionHeight = 0.25F;
constexpr int kMastSections = 8;
constexpr float kMastTop = kFoundationHeight + kSectionHeight * kMastSections;

constexpr float kTurntableHeight = 0.06F;
constexpr float kTurntableRadius = 0.13F;
constexpr float kJibBottom = kMastTop + kTurntableHeight;  // ground height of the jib frame

constexpr float kJibScale = 0.8F;  // jib sections are mast sections laid down and shrunk
constexpr int kJibSections = 7;
constexpr float kJibStart = kMastHalfWidth;
constexpr float kJibSectionLength = kSectionHeight * kJibScale;
constexpr float kJibTip = kJibStart + kJibSectionLength * kJibSections;
constexpr float kJibHeight = 2.0F * kMastHalfWidth * kJibScale;

constexpr float kApexHeight = 0.58F;  // above the jib frame
constexpr float kCounterJibEnd = -0.64F;

constexpr float kTrolleyHalfLength = 0.06F;
constexpr float kTrolleyHeight = 0.05F;
constexpr float kCableRadius = 0.006F;
constexpr float kHookTop = 0.12F;  // top of the hook block above the hook's lowest point
constexpr float kMinCable = 0.05F;

// Indices of the DOFs (the keys and the graph call them DOF 1..3).
constexpr std::size_t kSlewing = 0;
constexpr std::size_t kTrolleyTravel = 1;
constexpr std::size_t kHookHeight = 2;

}  // namespace igstudio::crane_dimensions
