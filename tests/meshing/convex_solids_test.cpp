// Convex solids among the occluders (meshing/occluders.h) and their
// outlines in backprojection (meshing/projection.cpp): closed and open boxes
// are found with their holes, other shapes are not, and a solid's outline
// blocks exactly what its polygons do one by one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meshing/backprojection.h"
#include "meshing/occluders.h"
#include "sampling/irradiance.h"
#include "tests/meshing/visibility_oracle.h"

namespace isolux {
namespace {

// The faces of the box [x0, x1] x [y0, y1] x [z0, z1], facing out:
// top, bottom, then the sides y0, x1, y1, x0. `faces` picks them (bit 0 the
// top, bit 1 the bottom, bits 2-5 the sides).
std::vector<std::vector<Vec3d>> boxFaces(double x0, double x1, double y0, double y1, double z0,
                                         double z1, unsigned faces = 0x3f) {
  const std::vector<std::vector<Vec3d>> all = {
      {{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}},
      {{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}},
      {{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}},
      {{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}},
      {{x1, y1, z0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}},
      {{x0, y1, z0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}}};
  std::vector<std::vector<Vec3d>> out;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (faces & (1u << k)) out.push_back(all[k]);
  return out;
}

OccluderSet setOf(const std::vector<std::vector<Vec3d>>& polygons) {
  std::vector<Occluder> occluders;
  for (const std::vector<Vec3d>& p : polygons)
    occluders.push_back({p, static_cast<int>(occluders.size())});
  return OccluderSet(std::move(occluders));
}

TEST(ConvexSolids, BoxesAndTubesAreFoundWithTheirHoles) {
  {
    const OccluderSet closed = setOf(boxFaces(0, 1, 0, 2, 0, 3));
    ASSERT_EQ(closed.solids().size(), 1u);
    EXPECT_TRUE(closed.solids()[0].openings.empty());
    EXPECT_EQ(closed.solids()[0].occluders.size(), 6u);
  }
  {
    // Standing on the floor without its bottom: one hole, facing down at z = 0.
    const OccluderSet open = setOf(boxFaces(0, 1, 0, 2, 0, 3, 0x3d));
    ASSERT_EQ(open.solids().size(), 1u);
    ASSERT_EQ(open.solids()[0].openings.size(), 1u);
    const Plane& hole = open.solids()[0].openings[0];
    EXPECT_NEAR(hole.normal.z, -1, 1e-12);
    EXPECT_NEAR(hole.offset, 0, 1e-12);
  }
  {
    // A table leg: four sides, open at both ends.
    const OccluderSet tube = setOf(boxFaces(0, 0.05, 0, 0.05, 0, 0.7, 0x3c));
    ASSERT_EQ(tube.solids().size(), 1u);
    ASSERT_EQ(tube.solids()[0].openings.size(), 2u);
    EXPECT_NEAR(tube.solids()[0].openings[0].normal.z * tube.solids()[0].openings[1].normal.z, -1,
                1e-12);
  }
  {
    // One face turned inwards: not convex (its plane has the box in front).
    std::vector<std::vector<Vec3d>> faces = boxFaces(0, 1, 0, 1, 0, 1);
    std::reverse(faces[3].begin(), faces[3].end());
    EXPECT_TRUE(setOf(faces).solids().empty());
  }
  {
    // Two coplanar tiles sharing an edge (flat), and a tent of two
    // sloping quads (its free edges do not bound planar holes).
    EXPECT_TRUE(setOf({{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                       {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}}})
                    .solids()
                    .empty());
    EXPECT_TRUE(setOf({{{0, 0, 0}, {1, 0, 1}, {1, 1, 1}, {0, 1, 0}},
                       {{1, 0, 1}, {2, 0, 0}, {2, 1, 0}, {1, 1, 1}}})
                    .solids()
                    .empty());
  }
  {
    // An L of two boxes sharing a face's edges: the shared edges join three
    // polygons or more, so neither is taken as a solid.
    std::vector<std::vector<Vec3d>> faces = boxFaces(0, 1, 0, 1, 0, 1);
    for (const std::vector<Vec3d>& f : boxFaces(1, 2, 0, 1, 0, 1))
      faces.push_back(f);
    EXPECT_TRUE(setOf(faces).solids().empty());
  }
  {
    // Groups: each box its own, numbered in order.
    std::vector<std::vector<Vec3d>> faces = boxFaces(0, 1, 0, 1, 0, 1);
    for (const std::vector<Vec3d>& f : boxFaces(3, 4, 0, 1, 0, 1, 0x3d))
      faces.push_back(f);
    const OccluderSet two = setOf(faces);
    EXPECT_EQ(two.solids().size(), 2u);
    for (int k = 0; k < 6; ++k)
      EXPECT_EQ(two.group(k), 0);
    for (int k = 6; k < 11; ++k)
      EXPECT_EQ(two.group(k), 1);
  }
}

// The same polygons with their shared edges broken: an extra vertex on
// every edge, a fraction 0.3 + 0.03 k along it in polygon k, so that two
// polygons going along a shared edge (in opposite directions) never put it
// at the same place. No solid then, each polygon its own blocker.
std::vector<std::vector<Vec3d>> unjoined(const std::vector<std::vector<Vec3d>>& box) {
  std::vector<std::vector<Vec3d>> out;
  for (std::size_t k = 0; k < box.size(); ++k) {
    const std::vector<Vec3d>& f = box[k];
    const double t = 0.3 + 0.03 * static_cast<double>(k);
    std::vector<Vec3d> split;
    for (std::size_t i = 0; i < f.size(); ++i) {
      split.push_back(f[i]);
      split.push_back(f[i] + t * (f[(i + 1) % f.size()] - f[i]));
    }
    out.push_back(split);
  }
  return out;
}

// Outlines against the polygons one by one: closed and open boxes standing
// on the floor, a closed one hanging and an open shaft hanging (floor points
// under it see the lamp through it: its outline must not stand for it there), seen from random
// floor points (some inside the footprints, some 1e-8 m from a foot), from a wall and from above a
// box; the same factor to rounding and the same visibility.
TEST(ConvexSolids, OutlinesBlockWhatThePolygonsBlock) {
  std::vector<std::vector<Vec3d>> joined, apart;
  auto add = [&](const std::vector<std::vector<Vec3d>>& box, std::vector<std::vector<Vec3d>>& to) {
    to.insert(to.end(), box.begin(), box.end());
  };
  const std::vector<std::vector<std::vector<Vec3d>>> boxes = {
      boxFaces(-0.6, -0.1, -0.4, 0.3, 0, 0.8), boxFaces(0.2, 0.7, 0.1, 0.5, 0, 1.1, 0x3d),
      boxFaces(-0.3, 0.3, -0.9, -0.6, 0.9, 1.2), boxFaces(0.5, 0.55, -0.5, -0.45, 0, 0.7, 0x3c),
      boxFaces(0.9, 1.2, -0.2, 0.1, 0.6, 1.0, 0x3c)};  // a hanging shaft: light through it
  for (const auto& box : boxes) {
    add(box, joined);
    add(unjoined(box), apart);
  }
  const OccluderSet solids = setOf(joined), faces = setOf(apart);
  ASSERT_EQ(solids.solids().size(), 5u);
  ASSERT_TRUE(faces.solids().empty());
  const PolygonEmitter lamp = PolygonEmitter::fromVertices(
      {{-0.4, -0.3, 2.5}, {-0.4, 0.5, 2.5}, {0.6, 0.5, 2.5}, {0.6, -0.3, 2.5}}, 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  struct Query {
    Vec3d x, n;
  };
  std::vector<Query> queries;
  for (int i = 0; i < 3000; ++i)
    queries.push_back({{u(rng), u(rng), 0}, {0, 0, 1}});
  for (int i = 0; i < 300; ++i) {
    const double y = u(rng) * 0.3;
    queries.push_back({{-0.1 + 1e-8, y, 0}, {0, 0, 1}});  // beside the first box's foot
    queries.push_back({{0.2 - 1e-8, y + 0.3, 0}, {0, 0, 1}});
    queries.push_back({{-1.5, u(rng), 0.5 + u(rng) / 3}, {1, 0, 0}});  // a wall
    queries.push_back({{0.45 + u(rng) / 10, 0.3 + u(rng) / 10, 1.3}, {0, 0, 1}});
    queries.push_back({{1.05 + u(rng) / 10, -0.05 + u(rng) / 10, 0}, {0, 0, 1}});  // under it
  }
  int partial = 0, none = 0;
  for (const Query& q : queries) {
    const OccludedFactor a = occludedFactor(lamp, q.x, q.n, solids, testing::allOccluders(solids));
    const OccludedFactor b = occludedFactor(lamp, q.x, q.n, faces, testing::allOccluders(faces));
    const double scale = polygonFactor(lamp.vertices, lamp.normal, q.x, q.n);
    ASSERT_NEAR(a.factor, b.factor, 1e-11 * scale + 1e-15) << q.x.x << " " << q.x.y << " " << q.x.z;
    ASSERT_EQ(a.visibility, b.visibility) << q.x.x << " " << q.x.y << " " << q.x.z;
    partial += a.visibility == Visibility::kPartial;
    none += a.visibility == Visibility::kNone;
  }
  EXPECT_GT(partial, 500);
  EXPECT_GT(none, 100);
}

}  // namespace
}  // namespace isolux
