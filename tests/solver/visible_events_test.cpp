// Events clipped to their visible parts (DiscontinuityOptions::visibleOnly,
// meshing/discontinuities.cpp visibleParts) against the function itself:
// across an interior EV or VE event the exact irradiance's second
// derivative jumps (a D2 discontinuity); where a trace is hidden (another
// occluder crosses its generating lines) nothing changes. Measured by
// one-sided second differences of exact backprojection across each trace,
// at points on the parts kept and on the parts removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "meshing/discontinuities.h"
#include "sampling/irradiance.h"
#include "solver/direct_light.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

// The faces of a box standing on the floor (no bottom).
void addBox(double x0, double x1, double y0, double y1, double h, std::vector<Occluder>& out) {
  auto add = [&](std::vector<Vec3d> v) {
    out.push_back({std::move(v), static_cast<int>(out.size())});
  };
  add(testing::rectangleUp(x0, x1, y0, y1, h));
  add({{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}});
  add({{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}});
  add({{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}});
  add({{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}});
}

TEST(VisibleEvents, ClippedPartsAreExactlyTheOnesWithoutAJump) {
  const std::vector<Vec3d> floor = testing::rectangleUp(0, 4, 0, 4, 0);
  const PolygonEmitter lamp =
      PolygonEmitter::fromVertices(testing::rectangleDown(1.7, 2.3, 1.7, 2.3, 3), 1);
  std::vector<Occluder> occluders = {{floor, 0}};
  // Two overlapping boxes (the lower one's edges partly inside the other:
  // hidden events) and a third beside them.
  addBox(1.0, 1.6, 1.0, 1.6, 0.8, occluders);
  addBox(1.3, 2.0, 1.2, 1.9, 0.5, occluders);
  addBox(2.4, 3.0, 2.2, 2.6, 1.0, occluders);
  const DirectLight light({lamp}, {-1}, OccluderSet(occluders));
  const ReceiverPlane plane = ReceiverPlane::of(floor);
  const int floorIds[] = {0};
  const std::vector<int> candidates = light.candidates(0, floor, floorIds);
  DiscontinuityOptions all, visible;
  visible.visibleOnly = true;
  const auto whole = discontinuitySegments(plane, lamp, 0, light.occluders(), candidates, all);
  const auto kept = discontinuitySegments(plane, lamp, 0, light.occluders(), candidates, visible);

  int keptPoints = 0, keptJumps = 0, removedPoints = 0, removedJumps = 0;
  const Vec3d up{0, 0, 1};
  for (const DiscontinuitySegment& s : whole) {
    if (s.type == EventType::kD0) continue;
    const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, l = std::hypot(dx, dy);
    if (l < 0.02) continue;
    for (double f : {0.2, 0.4, 0.6, 0.8}) {
      const Vec2d q{s.a.x + f * dx, s.a.y + f * dy};
      if (std::min({q.x, q.y, 4 - q.x, 4 - q.y}) < 0.01) continue;
      bool covered = false;
      for (const DiscontinuitySegment& v : kept) {
        if (v.occluder != s.occluder || v.type != s.type || v.extremal != s.extremal) continue;
        const double vx = v.b.x - v.a.x, vy = v.b.y - v.a.y, l2 = vx * vx + vy * vy;
        if (l2 == 0) continue;
        const double t = ((q.x - v.a.x) * vx + (q.y - v.a.y) * vy) / l2;
        if (t >= 0 && t <= 1 && std::hypot(q.x - v.a.x - t * vx, q.y - v.a.y - t * vy) < 1e-9)
          covered = true;
      }
      // E'' on each side from three points, and its own variation (h E'''),
      // perpendicular to the trace.
      const double h = 2e-4;
      double e[9];
      for (int k = -4; k <= 4; ++k) {
        const Vec3d p = plane.toWorld({q.x - k * h * dy / l, q.y + k * h * dx / l});
        e[k + 4] = light.factor(0, p, up).factor;
      }
      auto second = [&](int from) {
        return (e[from + 4] - 2 * e[from + 5] + e[from + 6]) / (h * h);
      };
      const double left = second(-3), right = second(1);
      const double noise = std::abs(left - second(-4)) + std::abs(right - second(2));
      const bool jump =
          std::abs(right - left) > 5 * noise + 1e-7 * (std::abs(left) + std::abs(right));
      (covered ? keptPoints : removedPoints) += 1;
      (covered ? keptJumps : removedJumps) += jump;
    }
  }
  std::printf("kept %d points (%d with a jump), removed %d (%d with a jump)\n", keptPoints,
              keptJumps, removedPoints, removedJumps);
  ASSERT_GT(removedPoints, 10);  // the scene has hidden events
  ASSERT_GT(keptPoints, 100);
  EXPECT_EQ(removedJumps, 0);
  EXPECT_GE(keptJumps, 0.95 * keptPoints);
}

}  // namespace
}  // namespace isolux
