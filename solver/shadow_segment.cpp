#include "solver/shadow_segment.h"

#include <algorithm>
#include <cmath>

namespace isolux {

namespace {

constexpr double kPlaneTolerance = 0x1p-16;  // of the scene's size (see the header)
constexpr double kRelativeGap = 1e-9;        // the smallest relative cut at each end
constexpr double kMaxGap = 0.25;             // the largest

}  // namespace

double shadowPlaneTolerance(double sceneScale) {
  return kPlaneTolerance * sceneScale;
}

ShadowRay cutShadowSegment(const Vec3d& x, const Vec3d& y, double cosX, double cosY,
                           double tolerance) {
  const Vec3d d = y - x;
  const double r = length(d);
  const double gapX = std::clamp(tolerance / (r * cosX), kRelativeGap, kMaxGap);
  const double gapY = std::clamp(tolerance / (r * cosY), kRelativeGap, kMaxGap);
  return {x + gapX * d, y - gapY * d};
}

}  // namespace isolux
