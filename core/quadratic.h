// Real roots of a x^2 + b x + c = 0.
#pragma once

#include <cmath>

namespace isolux {

struct QuadraticRoots {
  int count = 0;
  double root[2] = {0, 0};
};

// Without cancellation (the root of larger magnitude first from
// q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2, the other as c / q). |a| below
// `linear` counts as 0 and the equation as linear.
inline QuadraticRoots solveQuadratic(double a, double b, double c, double linear = 1e-14) {
  QuadraticRoots r;
  if (std::abs(a) < linear) {
    if (b != 0) r.root[r.count++] = -c / b;
    return r;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return r;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  if (q != 0) {
    r.root[r.count++] = c / q;
    r.root[r.count++] = q / a;
  } else {
    r.root[r.count++] = 0;  // b = 0 and disc = 0: a double root at 0
  }
  return r;
}

}  // namespace isolux
