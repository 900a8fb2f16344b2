// The convex-enclosure test: a closed box room seen from inside with a lamp
// on its ceiling passes, at any scale and far from the origin; a panel
// between a lamp and the floor, a lamp hanging below another, and a tilted
// disc whose rim dips below the floor are caught, naming the blocker.
#include "solver/enclosure.h"

#include <gtest/gtest.h>

#include <cmath>

namespace isolux {
namespace {

// Axis-aligned rectangle at height z, facing up (+z) or down (-z).
std::vector<Vec3d> horizontal(double x0, double x1, double y0, double y1, double z, bool up) {
  if (up) return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

// The six faces of the box [0, a] x [0, b] x [0, c], facing inwards, and a
// lamp just under the ceiling; every coordinate times `scale` plus `offset`.
std::vector<PlanarSurface> room(double scale, const Vec3d& offset) {
  const double a = 4 * scale, b = 3 * scale, c = 2.5 * scale;
  auto at = [&](std::vector<Vec3d> v) {
    for (Vec3d& p : v)
      p = p + offset;
    return PlanarSurface::polygon(std::move(v));
  };
  return {
      at(horizontal(0, a, 0, b, 0, true)),                   // floor
      at(horizontal(0, a, 0, b, c, false)),                  // ceiling
      at({{0, 0, 0}, {0, b, 0}, {0, b, c}, {0, 0, c}}),      // x = 0, facing +x
      at({{a, 0, 0}, {a, 0, c}, {a, b, c}, {a, b, 0}}),      // x = a, facing -x
      at({{0, 0, 0}, {0, 0, c}, {a, 0, c}, {a, 0, 0}}),      // y = 0, facing +y
      at({{0, b, 0}, {a, b, 0}, {a, b, c}, {0, b, c}}),      // y = b, facing -y
      at(horizontal(a / 4, a / 2, b / 3, b / 2, c, false)),  // a lamp on the ceiling
  };
}

TEST(Enclosure, AConvexRoomSeenFromInside) {
  EXPECT_TRUE(mutuallyUnoccluded(room(1, {0, 0, 0})));
  // Scale extremes, and far from the origin: shared edges are not blockers.
  EXPECT_TRUE(mutuallyUnoccluded(room(1e8, {0, 0, 0})));
  EXPECT_TRUE(mutuallyUnoccluded(room(1e-8, {0, 0, 0})));
  EXPECT_TRUE(mutuallyUnoccluded(room(1, {1e6, -3e6, 2e6})));
  EXPECT_TRUE(mutuallyUnoccluded(room(1e-3, {1, 1, 1})));
}

TEST(Enclosure, ALampOverAFloor) {
  const std::vector<PlanarSurface> s = {
      PlanarSurface::polygon(horizontal(-0.5, 0.5, -0.5, 0.5, 2.5, false)),
      PlanarSurface::polygon(horizontal(-2, 2, -2, 2, 0, true)),
      PlanarSurface::disc({1, 1, 2.5}, {0, 0, -1}, 0.2)};  // beside the lamp
  EXPECT_TRUE(mutuallyUnoccluded(s));
}

// Light passes only between surfaces that face each other: a lamp over a
// floor does (lamp to floor), the floor back to the lamp's front too, but
// a reflecting floor alone has nothing to send to, and two surfaces back
// to back, or one behind the other's plane, do not.
TEST(Enclosure, FacingPairs) {
  const std::vector<PlanarSurface> s = {
      PlanarSurface::polygon(horizontal(-0.5, 0.5, -0.5, 0.5, 2.5, false)),  // lamp, facing down
      PlanarSurface::polygon(horizontal(-2, 2, -2, 2, 0, true)),             // floor, facing up
      PlanarSurface::polygon(horizontal(-2, 2, -2, 2, -1, false))};  // under the floor, facing down
  auto facing = [&](std::vector<char> from, std::vector<char> to) {
    return anyFacingPair(s, from, to);
  };
  EXPECT_TRUE(facing({1, 0, 0}, {0, 1, 0}));
  EXPECT_TRUE(facing({0, 1, 0}, {1, 0, 0}));
  EXPECT_FALSE(facing({0, 1, 0}, {0, 1, 0}));  // itself
  EXPECT_FALSE(facing({0, 1, 0}, {0, 0, 1}));  // back to back
  EXPECT_FALSE(facing({1, 0, 0}, {0, 0, 1}));  // in front of the lamp, but the lamp behind it
  // A disc lamp facing down over the floor.
  const std::vector<PlanarSurface> d = {PlanarSurface::disc({0, 0, 2}, {0, 0, -1}, 0.3), s[1]};
  EXPECT_TRUE(anyFacingPair(d, std::vector<char>{1, 0}, std::vector<char>{0, 1}));
}

TEST(Enclosure, APanelBetweenTheLampAndTheFloor) {
  const std::vector<PlanarSurface> s = {
      PlanarSurface::polygon(horizontal(-0.5, 0.5, -0.5, 0.5, 2.5, false)),  // lamp
      PlanarSurface::polygon(horizontal(-2, 2, -2, 2, 0, true)),             // floor
      PlanarSurface::polygon(horizontal(-0.2, 0.2, -0.2, 0.2, 1, true)),     // box top
  };
  const std::optional<PossibleBlocker> b = possibleBlocker(s);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->blocker, 2u);
  EXPECT_EQ(b->behind, 1u);
  EXPECT_FALSE(mutuallyUnoccluded(s));
}

TEST(Enclosure, ALampBelowAnotherLampsPlane) {
  // Two lamps facing down at different heights: the lower one is opaque and
  // could shade the floor from the upper one.
  const std::vector<PlanarSurface> s = {
      PlanarSurface::polygon(horizontal(-1.5, -0.5, -0.25, 0.25, 2.5, false)),
      PlanarSurface::polygon(horizontal(0.5, 1.5, -0.25, 0.25, 2.0, false))};
  const std::optional<PossibleBlocker> b = possibleBlocker(s);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->blocker, 1u);
  EXPECT_EQ(b->behind, 0u);
}

TEST(Enclosure, ADiscsRimBelowTheFloor) {
  // A disc tilted 45 degrees, its centre 0.5 above a floor that lies wholly
  // in front of it (x >= -0.5): it dips below the floor once its radius
  // passes 0.5 / sin(45 degrees).
  const Vec3d tilted = normalize(Vec3d{1, 0, -1});
  const double threshold = 0.5 * std::sqrt(2.0);
  std::vector<PlanarSurface> s = {PlanarSurface::polygon(horizontal(-0.5, 3, -2, 2, 0, true)),
                                  PlanarSurface::disc({0, 0, 0.5}, tilted, threshold * (1 + 1e-6))};
  const std::optional<PossibleBlocker> b = possibleBlocker(s);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->blocker, 0u);
  EXPECT_EQ(b->behind, 1u);
  s[1].radius = threshold * (1 - 1e-6);
  EXPECT_TRUE(mutuallyUnoccluded(s));
  // Past x = -0.5 the floor reaches behind the disc's plane.
  s[0] = PlanarSurface::polygon(horizontal(-0.6, 3, -2, 2, 0, true));
  EXPECT_FALSE(mutuallyUnoccluded(s));
}

TEST(Enclosure, BackToBackAndCoplanar) {
  // Coplanar surfaces facing the same way never exchange light: fine.
  EXPECT_TRUE(mutuallyUnoccluded(
      std::vector<PlanarSurface>{PlanarSurface::polygon(horizontal(0, 1, 0, 1, 0, true)),
                                 PlanarSurface::polygon(horizontal(2, 3, 0, 1, 0, true))}));
  // A panel above the floor facing down is in front of the floor and has the
  // floor in front of it; facing up, the floor is behind it.
  EXPECT_TRUE(mutuallyUnoccluded(
      std::vector<PlanarSurface>{PlanarSurface::polygon(horizontal(0, 4, 0, 4, 0, true)),
                                 PlanarSurface::polygon(horizontal(1, 2, 1, 2, 1, false))}));
  EXPECT_FALSE(mutuallyUnoccluded(
      std::vector<PlanarSurface>{PlanarSurface::polygon(horizontal(0, 4, 0, 4, 0, true)),
                                 PlanarSurface::polygon(horizontal(1, 2, 1, 2, 1, true))}));
  EXPECT_TRUE(mutuallyUnoccluded(std::vector<PlanarSurface>{}));
}

}  // namespace
}  // namespace isolux
