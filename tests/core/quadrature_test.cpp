#include "core/quadrature.h"

#include <gtest/gtest.h>

#include <cmath>

namespace isolux {
namespace {

TEST(GaussLegendre, IntegratesPolynomialsExactly) {
  for (int n : {1, 2, 5, 16, 32, 64}) {
    const GaussLegendreRule rule = gaussLegendre(n);
    ASSERT_EQ(rule.nodes.size(), static_cast<std::size_t>(n));
    // An n-point rule is exact for degree 2n - 1.
    for (int degree = 0; degree <= std::min(2 * n - 1, 40); ++degree) {
      double sum = 0;
      for (int k = 0; k < n; ++k)
        sum += rule.weights[k] * std::pow(rule.nodes[k], degree);
      const double exact = degree % 2 == 1 ? 0.0 : 2.0 / (degree + 1);
      EXPECT_NEAR(sum, exact, 1e-14) << "n=" << n << " degree=" << degree;
    }
  }
}

TEST(GaussLegendre, ConvergesForSmoothFunctions) {
  const GaussLegendreRule rule = gaussLegendre(32);
  double sum = 0;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k)
    sum += rule.weights[k] * std::exp(rule.nodes[k]);
  EXPECT_NEAR(sum, std::exp(1.0) - std::exp(-1.0), 1e-14);
}

}  // namespace
}  // namespace isolux

#include "core/quadratic.h"

namespace isolux {
namespace {

TEST(Quadratic, RootsWithoutCancellation) {
  // (x - 1e8)(x - 1e-8): the naive formula loses the small root entirely.
  const QuadraticRoots r = solveQuadratic(1, -(1e8 + 1e-8), 1);
  ASSERT_EQ(r.count, 2);
  const double lo = std::min(r.root[0], r.root[1]), hi = std::max(r.root[0], r.root[1]);
  EXPECT_NEAR(lo, 1e-8, 1e-22);
  EXPECT_NEAR(hi, 1e8, 1e-6);
  EXPECT_EQ(solveQuadratic(1, 0, 1).count, 0);  // no real roots
  const QuadraticRoots linear = solveQuadratic(0, 2, -1);
  ASSERT_EQ(linear.count, 1);
  EXPECT_DOUBLE_EQ(linear.root[0], 0.5);
  const QuadraticRoots zero = solveQuadratic(3, 0, 0);
  ASSERT_GE(zero.count, 1);
  EXPECT_EQ(zero.root[0], 0.0);
}

}  // namespace
}  // namespace isolux
