// The allocation-free clipping of the backprojection's hot loop
// (meshing/projection.h clipConvexPolygonInto) gives the same doubles as
// core/clip.h's clipConvexPolygon, which the exact oracle's tests were
// written against: random convex polygons against random planes, with
// vertices exactly on the plane too.
#include "meshing/projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/clip.h"

namespace isolux {
namespace {

TEST(Projection, ClippingIntoBuffersEqualsClippingBitForBit) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<double> distances;
  std::vector<Vec3d> out;
  int cut = 0;
  for (int i = 0; i < 5000; ++i) {
    // A convex polygon: points on a tilted ellipse, in angle order.
    const int n = 3 + i % 6;
    const Vec3d centre{unit(rng), unit(rng), unit(rng)};
    std::vector<Vec3d> polygon;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * (k + 0.3 * (unit(rng) + 1)) / n;
      polygon.push_back(centre + Vec3d{std::cos(a), 0.6 * std::sin(a), 0.2 * std::cos(a)});
    }
    Plane plane = Plane::throughPoint(normalize(Vec3d{unit(rng), unit(rng), unit(rng)}), centre);
    if (i % 4 == 0) plane.offset = dot(plane.normal, polygon[0]);  // through a vertex
    const std::vector<Vec3d> expected = clipConvexPolygon(polygon, plane);
    clipConvexPolygonInto(polygon, plane, distances, out);
    ASSERT_EQ(out.size(), expected.size()) << i;
    for (std::size_t k = 0; k < out.size(); ++k) {
      EXPECT_EQ(out[k].x, expected[k].x);
      EXPECT_EQ(out[k].y, expected[k].y);
      EXPECT_EQ(out[k].z, expected[k].z);
    }
    cut += !expected.empty() && expected.size() != polygon.size();
  }
  EXPECT_GT(cut, 1000);
}

}  // namespace
}  // namespace isolux
