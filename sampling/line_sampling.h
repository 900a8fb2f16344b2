// Structured sampling along a line (seed Sections 3 to 5, in one
// dimension): critical points, regions where E is monotone and convex or
// concave, and error-bounded adaptive subdivision into linear and quadratic
// pieces. Also the uniform baselines the seed compares against.
//
// Tolerance (docs/line-sampling.md): relative, with an absolute floor. A
// segment [a, b] is accepted when its error bound B satisfies
//   B <= tolerance * max(min(E(a), E(b)), floor * E_peak),
// E_peak the largest E sampled on the line. In a monotone segment min(E(a),
// E(b)) is the smallest E anywhere on it, so a bound that holds everywhere
// also gives, at every t,
//   |P(t) - E(t)| <= tolerance * max(E(t), floor * E_peak).
// The floor (default 1e-3) lets dark tails terminate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sampling/critical_points.h"
#include "sampling/interpolant_bounds.h"
#include "sampling/line_function.h"
#include "sampling/piecewise.h"

namespace isolux {

struct LineOptions {
  double tolerance = 0.05;  // relative error (0.05 = 5%)
  double floor = 1e-3;      // absolute floor, as a fraction of E_peak
  // An absolute allowance (W/m^2): a segment whose bound is at most this is
  // accepted whatever the relative rule says. 0 = none. Used for the merged
  // interpolant of minor emitters (solver/emitter_split.h), whose share of
  // the error budget is absolute.
  double absolute = 0;
  // Locate the maximum to 1e-12 and the inflections to 1e-9 in t (for
  // reporting them, `isolux line`). Otherwise only as far as the regions'
  // shapes need (CriticalPointSearch), which costs fewer evaluations.
  bool locateCriticalPoints = false;
  double minLength = 1e-10;               // in t: no segment is split below this length
  std::uint64_t maxEvaluations = 100000;  // subdivision stops (not converged) past this
};

// A region between critical points: E monotone (direction +1 increasing,
// -1 decreasing) and convex or concave.
struct LineRegion {
  double t0 = 0, t1 = 0;
  int direction = 0;
  Curvature curvature = Curvature::kConvex;
  bool tail = false;  // an outer region (seed Sec. 5.2), else central (Sec. 5.1)
  // A short bracket around an inflection, one linear piece bounded from the
  // slopes at its ends (inflectionBracketBound); curvature does not apply.
  bool inflection = false;
};

struct LineReconstruction {
  PiecewisePolynomial poly;
  CriticalPoints critical;
  std::vector<LineRegion> regions;
  // True when the structure of the seed was found and verified on every
  // sample: the bounds are then rigorous (they rely on convexity per region).
  bool unimodal = false;
  // Why the generic scheme was used instead, if it was.
  std::string fallback;
  // False if some segment reached minLength with its bound above tolerance.
  bool converged = true;
  double peak = 0;  // E_peak, W/m^2
  EvaluationCounts evaluations;
};

// The structured method: critical points, regions, Sec. 5.1 in central
// regions and Sec. 5.2 in the tails. Falls back to the generic scheme (and
// says so) when the emitters are not one convex polygon or disc, or when
// the samples contradict unimodality.
LineReconstruction reconstructLine(LineFunction& f, const LineOptions& options);

// The generic scheme on its own: midpoint subdivision until three
// consecutive samples agree on the signs of E' and E'', then the Sec. 5.2
// bounds. Bounds assume E'' keeps its sign between such samples.
LineReconstruction reconstructLineGeneric(LineFunction& f, const LineOptions& options);

// Baselines at a given number of value evaluations: uniform piecewise linear
// (samples >= 2) and uniform piecewise quadratic (samples odd, >= 3).
LineReconstruction uniformLinear(LineFunction& f, int samples);
LineReconstruction uniformQuadratic(LineFunction& f, int samples);

// The true error of a reconstruction, by dense evaluation (uncounted):
// max over t of |P(t) - E(t)| and of |P(t) - E(t)| / max(E(t), floor E_peak),
// on `points` equally spaced points plus every knot and midpoint.
struct LineError {
  double maxAbsolute = 0, maxRelative = 0;
  double tAtMaxRelative = 0;
};
LineError measureLineError(const LineFunction& f, const PiecewisePolynomial& p, double floor,
                           int points = 4096);

// The true error of each segment (same metric), for checking bounds.
std::vector<double> segmentErrors(const LineFunction& f, const PiecewisePolynomial& p,
                                  int pointsPerSegment = 64);

}  // namespace isolux
