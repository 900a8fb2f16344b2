#include "core/quadrature.h"

#include <array>
#include <cmath>
#include <mutex>
#include <numbers>
#include <vector>

#include "core/error.h"

namespace isolux {

namespace {

struct Rule {
  std::vector<double> nodes, weights;
};

Rule computeRule(int n) {
  Rule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    // Tricomi's initial guess, then Newton on P_n.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-17) break;
    }
    rule.nodes[i] = x;
    rule.weights[i] = 2 / ((1 - x * x) * dp * dp);
  }
  return rule;
}

}  // namespace

GaussLegendreRule gaussLegendre(int n) {
  ISOLUX_CHECK(n >= 1 && n <= 64);
  static std::array<Rule, 65> rules;
  static std::array<std::once_flag, 65> once;
  std::call_once(once[n], [n] { rules[n] = computeRule(n); });
  return {rules[n].nodes, rules[n].weights};
}

}  // namespace isolux
