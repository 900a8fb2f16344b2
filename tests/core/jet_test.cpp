#include "core/jet.h"

#include <gtest/gtest.h>

#include <cmath>

namespace isolux {
namespace {

using J = Jet<double>;

// Central second-order finite differences of a scalar function, as an
// independent check of the jet rules.
template <class F>
void expectMatchesFiniteDifferences(F f, double t, double tol) {
  const J j = f(J::variable(t));
  const double h = 1e-4;
  const double fp = f(J(t + h)).v, fm = f(J(t - h)).v, f0 = f(J(t)).v;
  EXPECT_NEAR(j.v, f0, 1e-15 * std::abs(f0) + 1e-300);
  EXPECT_NEAR(j.d, (fp - fm) / (2 * h), tol * (1 + std::abs(j.d)));
  EXPECT_NEAR(j.dd, (fp - 2 * f0 + fm) / (h * h), 1e3 * tol * (1 + std::abs(j.dd)));
}

TEST(Jet, ElementaryRules) {
  for (double t : {0.3, 1.7, -2.2}) {
    expectMatchesFiniteDifferences([](J x) { return x * x * x - J(2.0) * x; }, t, 1e-7);
    expectMatchesFiniteDifferences([](J x) { return J(1.0) / (x * x + J(1.0)); }, t, 1e-7);
    expectMatchesFiniteDifferences([](J x) { return sqrt(x * x + J(0.5)); }, t, 1e-7);
    expectMatchesFiniteDifferences([](J x) { return atan2(sin(x), x * x + J(1.0)); }, t, 1e-7);
    expectMatchesFiniteDifferences([](J x) { return atan2(J(2.0) + x, J(-1.0)); }, t, 1e-7);
    expectMatchesFiniteDifferences([](J x) { return log1p(x * x) * cos(x); }, t, 1e-7);
    expectMatchesFiniteDifferences([](J x) { return acos(J(0.4) * sin(x)); }, t, 1e-7);
  }
}

TEST(Jet, ExactForPolynomials) {
  // f = 3t^2 + 2t + 1: f' = 6t + 2, f'' = 6, exactly.
  const J t = J::variable(1.5);
  const J f = J(3.0) * t * t + J(2.0) * t + J(1.0);
  EXPECT_DOUBLE_EQ(f.v, 3 * 2.25 + 3 + 1);
  EXPECT_DOUBLE_EQ(f.d, 11.0);
  EXPECT_DOUBLE_EQ(f.dd, 6.0);
}

}  // namespace
}  // namespace isolux
