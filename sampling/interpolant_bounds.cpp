#include "sampling/interpolant_bounds.h"

#include <algorithm>
#include <cmath>

namespace isolux {

namespace {

// max over s in [s0, s1] of q0 + q1 s + q2 s^2.
double maxQuadratic(double q0, double q1, double q2, double s0, double s1) {
  auto f = [&](double s) { return q0 + s * (q1 + s * q2); };
  double m = std::max(f(s0), f(s1));
  if (q2 < 0) {
    const double v = -q1 / (2 * q2);
    if (v > s0 && v < s1) m = std::max(m, f(v));
  }
  return m;
}

}  // namespace

double envelopeBound(const LineSample& a, const LineSample& b, Curvature curvature,
                     const Segment& p) {
  // In the local coordinate s in [0, 1]: tangents T0(s) = e0 + d0 s and
  // T1(s) = e1 + d1 (s - 1), the chord K(s) = e0 + (e1 - e0) s.
  const double h = b.t - a.t;
  const double e0 = a.value, e1 = b.value, d0 = h * a.first, d1 = h * b.first;
  // The tangents meet at s*; inside [0, 1] for a convex or concave E.
  double sStar = 0.5;
  if (d0 != d1) sStar = std::clamp((e1 - e0 - d1) / (d0 - d1), 0.0, 1.0);
  const double c0 = p.c[0], c1 = p.c[1], c2 = p.c[2];
  // Differences line - P as quadratics in s.
  const double kMinusP0 = e0 - c0, kMinusP1 = (e1 - e0) - c1, kMinusP2 = -c2;
  const double t0MinusP0 = e0 - c0, t0MinusP1 = d0 - c1;
  const double t1MinusP0 = e1 - d1 - c0, t1MinusP1 = d1 - c1;
  double bound;
  if (curvature == Curvature::kConcave) {
    // upper = tangents, lower = chord
    bound = std::max({maxQuadratic(t0MinusP0, t0MinusP1, -c2, 0, sStar),
                      maxQuadratic(t1MinusP0, t1MinusP1, -c2, sStar, 1),
                      maxQuadratic(-kMinusP0, -kMinusP1, -kMinusP2, 0, 1)});
  } else {
    // upper = chord, lower = tangents
    bound = std::max({maxQuadratic(kMinusP0, kMinusP1, kMinusP2, 0, 1),
                      maxQuadratic(-t0MinusP0, -t0MinusP1, c2, 0, sStar),
                      maxQuadratic(-t1MinusP0, -t1MinusP1, c2, sStar, 1)});
  }
  return std::max(bound, 0.0);
}

Segment hermiteParabola(const LineSample& a, const LineSample& b) {
  const double h = b.t - a.t;
  const double cubicAtMidpoint = 0.5 * (a.value + b.value) + h * (a.first - b.first) / 8;
  return Segment::quadraticThroughMidpoint(a.t, b.t, a.value, cubicAtMidpoint, b.value);
}

bool extremumInside(const Segment& p) {
  if (p.degree < 2 || p.c[2] == 0) return false;
  const double s = -p.c[1] / (2 * p.c[2]);
  return s > 0 && s < 1;
}

}  // namespace isolux
