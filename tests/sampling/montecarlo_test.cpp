// Lambert's formula against Monte Carlo area sampling of the irradiance
// integral E = L int cos(theta_r) cos(theta_e) / r^2 dA, with the receiver's
// horizon (cos(theta_r) clamped at 0) and one-sided emission.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/polygon.h"
#include "helpers.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

struct Estimate {
  double mean, standardError;
};

// Uniform area sampling of a convex polygon (fan triangulation, triangles
// chosen by area).
Estimate monteCarlo(const PolygonEmitter& e, const Vec3d& x, const Vec3d& n, int samples,
                    std::mt19937_64& rng) {
  std::vector<double> cdf;
  double total = 0;
  for (std::size_t i = 1; i + 1 < e.vertices.size(); ++i) {
    total += 0.5 * length(cross(e.vertices[i] - e.vertices[0], e.vertices[i + 1] - e.vertices[0]));
    cdf.push_back(total);
  }
  std::uniform_real_distribution<double> u(0, 1);
  double sum = 0, sum2 = 0;
  for (int s = 0; s < samples; ++s) {
    const double pick = u(rng) * total;
    std::size_t t = 0;
    while (t + 1 < cdf.size() && cdf[t] < pick)
      ++t;
    double b1 = u(rng), b2 = u(rng);
    if (b1 + b2 > 1) {
      b1 = 1 - b1;
      b2 = 1 - b2;
    }
    const Vec3d& a = e.vertices[0];
    const Vec3d y = a + (e.vertices[t + 1] - a) * b1 + (e.vertices[t + 2] - a) * b2;
    const Vec3d d = y - x;
    const double r2 = lengthSquared(d);
    const double cr = std::max(0.0, dot(n, d)) / std::sqrt(r2);
    const double ce = std::max(0.0, -dot(e.normal, d)) / std::sqrt(r2);
    const double f = e.radiance * cr * ce / r2 * total;
    sum += f;
    sum2 += f * f;
  }
  const double mean = sum / samples;
  const double var = (sum2 / samples - mean * mean) / (samples - 1);
  return {mean, std::sqrt(std::max(var, 0.0))};
}

TEST(MonteCarlo, TiltedAndHorizonClippedConfigurations) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1, 1);
  int clipped = 0;
  for (int i = 0; i < 40; ++i) {
    const PolygonEmitter e =
        PolygonEmitter::fromVertices(testing::randomConvexDown(rng, 3 + i % 4, 1.0), 2.5);
    const Vec3d x{u(rng), u(rng), -0.1 - 0.5 * std::abs(u(rng))};
    // Strongly tilted normals: many of these cut the emitter with the horizon.
    const Vec3d n = normalize(Vec3d{2 * u(rng), 2 * u(rng), 0.3 + std::abs(u(rng))});
    int below = 0;
    for (const Vec3d& v : e.vertices)
      below += dot(n, v - x) < 0;
    clipped += below > 0 && below < static_cast<int>(e.vertices.size());
    const Estimate mc = monteCarlo(e, x, n, 200000, rng);
    const double exact = irradiance(e, x, n);
    EXPECT_LE(std::abs(exact - mc.mean), 4 * mc.standardError + 1e-12)
        << "config " << i << ": exact " << exact << " mc " << mc.mean << " +- " << mc.standardError;
  }
  EXPECT_GE(clipped, 10) << "the set must exercise horizon clipping";
}

}  // namespace
}  // namespace isolux
