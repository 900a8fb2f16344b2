// The critical points of E(t) on a line (seed Sec. 3.2, 4.2, 6): the maximum
// t_m and the inflection points t_1 < t_m < t_2, which split [0, 1] into
// regions where E is monotone and either convex or concave.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sampling/line_function.h"

namespace isolux {

struct CriticalPoints {
  // The maximum, when it lies inside (0, 1): E'(0) > 0 > E'(1).
  std::optional<double> tMax;
  // Position of the largest value (tMax, or an end of the segment).
  double tPeak = 0;
  std::vector<double> inflections;  // sorted; roots of E'' found in (0, 1)
  // With a bracket rule (CriticalPointSearch): the bracket [t_lo, t_hi] in
  // which each inflection was left, sorted, one per entry of `inflections`
  // (which then holds the brackets' midpoints). Empty otherwise.
  std::vector<std::pair<double, double>> inflectionBrackets;
  // The maximum lies inside (0, 1) at a point not located: tPeak is then a
  // sample on its concave side (E'' < 0) above both ends, tMax empty.
  bool maximumBracketed = false;
  int maximumIterations = 0;     // derivative evaluations spent on t_m
  int inflectionIterations = 0;  // on t_1 and t_2 together
  bool geometricStart = false;   // t_m started from the isolux tangency (discs)
  // Empty when the end samples agree with one maximum and two inflections;
  // otherwise why they do not (the caller falls back to the generic scheme).
  std::string problem;
};

// How precisely the critical points are needed. The bounds of the line
// reconstruction need only the regions' shapes, not the points themselves:
// a concave central region needs no maximum inside it, and an inflection
// can be left in any bracket short enough that the chord across it meets
// the tolerance (its bound from the slopes, inflectionBracketBound).
struct CriticalPointSearch {
  // Empty: every critical point to 1e-12 (maximum) and 1e-9 (inflections)
  // in t. Otherwise the error allowed (W/m^2) on a piece whose smaller end
  // value is the argument: the maximum is not located when the geometric
  // guess already lies above both ends on its concave side, and an
  // inflection search stops as soon as the chord across its bracket, E
  // monotone there, has its bound within this allowance.
  std::function<double(double smallerValue)> allowance;
};

// Finds t_m by safeguarded Newton on E' (exact E'' from the jets; Boost's
// newton_raphson_iterate keeps the bracket) and t_1, t_2 by TOMS 748 on E''
// in the brackets [0, t_m] and [t_m, 1]. Tolerance: 1e-12 in t, or as
// `search` allows.
CriticalPoints findCriticalPoints(LineSampler& sampler, const CriticalPointSearch& search = {});

// The chord's error across a bracket [lo, hi] holding exactly one
// inflection of a monotone E (E'' of opposite signs at the ends, E' of one
// sign): E' is unimodal there, so |E'| >= m = min(|E'(lo)|, |E'(hi)|), E lies
// between E(lo) + m (t - lo) and E(hi) - m (hi - t) (for E increasing), and
// the chord is within |E(hi) - E(lo)| - m (hi - lo) of E. Near the
// inflection E' is flat, so this shrinks as the cube of the bracket.
double inflectionBracketBound(const LineSample& lo, const LineSample& hi);

// Where the emitter's maximum on the line should be: the isolux tangency of
// the emitter (a disc) or of its equal-area disc (a polygon), if inside (0, 1).
std::optional<double> geometricPeakGuess(const LineFunction& f, std::size_t emitter);

// For a disc: the point of the line where the smallest isolux sphere
// (sphere through the rim, seed Sec. 3.1) touches it, as a parameter t;
// exact maximum of E on the line for a receiver parallel to the disc.
std::optional<double> discLineTangency(const DiscEmitter& disc, const Vec3d& from, const Vec3d& to);

}  // namespace isolux
