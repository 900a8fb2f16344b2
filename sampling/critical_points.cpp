#include "sampling/critical_points.h"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>
#include <utility>

#include <algorithm>
#include "core/polygon.h"
#include "sampling/disc_maximum.h"

namespace isolux {

namespace {

constexpr double kTTolerance = 1e-12;

// Signs with a dead zone: |x| <= zero counts as 0 (E identically zero behind
// the emitter, or a numerically flat plateau).
int sign(double x, double zero) {
  return x > zero ? 1 : (x < -zero ? -1 : 0);
}

// A root of E'' (an extremum of E') bracketed by [lo, hi], E'' of opposite
// signs at the two ends: TOMS 748 (Alefeld, Potra and Shi), Boost's
// bracketing solver.
bool bracketAccepted(const LineSample& lo, const LineSample& hi, const CriticalPointSearch& search,
                     double zero1) {
  const bool monotone =
      (lo.first > zero1 && hi.first > zero1) || (lo.first < -zero1 && hi.first < -zero1);
  return monotone &&
         inflectionBracketBound(lo, hi) <= search.allowance(std::min(lo.value, hi.value));
}

// Where a point source's inflection would be: E ~ (A + x^2)^-2 over a
// parallel receiver, A the squared distance from the source to the line and
// x along it from the source's foot, has E'' = 0 at x^2 = A / 5. The
// emitter's centre stands in for the source; only a start for the search.
std::optional<double> pointSourceInflection(const LineFunction& f, bool beforePeak) {
  if (f.emitters().size() != 1) return std::nullopt;
  const Vec3d centre = std::visit(
      [](const auto& x) -> Vec3d {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, DiscEmitter>) {
          return x.center;
        } else {
          return polygonCentroid(x.vertices);
        }
      },
      f.emitters()[0]);
  const Vec3d D = f.to() - f.from();
  const double len2 = dot(D, D);
  if (!(len2 > 0)) return std::nullopt;
  const double foot = dot(centre - f.from(), D) / len2;
  const Vec3d offset = centre - (f.from() + D * foot);
  const double x = std::sqrt(dot(offset, offset) / 5 / len2);
  return beforePeak ? foot - x : foot + x;
}

// A bracket around the inflection, E'' of opposite signs at its ends, short
// enough for the allowance: the chord's bound across a bracket of width w
// centred on the inflection is about |E'''| w^3 / 12, so two samples about
// an estimate of the root usually close it in one or two rounds. The first
// estimate is the point source's, then the secant of E'' through the last
// two samples (close together, where E'' is nearly linear).
std::optional<std::pair<LineSample, LineSample>> guessBracket(LineSampler& sampler, LineSample lo,
                                                              LineSample hi,
                                                              const CriticalPointSearch& search,
                                                              double zero1, int& iterations) {
  const bool rising = lo.second > 0;  // convex before, concave after: left of the peak
  // NaN: no estimate, regula falsi on the bracket.
  double estimate = pointSourceInflection(sampler.function(), rising)
                        .value_or(std::numeric_limits<double>::quiet_NaN());
  double third = 0;  // |E'''| estimate, per unit t^3
  for (int round = 0; round < 3; ++round) {
    const double width = hi.t - lo.t;
    if (!(width > 0)) return std::nullopt;
    if (!(third > 0)) third = std::abs(hi.second - lo.second) / width;
    if (!(third > 0)) return std::nullopt;
    const double root = estimate > lo.t && estimate < hi.t
                            ? estimate
                            : lo.t + width * lo.second / (lo.second - hi.second);
    const double allowed = search.allowance(std::min(lo.value, hi.value));
    const double w = std::min(0.7 * std::cbrt(12 * allowed / third), 0.5 * width);
    const double a = std::max(root - 0.5 * w, lo.t + 0.02 * width);
    const double b = std::min(root + 0.5 * w, hi.t - 0.02 * width);
    if (!(a < b)) return std::nullopt;
    const LineSample sa = sampler.at(a), sb = sampler.at(b);
    iterations += 2;
    const bool aSide = (sa.second > 0) == (lo.second > 0);
    const bool bSide = (sb.second > 0) == (lo.second > 0);
    if (aSide && !bSide) {
      lo = sa;
      hi = sb;
    } else if (aSide) {
      lo = sb;  // the root lies beyond both samples
    } else {
      hi = sa;
    }
    if (bracketAccepted(lo, hi, search, zero1)) return std::make_pair(lo, hi);
    const double slope = (sb.second - sa.second) / (b - a);
    estimate = std::numeric_limits<double>::quiet_NaN();
    if (slope != 0 && std::isfinite(slope)) {
      estimate = b - sb.second / slope;
      third = std::abs(slope);
    }
  }
  return std::nullopt;
}

// [lo, hi], with E'' of opposite signs at its ends, narrowed to the first
// two consecutive samples already taken inside it between which E''
// changes sign.
void narrowToSampledSignChange(const LineSampler& sampler, LineSample& lo, LineSample& hi) {
  for (const LineSample& s : sampler.samples()) {
    if (s.t <= lo.t || s.t >= hi.t) continue;
    if ((s.second > 0) == (lo.second > 0)) {
      lo = s;
    } else {
      hi = s;
      break;
    }
  }
}

std::pair<double, double> inflectionIn(LineSampler& sampler, LineSample lo, LineSample hi,
                                       const CriticalPointSearch& search, int& iterations) {
  // Inflections only split regions: any point within 1e-9 of t_1 does, or
  // any bracket across which the chord is close enough to E.
  constexpr double kTolerance = 1e-9;
  const double zero1 = 1e-10 * sampler.maxValue();
  if (search.allowance) {
    if (const auto bracket = guessBracket(sampler, lo, hi, search, zero1, iterations))
      return {bracket->first.t, bracket->second.t};
    // Continue from the narrowest bracket the guesses left.
    narrowToSampledSignChange(sampler, lo, hi);
  }
  std::uintmax_t maxIter = 100;
  auto f = [&](double t) { return sampler.at(t).second; };
  const auto tol = [&](double a, double b) {
    if (std::abs(b - a) <= kTolerance) return true;
    if (!search.allowance) return false;
    // TOMS 748 keeps its bracket's ends among the points it evaluated.
    const std::optional<LineSample> sa = sampler.nearest(a, a, a), sb = sampler.nearest(b, b, b);
    return sa && sb && bracketAccepted(*sa, *sb, search, zero1);
  };
  const std::pair<double, double> r =
      boost::math::tools::toms748_solve(f, lo.t, hi.t, lo.second, hi.second, tol, maxIter);
  iterations += static_cast<int>(maxIter);
  return r;
}

// The root of E' in [lo.t, hi.t] (E'(lo) > 0 > E'(hi)): Newton steps with
// the exact E'' while they stay inside the shrinking bracket and E'' < 0
// (the concave side of the maximum, where Newton converges), bisection
// otherwise (after Numerical Recipes' rtsafe).
double maximumIn(LineSampler& sampler, LineSample lo, LineSample hi, double guess) {
  double t = std::clamp(guess, lo.t, hi.t);
  for (int iter = 0; iter < 100; ++iter) {
    const LineSample s = sampler.at(t);
    if (s.first == 0) return t;
    if (s.first > 0) {
      lo = s;
    } else {
      hi = s;
    }
    double next = 0.5 * (lo.t + hi.t);
    if (s.second < 0) {
      const double newton = t - s.first / s.second;
      if (newton > lo.t && newton < hi.t) next = newton;
    }
    if (std::abs(next - t) <= kTTolerance || hi.t - lo.t <= kTTolerance) return next;
    t = next;
  }
  return t;
}

}  // namespace

double inflectionBracketBound(const LineSample& lo, const LineSample& hi) {
  const double slope = std::min(std::abs(lo.first), std::abs(hi.first));
  const double rise = std::abs(hi.value - lo.value);
  // The rounding of the two values, so that the bound never undercuts it.
  const double rounding =
      8 * std::numeric_limits<double>::epsilon() * (std::abs(lo.value) + std::abs(hi.value));
  return std::max(rise - slope * (hi.t - lo.t), 0.0) + rounding;
}

std::optional<double> discLineTangency(const DiscEmitter& disc, const Vec3d& from,
                                       const Vec3d& to) {
  // Sphere centres C(s) = c + s w, radii R^2 = a^2 + s^2; the distance from
  // C(s) to the line equals R(s) where the sphere touches it:
  //   |q + s w|^2 - ((q + s w) . u)^2 = a^2 + s^2,  q = c - from, u = unit(to - from).
  const Vec3d D = to - from;
  const double len = length(D);
  if (!(len > 0)) return std::nullopt;
  const Vec3d u = D / len;
  const Vec3d q = disc.center - from;
  const Vec3d& w = disc.normal;
  const double qu = dot(q, u), wu = dot(w, u), qw = dot(q, w);
  auto touch = [&](double s) { return from + u * dot(disc.center + w * s - from, u); };
  const std::optional<double> s = smallestSphereInFront(
      disc,
      solveQuadratic(-wu * wu, 2 * (qw - qu * wu), dot(q, q) - qu * qu - disc.radius * disc.radius),
      touch);
  if (!s) return std::nullopt;
  return dot(disc.center + w * *s - from, u) / len;
}

std::optional<double> geometricPeakGuess(const LineFunction& f, std::size_t emitter) {
  const Emitter& e = f.emitters()[emitter];
  // A disc's maximum is placed geometrically (exact for a receiver parallel
  // to it); a polygon's is guessed from its equal-area disc.
  const DiscEmitter disc = std::visit(
      [](const auto& x) -> DiscEmitter {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, DiscEmitter>) {
          return x;
        } else {
          return {polygonCentroid(x.vertices), x.normal,
                  std::sqrt(polygonArea(x.vertices) / std::numbers::pi), x.radiance};
        }
      },
      e);
  const std::optional<double> t = discLineTangency(disc, f.from(), f.to());
  if (t && *t > 0 && *t < 1) return t;
  return std::nullopt;
}

CriticalPoints findCriticalPoints(LineSampler& sampler, const CriticalPointSearch& search) {
  CriticalPoints cp;
  const LineSample s0 = sampler.at(0), s1 = sampler.at(1);
  const double scale = std::max(
      {std::abs(s0.value), std::abs(s1.value), std::abs(s0.first), std::abs(s1.first), 1e-300});
  const double zero = 1e-12 * scale;
  int g0 = sign(s0.first, zero), g1 = sign(s1.first, zero);

  // Where is the maximum? The seed examines E' at the ends (Sec. 6). On a
  // long line both ends can be too dark to tell (E' underflows, or they lie
  // behind the emitter): the geometric guess is sampled too, and a value
  // above both ends proves a maximum inside.
  LineSample lo = s0, hi = s1;
  std::optional<LineSample> probe;
  // Evaluations spent on the maximum: the probe and the Newton steps.
  const int before = static_cast<int>(sampler.samples().size());
  if (sampler.function().emitters().size() == 1) {
    if (const std::optional<double> t = geometricPeakGuess(sampler.function(), 0)) {
      probe = sampler.at(*t);
      cp.geometricStart = std::holds_alternative<DiscEmitter>(sampler.function().emitters()[0]);
      if (probe->value > std::max(s0.value, s1.value)) {
        if (probe->first > 0) {
          lo = *probe;
          g0 = 1;
          if (g1 > 0) {
            cp.problem = "E rises again towards the end of the segment";
            return cp;
          }
          g1 = -1;
        } else {
          hi = *probe;
          g1 = -1;
          if (g0 < 0) {
            cp.problem = "E falls from the start of the segment, then rises to its peak";
            return cp;
          }
          g0 = 1;
        }
      }
    }
  }
  LineSample peak;
  if (g0 > 0 && g1 < 0) {
    double guess = lo.first / (lo.first - hi.first);  // secant of E'
    guess = lo.t + (hi.t - lo.t) * (std::isfinite(guess) ? guess : 0.5);
    if (probe) guess = probe->t;
    if (search.allowance && probe && probe->value > std::max(s0.value, s1.value) &&
        probe->second < 0) {
      // The probe lies between the inflections: it splits the concave
      // central stretch as well as the maximum would (seed Sec. 5.1 needs
      // only the concavity there).
      cp.maximumBracketed = true;
      cp.maximumIterations = static_cast<int>(sampler.samples().size()) - before;
      peak = *probe;
    } else {
      const double tm = probe && probe->first == 0 ? probe->t : maximumIn(sampler, lo, hi, guess);
      cp.maximumIterations = static_cast<int>(sampler.samples().size()) - before;
      cp.tMax = tm;
      peak = sampler.at(tm);
      if (!(peak.second < 0)) {
        cp.problem = "E'' is not negative at the maximum";
        return cp;
      }
    }
  } else if (g0 < 0 && g1 > 0) {
    cp.problem = "E' rises from negative to positive: a minimum inside the segment";
    return cp;
  } else if (g0 <= 0 && g1 <= 0) {
    peak = s0;  // decreasing: the peak is at t = 0
  } else {
    peak = s1;  // increasing
  }
  cp.tPeak = peak.t;

  // Inflections: a sign change of E'' between an end and the peak. Away
  // from the peak E is convex (E'' > 0), near it concave.
  const double zero2 =
      1e-12 * std::max({std::abs(s0.second), std::abs(s1.second), std::abs(peak.second), 1e-300});
  auto findOn = [&](const LineSample& end, const LineSample& top) {
    if (end.t == top.t) return;
    const int ge = sign(end.second, zero2), gt = sign(top.second, zero2);
    if (ge > 0 && gt < 0) {
      // Narrow the bracket with the samples the maximum search already
      // took: E'' changes sign between two consecutive ones.
      LineSample left = end.t < top.t ? end : top, right = end.t < top.t ? top : end;
      narrowToSampledSignChange(sampler, left, right);
      const std::pair<double, double> bracket =
          inflectionIn(sampler, left, right, search, cp.inflectionIterations);
      cp.inflections.push_back(0.5 * (bracket.first + bracket.second));
      if (search.allowance) cp.inflectionBrackets.push_back(bracket);
    } else if (ge < 0 && gt > 0) {
      cp.problem = "E is concave far from its peak and convex near it";
    }
  };
  findOn(s0, peak);
  findOn(s1, peak);
  std::sort(cp.inflections.begin(), cp.inflections.end());
  std::sort(cp.inflectionBrackets.begin(), cp.inflectionBrackets.end());
  return cp;
}

}  // namespace isolux
