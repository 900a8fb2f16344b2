// Error bounds for linear and quadratic interpolants on an interval where E
// is monotone and either convex or concave (seed Sec. 5.2, Fig. 6).
//
// With E and E' known at both ends, convexity confines E to an envelope:
// for concave E, chord <= E <= min(tangent at a, tangent at b); for convex
// E, max(tangents) <= E <= chord. Any interpolant P is then within
//   max over [a, b] of max(upper - P, P - lower)
// of E. For the chord this is the seed's tangent-intersection bound
// (Fig. 6c); for a parabola it is the seed's two-sided bound (Fig. 6b),
// made rigorous: the seed's max |C - Q| (cubic against parabola, Sec. 5.1)
// measures the distance to the Hermite cubic, not to E.
#pragma once

#include "sampling/line_function.h"
#include "sampling/piecewise.h"

namespace isolux {

enum class Curvature { kConvex = 1, kConcave = -1 };

// The bound above for the segment p on [a.t, b.t]; 0 when p is the chord of
// a linear E. Requires E convex (or concave) on [a.t, b.t].
double envelopeBound(const LineSample& a, const LineSample& b, Curvature curvature,
                     const Segment& p);

// The parabola of seed Sec. 5.1: through E(a), E(b) and the cubic Hermite
// interpolant C of E(a), E(b), E'(a), E'(b) at the interval's midpoint.
// That midpoint is the seed's u*: Q_u = chord + k(u) s(s - 1) with k linear
// in u, and the k minimizing the integral of (C - Q_u)^2 (Eq. (4)) is
// k(1/2) exactly (derivation in docs/line-sampling.md).
Segment hermiteParabola(const LineSample& a, const LineSample& b);

// True when a quadratic segment has its extremum strictly inside its
// interval: such a parabola is not monotone and is rejected (Sec. 5.1, 5.2).
bool extremumInside(const Segment& p);

}  // namespace isolux
