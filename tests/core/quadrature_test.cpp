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
