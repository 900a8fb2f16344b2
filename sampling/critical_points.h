// The critical points of E(t) on a line (seed Sec. 3.2, 4.2, 6): the maximum
// t_m and the inflection points t_1 < t_m < t_2, which split [0, 1] into
// regions where E is monotone and either convex or concave.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sampling/line_function.h"

namespace isolux {

struct CriticalPoints {
  // The maximum, when it lies inside (0, 1): E'(0) > 0 > E'(1).
  std::optional<double> tMax;
  // Position of the largest value (tMax, or an end of the segment).
  double tPeak = 0;
  std::vector<double> inflections;  // sorted; roots of E'' found in (0, 1)
  int maximumIterations = 0;        // derivative evaluations spent on t_m
  int inflectionIterations = 0;     // on t_1 and t_2 together
  bool geometricStart = false;      // t_m started from the isolux tangency (discs)
  // Empty when the end samples agree with one maximum and two inflections;
  // otherwise why they do not (the caller falls back to the generic scheme).
  std::string problem;
};

// Finds t_m by safeguarded Newton on E' (exact E'' from the jets; Boost's
// newton_raphson_iterate keeps the bracket) and t_1, t_2 by TOMS 748 on E''
// in the brackets [0, t_m] and [t_m, 1]. Tolerance: 1e-12 in t.
CriticalPoints findCriticalPoints(LineSampler& sampler);

// Where the emitter's maximum on the line should be: the isolux tangency of
// the emitter (a disc) or of its equal-area disc (a polygon), if inside (0, 1).
std::optional<double> geometricPeakGuess(const LineFunction& f, std::size_t emitter);

// For a disc: the point of the line where the smallest isolux sphere
// (sphere through the rim, seed Sec. 3.1) touches it, as a parameter t;
// exact maximum of E on the line for a receiver parallel to the disc.
std::optional<double> discLineTangency(const DiscEmitter& disc, const Vec3d& from, const Vec3d& to);

}  // namespace isolux
