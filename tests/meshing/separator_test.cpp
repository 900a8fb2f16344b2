// Separators (meshing/separator.h): the cases a wall between rooms meets
// (it separates; a door in the shaft, a wall too short, a polygon in its
// plane or on its side do not), a cross-section that is only a segment
// through a hole, and the property that makes the test safe: whenever it
// says a polygon separates two others, every segment between them crosses
// it (brute force over random segments, random quads and walls with a
// random hole).
#include "meshing/separator.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/polygon.h"

namespace isolux {
namespace {

// The wall x = 0, y in [y0, y1], z in [0, h], facing +x, with `holes`.
std::vector<Vec3d> wallX(double y0, double y1, double h) {
  return {{0, y0, 0}, {0, y1, 0}, {0, y1, h}, {0, y0, h}};
}
std::vector<Vec3d> holeX(double y0, double y1, double z0, double z1) {
  return {{0, y0, z0}, {0, y0, z1}, {0, y1, z1}, {0, y1, z0}};  // clockwise from the front
}
// A horizontal rectangle at height z over [x0, x1] x [y0, y1], facing up
// or down.
std::vector<Vec3d> flat(double z, double x0, double x1, double y0, double y1, bool up) {
  if (up) return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

constexpr double kEps = 1e-9;

TEST(Separator, AWallBetweenTwoRoomsSeparatesTheirSurfaces) {
  const Separator wall(wallX(0, 5, 3));
  const auto lamp = flat(2.95, -2.3, -1.7, 2.2, 2.8, false);  // room x < 0
  const auto floor = flat(0, 0.15, 4.15, 0, 5, true);         // room x > 0.15
  EXPECT_TRUE(wall.separates(lamp, floor, kEps));
  EXPECT_TRUE(wall.separates(floor, lamp, kEps));  // either order
  // The shaft leaves the wall's ends: a floor longer than the wall.
  EXPECT_FALSE(wall.separates(lamp, flat(0, 0.15, 4.15, -1, 5, true), kEps));
  // Both on one side, or one in the wall's plane.
  EXPECT_FALSE(wall.separates(lamp, flat(0, -4, -0.15, 0, 5, true), kEps));
  EXPECT_FALSE(wall.separates(lamp, wallX(1, 2, 1), kEps));
}

TEST(Separator, ADoorInTheShaftLetsLightThrough) {
  const std::vector<std::vector<Vec3d>> door = {holeX(2, 2.9, 0, 2.1)};
  const Separator wall(wallX(0, 5, 3), door);
  const auto lamp = flat(2.95, -2.3, -1.7, 2.2, 2.8, false);
  EXPECT_FALSE(wall.separates(lamp, flat(0, 0.15, 4.15, 0, 5, true), kEps));
  // A ceiling beyond: the whole shaft passes above the door.
  EXPECT_TRUE(wall.separates(lamp, flat(3, 0.15, 4.15, 0, 5, false), kEps));
  // A high strip the shaft reaches above the door only.
  const std::vector<Vec3d> strip = {{1, 0.5, 2.5}, {1, 4.5, 2.5}, {1, 4.5, 2.9}, {1, 0.5, 2.9}};
  EXPECT_TRUE(wall.separates(flat(2.95, -2, -1, 0.5, 4.5, false), strip, kEps));
}

TEST(Separator, ASegmentCrossSectionThroughAHoleIsNotSeparated) {
  // Two vertical strips in the plane y = 2.5 on either side of the wall:
  // their shaft crosses the wall's plane along a vertical segment, which a
  // window at mid-height lets through.
  const std::vector<std::vector<Vec3d>> window = {holeX(2, 3, 1, 2)};
  const Separator wall(wallX(0, 5, 3), window);
  const std::vector<Vec3d> a = {{-2, 2.5, 0.5}, {-1, 2.5, 0.5}, {-1, 2.5, 2.5}, {-2, 2.5, 2.5}};
  const std::vector<Vec3d> b = {{1, 2.5, 0.5}, {2, 2.5, 0.5}, {2, 2.5, 2.5}, {1, 2.5, 2.5}};
  EXPECT_FALSE(wall.separates(a, b, kEps));
  EXPECT_TRUE(Separator(wallX(0, 5, 3)).separates(a, b, kEps));
}

TEST(Separator, ANonConvexPolygonNeverSeparates) {
  const std::vector<Vec3d> ell = {{0, 0, 0}, {0, 5, 0}, {0, 5, 1}, {0, 1, 1}, {0, 1, 3}, {0, 0, 3}};
  const Separator wall(ell);
  EXPECT_FALSE(
      wall.separates(flat(0.5, -1, -0.5, 0.2, 0.5, true), flat(0.5, 0.5, 1, 0.2, 0.5, true), kEps));
}

// Segment against the wall x = 0 (outer less holes), brute force.
bool crossesWall(const Vec3d& a, const Vec3d& b, const std::vector<Vec3d>& outer,
                 const std::vector<std::vector<Vec3d>>& holes) {
  if ((a.x > 0) == (b.x > 0) || a.x == b.x) return false;
  const Vec3d p = a + (a.x / (a.x - b.x)) * (b - a);
  const auto inside = [&](const std::vector<Vec3d>& loop) {
    bool in = false;
    for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Vec3d& u = loop[i];
      const Vec3d& v = loop[j];
      if ((u.z > p.z) != (v.z > p.z) && p.y < (v.y - u.y) * (p.z - u.z) / (v.z - u.z) + u.y)
        in = !in;
    }
    return in;
  };
  if (!inside(outer)) return false;
  for (const std::vector<Vec3d>& h : holes)
    if (inside(h)) return false;
  return true;
}

TEST(Separator, EverySegmentBetweenSeparatedPolygonsCrossesTheSeparator) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int separated = 0, tried = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    // A wall of random extent with a random hole (or none).
    const double y0 = -3 * u(rng), y1 = 3 * u(rng) + 0.5, h = 1 + 3 * u(rng);
    const std::vector<Vec3d> outer = wallX(y0, y1, h);
    std::vector<std::vector<Vec3d>> holes;
    if (u(rng) < 0.5) {
      const double a = y0 + (y1 - y0) * u(rng), b = a + (y1 - a) * u(rng);
      const double c = h * u(rng), d = c + (h - c) * u(rng);
      if (b > a + 1e-3 && d > c + 1e-3) holes.push_back(holeX(a, b, c, d));
    }
    const Separator wall(outer, holes);
    // Two random quads (parallelograms), one on each side of the plane
    // (or not, sometimes), of random orientation.
    const auto randomQuad = [&](double side) {
      const Vec3d o{side * (0.05 + 2 * u(rng)), 4 * u(rng) - 2, 3 * u(rng)};
      const Vec3d e1{0.6 * (u(rng) - 0.5), 1.5 * (u(rng) - 0.5), 1.5 * (u(rng) - 0.5)};
      const Vec3d e2{0.6 * (u(rng) - 0.5), 1.5 * (u(rng) - 0.5), 1.5 * (u(rng) - 0.5)};
      return std::vector<Vec3d>{o, o + e1, o + e1 + e2, o + e2};
    };
    const std::vector<Vec3d> a = randomQuad(-1), b = randomQuad(u(rng) < 0.9 ? 1 : -1);
    ++tried;
    if (!wall.separates(a, b, kEps)) continue;
    ++separated;
    for (int n = 0; n < 200; ++n) {
      const auto point = [&](const std::vector<Vec3d>& q) {
        const double s = u(rng), t = u(rng);
        return q[0] + s * (q[1] - q[0]) + t * (q[3] - q[0]);
      };
      const Vec3d p = point(a), q = point(b);
      ASSERT_TRUE(crossesWall(p, q, outer, holes)) << "trial " << trial;
    }
  }
  // The property is not vacuous: a good share of the trials separate.
  EXPECT_GT(separated, tried / 20);
  EXPECT_LT(separated, tried);
}

}  // namespace
}  // namespace isolux
