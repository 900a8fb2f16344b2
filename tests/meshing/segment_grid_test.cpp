// Segments in a grid (meshing/segment_grid.h) against a brute-force scan:
// every segment within the reach of a point is listed in its cell, in
// ascending order, including points exactly on cell borders and segments
// along them.
#include "meshing/segment_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace isolux {
namespace {

double distanceTo(const SegmentGrid::Segment& s, const Vec2d& p) {
  const auto& [a, b] = s;
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

TEST(SegmentGrid, ListsEverySegmentWithinReach) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<SegmentGrid::Segment> segments;
  for (int i = 0; i < 300; ++i) {
    const Vec2d a{10 * unit(rng), 10 * unit(rng)};
    // Axis-aligned ones (box feet, along cell borders) and slanted ones.
    const double len = 0.05 + 0.8 * unit(rng);
    const Vec2d b = i % 3 == 0 ? Vec2d{a.x + len, a.y}
                    : i % 3 == 1
                        ? Vec2d{a.x, a.y + len}
                        : Vec2d{a.x + len * (unit(rng) - 0.5), a.y + len * (unit(rng) - 0.5)};
    segments.push_back({a, b});
  }
  segments.push_back({{2, 0}, {2, 10}});  // a long one across many cells
  const double reach = 1e-3;
  const SegmentGrid grid(segments, reach, 64);
  ASSERT_EQ(grid.segments().size(), segments.size());
  int close = 0;
  for (int i = 0; i < 20000; ++i) {
    // Points near a random segment (within about the reach) or anywhere.
    const SegmentGrid::Segment& s = segments[static_cast<std::size_t>(i) % segments.size()];
    const double t = unit(rng);
    Vec2d p{s.first.x + t * (s.second.x - s.first.x), s.first.y + t * (s.second.y - s.first.y)};
    p.x += reach * (2 * unit(rng) - 1);
    p.y += reach * (2 * unit(rng) - 1);
    if (i % 4 == 0) p = {10 * unit(rng), 10 * unit(rng)};
    if (i % 7 == 0) p.x = std::round(p.x * 8) / 8;
    const std::span<const int> near = grid.near(p);
    ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (!(distanceTo(segments[k], p) <= reach)) continue;
      ++close;
      ASSERT_TRUE(std::binary_search(near.begin(), near.end(), static_cast<int>(k)))
          << "segment " << k << " at " << p.x << " " << p.y;
    }
  }
  EXPECT_GT(close, 10000);
  EXPECT_TRUE(grid.near({-1, -1}).empty());
  EXPECT_TRUE(SegmentGrid({}, reach).near({1, 1}).empty());
}

}  // namespace
}  // namespace isolux
