// Gauss-Legendre quadrature nodes and weights on [-1, 1].
#pragma once

#include <span>

namespace isolux {

struct GaussLegendreRule {
  std::span<const double> nodes;
  std::span<const double> weights;
};

// The n-point rule (n in [1, 64]), computed once by Newton's method on the
// Legendre polynomial to full double precision, then cached.
GaussLegendreRule gaussLegendre(int n);

}  // namespace isolux
