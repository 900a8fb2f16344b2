// The disc kernel against many-sided polygons, the isolux-sphere property
// (seed Sec. 3.1, Eq. (1)), and the geometric maximum (Lemma 1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "helpers.h"
#include "sampling/disc_maximum.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

// A regular k-gon inscribed in the disc, counter-clockwise seen from the front.
PolygonEmitter inscribed(const DiscEmitter& d, int k) {
  Vec3d u, v;
  orthonormalBasis(d.normal, u, v);
  std::vector<Vec3d> vertices;
  for (int i = 0; i < k; ++i) {
    const double a = 2 * std::numbers::pi * i / k;
    vertices.push_back(d.center + (u * std::cos(a) + v * std::sin(a)) * d.radius);
  }
  return PolygonEmitter::fromVertices(vertices, d.radiance);
}

// The inscribed k-gon converges like 1/k^2; Richardson extrapolation of k
// and 2k leaves O(1/k^4).
double polygonLimit(const DiscEmitter& d, const Vec3d& x, const Vec3d& n, int k = 2048) {
  const double gk = irradiance(inscribed(d, k), x, n);
  const double g2k = irradiance(inscribed(d, 2 * k), x, n);
  return (4 * g2k - gk) / 3;
}

TEST(Disc, MatchesManySidedPolygons) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  int straddling = 0;
  for (int i = 0; i < 120; ++i) {
    const DiscEmitter d{
        {0, 0, 1}, normalize(Vec3d{0.4 * u(rng), 0.4 * u(rng), -1}), 0.1 + std::abs(u(rng)), 1.0};
    const Vec3d x{1.5 * u(rng), 1.5 * u(rng), -0.6 * std::abs(u(rng))};
    const double tilt = i % 2 ? 0.2 : 2.5;
    const Vec3d n = normalize(Vec3d{tilt * u(rng), tilt * u(rng), 1});
    const double exact = irradiance(d, x, n);
    const double reference = polygonLimit(d, x, n);
    EXPECT_NEAR(exact, reference, 1e-9 * std::max(reference, 1e-3)) << "config " << i;
    // Count configurations where the horizon cuts the rim.
    Vec3d a, b;
    orthonormalBasis(d.normal, a, b);
    int above = 0;
    for (int k = 0; k < 64; ++k) {
      const double t = 2 * std::numbers::pi * k / 64;
      above += dot(n, d.center + (a * std::cos(t) + b * std::sin(t)) * d.radius - x) > 0;
    }
    straddling += above > 0 && above < 64;
  }
  EXPECT_GE(straddling, 12);
}

TEST(Disc, NearTheRimAndCloseToThePlane) {
  // Polygons converge slowly where the point is as close to the rim as their
  // edges are long: these cases use 2^18-gons.
  const DiscEmitter d{{0, 0, 0}, {0, 0, -1}, 1.0, 1.0};
  for (double rho : {0.0, 0.5, 0.999, 1.001, 2.0})
    for (double h : {1e-3, 0.1}) {
      for (const Vec3d n : {Vec3d{0, 0, 1}, normalize(Vec3d{1, 0, 0.5})}) {
        const Vec3d x{rho, 0, -h};
        const double exact = irradiance(d, x, n);
        EXPECT_TRUE(std::isfinite(exact));
        EXPECT_NEAR(exact, polygonLimit(d, x, n, 1 << 17), 1e-9) << rho << ' ' << h;
      }
    }
  // Right at the rim and 1e-9 above the plane: finite, and between the
  // limits 0 and pi.
  for (const Vec3d x :
       {Vec3d{1, 0, -1e-9}, Vec3d{0.3, 0.2, -1e-12}, Vec3d{1.0 + 1e-12, 0, -1e-12}}) {
    const double g = irradiance(d, x, {0, 0, 1});
    EXPECT_TRUE(std::isfinite(g) && g >= 0 && g <= std::numbers::pi) << x;
  }
}

TEST(Disc, IsoluxSpheresCarryConstantAxialIrradiance) {
  // On the sphere through the rim centred at c + s w, a receiver facing the
  // disc (normal -w) receives (pi L / 2)(1 - s / R), R = sqrt(a^2 + s^2).
  const double a = 0.7;
  const DiscEmitter d{{0, 0, 0}, {0, 0, -1}, a, 1.0};
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0, 1);
  for (double s : {-2.0, -0.3, 0.0, 0.5, 3.0}) {
    const double R = std::sqrt(a * a + s * s);
    const double expected = 0.5 * std::numbers::pi * (1 - s / R);
    for (int i = 0; i < 20; ++i) {
      // A random point of the sphere's cap in front of the disc (z < 0).
      const double phi = 2 * std::numbers::pi * u(rng);
      const double zc = -s;  // centre at (0, 0, -s): w = -z
      const double zmin = zc - R, zmax = 0;
      const double z = zmin + (zmax - zmin) * u(rng) * 0.999;
      const double rr = std::sqrt(std::max(0.0, R * R - (z - zc) * (z - zc)));
      const Vec3d x{rr * std::cos(phi), rr * std::sin(phi), z};
      EXPECT_NEAR(irradiance(d, x, {0, 0, 1}), expected, 1e-12) << s;
    }
  }
}

TEST(Disc, IsoluxTangencyIsTheMaximumOnAParallelPlane) {
  const DiscEmitter d{{0.3, -0.2, 2}, {0, 0, -1}, 0.5, 1.0};
  const Plane floor = Plane::throughPoint({0, 0, 1}, {0, 0, 0});
  const std::optional<Vec3d> p = discIsoluxTangency(d, floor);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.3, 1e-14);
  EXPECT_NEAR(p->y, -0.2, 1e-14);
  EXPECT_NEAR(p->z, 0.0, 1e-14);
}

TEST(Disc, MaximumOnTiltedPlanesAgreesWithDenseSearch) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 30; ++i) {
    const DiscEmitter d{{0, 0, 1.5},
                        normalize(Vec3d{0.5 * u(rng), 0.5 * u(rng), -1}),
                        0.3 + 0.5 * std::abs(u(rng)),
                        1.0};
    const Vec3d n = normalize(Vec3d{0.4 * u(rng), 0.4 * u(rng), 1});
    const Plane plane = Plane::throughPoint(n, {0, 0, 0});
    EvaluationCounter counter;
    const std::optional<PlaneMaximum> m = discMaximumOnPlane(d, plane, counter);
    ASSERT_TRUE(m) << i;
    EXPECT_NEAR(plane.signedDistance(m->point), 0, 1e-12);
    // No point of a fine grid around it is brighter, and its neighbours
    // are all darker (a local maximum).
    Vec3d a, b;
    orthonormalBasis(n, a, b);
    double best = 0;
    for (int gx = -60; gx <= 60; ++gx)
      for (int gy = -60; gy <= 60; ++gy)
        best = std::max(best, irradiance(d, m->point + a * (gx * 0.05) + b * (gy * 0.05), n));
    EXPECT_GE(m->irradiance, best - 1e-14);
    for (double step : {1e-4, -1e-4}) {
      EXPECT_LE(irradiance(d, m->point + a * step, n), m->irradiance);
      EXPECT_LE(irradiance(d, m->point + b * step, n), m->irradiance);
    }
    EXPECT_LT(m->iterations, 20);
  }
}

}  // namespace
}  // namespace isolux
