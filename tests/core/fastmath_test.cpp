#include "core/fastmath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace isolux {
namespace {

double ulpError(double got, double want) {
  if (got == want) return 0;
  const double ulp = std::nextafter(std::abs(want), INFINITY) - std::abs(want);
  return std::abs(got - want) / ulp;
}

TEST(FastMath, AngleOfMatchesAtan2) {
  // Random directions over the half-plane s >= 0, and magnitudes over many
  // decades (the kernel meets both tiny and nearly opposite edges).
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double a = std::numbers::pi * u(rng);
    const double r = std::pow(10.0, 40 * u(rng) - 20);
    const double s = r * std::sin(a), d = r * std::cos(a);
    worst = std::max(worst, ulpError(angleOf(s, d), std::atan2(s, d)));
  }
  std::printf("[fastmath] angleOf worst error against std::atan2: %.2f ulp\n", worst);
  EXPECT_LE(worst, 2.0);
}

TEST(FastMath, AngleOfSpecialValues) {
  EXPECT_EQ(angleOf(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(angleOf(0, -1), std::numbers::pi);
  EXPECT_DOUBLE_EQ(angleOf(1, 0), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(angleOf(1, 1), std::numbers::pi / 4);
  EXPECT_EQ(angleOf(0, 0), 0.0);
  EXPECT_TRUE(std::isnan(angleOf(std::nan(""), 1)));
  // Nearly opposite vectors and nearly parallel ones keep relative accuracy.
  EXPECT_NEAR(angleOf(1e-300, 1), 1e-300, 1e-315);
  EXPECT_DOUBLE_EQ(angleOf(1e-12, -1), std::atan2(1e-12, -1.0));
  // Boundaries of the argument reduction.
  for (double d : {1.0, 1e-5, 1e5}) {
    for (double k : {0.66, 2.41421356237309504880}) {
      const double s = k * d;
      for (double t : {std::nextafter(s, 0.0), s, std::nextafter(s, 2 * s)})
        EXPECT_LE(ulpError(angleOf(t, d), std::atan2(t, d)), 2.0) << t << ' ' << d;
    }
  }
}

}  // namespace
}  // namespace isolux
