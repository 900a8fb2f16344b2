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
double inflectionIn(LineSampler& sampler, const LineSample& lo, const LineSample& hi,
                    int& iterations) {
  // Inflections only split regions: any point within 1e-9 of t_1 does.
  constexpr double kTolerance = 1e-9;
  std::uintmax_t maxIter = 100;
  auto f = [&](double t) { return sampler.at(t).second; };
  const auto tol = [](double a, double b) { return std::abs(b - a) <= kTolerance; };
  const std::pair<double, double> r =
      boost::math::tools::toms748_solve(f, lo.t, hi.t, lo.second, hi.second, tol, maxIter);
  iterations += static_cast<int>(maxIter);
  return 0.5 * (r.first + r.second);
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

CriticalPoints findCriticalPoints(LineSampler& sampler) {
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
    const double tm = probe && probe->first == 0 ? probe->t : maximumIn(sampler, lo, hi, guess);
    cp.maximumIterations = static_cast<int>(sampler.samples().size()) - before;
    cp.tMax = tm;
    peak = sampler.at(tm);
    if (!(peak.second < 0)) {
      cp.problem = "E'' is not negative at the maximum";
      return cp;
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
      for (const LineSample& s : sampler.samples()) {
        if (s.t <= left.t || s.t >= right.t) continue;
        if ((s.second > 0) == (left.second > 0)) {
          left = s;
        } else {
          right = s;
          break;
        }
      }
      cp.inflections.push_back(inflectionIn(sampler, left, right, cp.inflectionIterations));
    } else if (ge < 0 && gt > 0) {
      cp.problem = "E is concave far from its peak and convex near it";
    }
  };
  findOn(s0, peak);
  findOn(s1, peak);
  std::sort(cp.inflections.begin(), cp.inflections.end());
  return cp;
}

}  // namespace isolux
