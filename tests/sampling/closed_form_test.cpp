// Lambert's formula against closed forms, invariances and additivity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "helpers.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

using testing::cornerParallelFactor;
using testing::parallelRectangleFactor;
using testing::rectangleDown;

double polygonG(const std::vector<Vec3d>& v, const Vec3d& x, const Vec3d& n) {
  return irradiance(PolygonEmitter::fromVertices(v, 1.0), x, n);
}

TEST(ClosedForm, ParallelRectangleNormalThroughCorner) {
  for (double a : {0.1, 1.0, 3.0})
    for (double b : {0.2, 1.0, 7.0})
      for (double h : {0.01, 0.5, 2.0, 100.0}) {
        const double g = polygonG(rectangleDown(0, a, 0, b, h), {0, 0, 0}, {0, 0, 1});
        EXPECT_NEAR(g, cornerParallelFactor(a, b, h), 1e-14 * cornerParallelFactor(a, b, h))
            << a << ' ' << b << ' ' << h;
      }
}

TEST(ClosedForm, ParallelRectangleBySummedQuadrants) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 500; ++i) {
    double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
    if (x0 > x1) std::swap(x0, x1);
    if (y0 > y1) std::swap(y0, y1);
    const double h = 0.05 + std::abs(u(rng));
    const double expected = parallelRectangleFactor(x0, x1, y0, y1, h);
    const double g = polygonG(rectangleDown(x0, x1, y0, y1, h), {0, 0, 0}, {0, 0, 1});
    // The oracle itself is a signed sum of four corner terms up to 1/4 each,
    // so its own rounding is absolute, about 1e-16.
    EXPECT_NEAR(g, expected, 1e-13 * expected + 2e-15);
  }
}

TEST(ClosedForm, PerpendicularRectangleSharingAnEdgeLine) {
  // Receiver at the origin with normal +z; rectangle in the plane y = d,
  // x in [0, a], z in [0, c], facing the receiver (-y). Its bottom edge lies
  // in the receiver's plane. From the contour integral:
  // G = (1/2) [atan(X) - atan(X / sqrt(1 + Y^2)) / sqrt(1 + Y^2)], X = a/d, Y = c/d.
  for (double a : {0.3, 1.0, 4.0})
    for (double c : {0.1, 1.0, 10.0})
      for (double d : {0.2, 1.0, 3.0}) {
        const std::vector<Vec3d> v = {{0, d, 0}, {a, d, 0}, {a, d, c}, {0, d, c}};
        const double X = a / d, Y = c / d, s = std::sqrt(1 + Y * Y);
        const double expected = 0.5 * (std::atan(X) - std::atan(X / s) / s);
        EXPECT_NEAR(polygonG(v, {0, 0, 0}, {0, 0, 1}), expected, 1e-14)
            << a << ' ' << c << ' ' << d;
      }
}

TEST(ClosedForm, OnAxisDisc) {
  for (double r : {0.01, 1.0, 5.0})
    for (double h : {0.001, 0.3, 1.0, 50.0}) {
      const DiscEmitter disc{{0, 0, h}, {0, 0, -1}, r, 1.0};
      const double expected = std::numbers::pi * r * r / (h * h + r * r);
      EXPECT_NEAR(irradiance(disc, {0, 0, 0}, {0, 0, 1}), expected, 1e-14 * expected);
    }
}

TEST(Invariance, RigidMotionsAndUniformScaling) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const std::vector<Vec3d> base = testing::randomConvexDown(rng, 3 + i % 6, 1.0);
    const Vec3d x{u(rng), u(rng), -0.2 - std::abs(u(rng))};
    const Vec3d n = normalize(Vec3d{0.5 * u(rng), 0.5 * u(rng), 1.0});
    const double g0 = polygonG(base, x, n);
    const testing::Rotation rot = testing::randomRotation(rng);
    const Vec3d shift{10 * u(rng), 10 * u(rng), 10 * u(rng)};
    const double scale = std::pow(10.0, 3 * u(rng));
    std::vector<Vec3d> moved;
    for (const Vec3d& v : base)
      moved.push_back(rot(v) * scale + shift);
    const double g1 = polygonG(moved, rot(x) * scale + shift, rot(n));
    // Rounding the moved coordinates perturbs the geometry by about
    // 1e-16 |shift| / scale relative to its size; that bounds the change,
    // with an absolute floor for the edge terms' own rounding.
    EXPECT_NEAR(g1, g0, 1e-13 * (1 + length(shift) / scale) * g0 + 1e-15);
  }
}

TEST(Additivity, NonConvexPolygonEqualsSumOverItsTriangles) {
  // A star-shaped, strongly non-convex polygon, and its fan triangulation
  // from the kernel point (0, 0).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const int k = 12;
  std::vector<Vec3d> star;
  for (int i = k - 1; i >= 0; --i) {
    const double a = 2 * std::numbers::pi * i / k;
    const double r = (i % 2 ? 0.3 : 1.0) * (0.8 + 0.4 * u(rng));
    star.push_back({r * std::cos(a), r * std::sin(a), 1.0});
  }
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3d x{2 * u(rng) - 1, 2 * u(rng) - 1, -u(rng)};
    // Tilted normals make the horizon clip the star and its triangles.
    const Vec3d n = normalize(Vec3d{3 * (u(rng) - 0.5), 3 * (u(rng) - 0.5), 1.0});
    double sum = 0;
    for (int i = 0; i < k; ++i)
      sum += polygonG({{0, 0, 1}, star[i], star[(i + 1) % k]}, x, n);
    EXPECT_NEAR(polygonG(star, x, n), sum, 1e-13);
  }
}

TEST(Additivity, AdjacentEmittersSuperpose) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Vec3d x{2 * u(rng), 2 * u(rng), -std::abs(u(rng))};
    const Vec3d n = normalize(Vec3d{u(rng), u(rng), 0.5 + std::abs(u(rng))});
    const double whole = polygonG(rectangleDown(-1, 1, -1, 1, 0.5), x, n);
    const double left = polygonG(rectangleDown(-1, 0.25, -1, 1, 0.5), x, n);
    const double right = polygonG(rectangleDown(0.25, 1, -1, 1, 0.5), x, n);
    EXPECT_NEAR(whole, left + right, 1e-14);
  }
}

TEST(OneSided, BehindTheEmitterIsDark) {
  const std::vector<Vec3d> lamp = rectangleDown(-1, 1, -1, 1, 1.0);
  EXPECT_EQ(polygonG(lamp, {0, 0, 2}, {0, 0, -1}), 0.0);       // above, facing it
  EXPECT_EQ(polygonG(lamp, {0.3, 0.2, 1.0}, {0, 0, 1}), 0.0);  // in its plane
  EXPECT_GT(polygonG(lamp, {0, 0, 1 - 1e-12}, {0, 0, 1}), 0.0);
  // Facing away: the emitter is below the horizon.
  EXPECT_EQ(polygonG(lamp, {0, 0, 0}, {0, 0, -1}), 0.0);
}

TEST(Horizon, ContinuousAsTheEmitterCrossesTheHorizon) {
  // Rotate the receiver normal through the angle where the horizon starts to
  // cut the emitter: E changes continuously and tends to zero.
  const std::vector<Vec3d> lamp = rectangleDown(1, 2, -0.5, 0.5, 1.0);
  double previous = polygonG(lamp, {0, 0, 0}, {0, 0, 1});
  for (int i = 1; i <= 2000; ++i) {
    const double a = std::numbers::pi * 0.5 * i / 2000 * 1.2;
    const double g = polygonG(lamp, {0, 0, 0}, {-std::sin(a), 0, std::cos(a)});
    EXPECT_LE(std::abs(g - previous), 2e-3);
    EXPECT_GE(g, 0.0);
    previous = g;
  }
  EXPECT_EQ(previous, 0.0);
}

}  // namespace
}  // namespace isolux
