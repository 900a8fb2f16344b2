// Exact derivatives along receiver lines (forward-mode jets through the
// kernel) against finite differences, which appear only here.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "helpers.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

// Fourth-order central difference of f at t with step h.
template <class F>
double centralDifference(F f, double t, double h) {
  return (f(t - 2 * h) - 8 * f(t - h) + 8 * f(t + h) - f(t + 2 * h)) / (12 * h);
}

// E' against differences of E, and E'' against differences of the jets' E'
// (differencing E twice would amplify the kernel's rounding by 1/h^2). The
// tolerance adds the differences' own error, estimated from two steps, and
// their rounding noise: the kernel is accurate to about 1e-10 relative in
// its worst-conditioned cases (a disc barely above the horizon).
void checkAgainstFiniteDifferences(const Emitter& e, const Vec3d& o, const Vec3d& d, const Vec3d& n,
                                   double t, const char* what) {
  const LineDerivatives jet = irradianceAlongLine(e, o, d, n, t);
  // The jet's value runs through plain (uncompensated) arithmetic: it agrees
  // with the production kernel to rounding, not bit for bit.
  const double value = irradiance(e, o + d * t, n);
  EXPECT_NEAR(jet.value, value, 1e-12 * std::abs(value) + 1e-15) << what;
  auto f = [&](double s) { return irradiance(e, o + d * s, n); };
  auto fp = [&](double s) { return irradianceAlongLine(e, o, d, n, s).first; };
  const double h = 1e-3;
  const double d1 = centralDifference(f, t, h / 2), d1Coarse = centralDifference(f, t, h);
  const double d2 = centralDifference(fp, t, h / 2), d2Coarse = centralDifference(fp, t, h);
  const double scale = std::abs(jet.value) + std::abs(jet.first) + std::abs(jet.second);
  EXPECT_NEAR(jet.first, d1,
              1e-8 * scale + 2 * std::abs(d1 - d1Coarse) + 1e-10 * std::abs(value) / h)
      << what << " t=" << t;
  EXPECT_NEAR(jet.second, d2,
              1e-8 * scale + 2 * std::abs(d2 - d2Coarse) + 1e-10 * std::abs(jet.first) / h)
      << what << " t=" << t;
}

TEST(Derivatives, PolygonAlongRandomLines) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const Emitter e = PolygonEmitter::fromVertices(testing::randomConvexDown(rng, 3 + i % 5, 1), 3);
    const Vec3d o{2 * u(rng), 2 * u(rng), -0.3 - std::abs(u(rng))};
    const Vec3d n = normalize(Vec3d{u(rng), u(rng), 1.2});
    // Lines in the receiver plane.
    Vec3d d = cross(n, testing::randomUnit(rng));
    d = normalize(d);
    checkAgainstFiniteDifferences(e, o, d, n, 0.1 * u(rng), "polygon");
  }
}

TEST(Derivatives, PolygonWithHorizonClipping) {
  // A vertical receiver next to a horizontal lamp: the horizon cuts the lamp
  // and the clipped vertices move with the receiver point.
  const Emitter e = PolygonEmitter::fromVertices(testing::rectangleDown(-1, 1, -1, 1, 1), 1);
  const Vec3d n = normalize(Vec3d{1, 0, 0.2});
  for (double t = -0.8; t <= 0.8; t += 0.05)
    checkAgainstFiniteDifferences(e, {0.2, 0, 0}, {0, 0.6, 0.3}, n, t, "clipped polygon");
}

TEST(Derivatives, DiscAlongRandomLines) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const Vec3d normal = normalize(Vec3d{0.3 * u(rng), 0.3 * u(rng), -1});
    const Emitter e = DiscEmitter{{0, 0, 1}, normal, 0.2 + std::abs(u(rng)), 2};
    const Vec3d o{2 * u(rng), 2 * u(rng), -0.5 * std::abs(u(rng))};
    // Half of the normals tilt enough for the horizon to cut the disc.
    const double tilt = i % 2 ? 0.3 : 3.0;
    const Vec3d n = normalize(Vec3d{tilt * u(rng), tilt * u(rng), 1});
    const Vec3d d = normalize(cross(n, testing::randomUnit(rng)));
    checkAgainstFiniteDifferences(e, o, d, n, 0.1 * u(rng), "disc");
  }
}

TEST(Derivatives, AlongALineThroughTheDiscAxis) {
  // The foot of the disc's axis is a special point of the disc formulas
  // (rho = 0); the derivatives there must stay finite and exact.
  const Emitter e = DiscEmitter{{0, 0, 1}, {0, 0, -1}, 0.5, 1};
  for (const Vec3d n : {Vec3d{0, 0, 1}, normalize(Vec3d{1, 0, 0.3})}) {
    const LineDerivatives at = irradianceAlongLine(e, {-0.5, 0, 0}, {1, 0, 0}, n, 0.5);
    EXPECT_TRUE(std::isfinite(at.first) && std::isfinite(at.second));
    checkAgainstFiniteDifferences(e, {-0.5, 0, 0}, {1, 0, 0}, n, 0.5, "through the axis");
  }
}

}  // namespace
}  // namespace isolux
