// Structured sampling along a line (seed Sec. 3-5): critical points against
// dense searches, bounds against dense evaluation, shape preservation, and
// degenerate lines.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "helpers.h"
#include "sampling/line_sampling.h"

namespace isolux {
namespace {

struct LineCase {
  std::vector<Emitter> emitters;
  Vec3d from, to, normal;
  std::string kind;
};

// A convex emitter (rectangle, triangle or disc) facing down at height h over
// a receiver plane through the origin, tilted by up to `tilt`, and a line in
// that plane passing near the emitter's foot.
LineCase randomCase(std::mt19937_64& rng, double tilt) {
  std::uniform_real_distribution<double> u(-1, 1);
  LineCase c;
  const double h = 0.3 + 2.7 * std::abs(u(rng));
  const int kind = static_cast<int>(3 * std::abs(u(rng))) % 3;
  const double sx = 0.1 + std::abs(u(rng)), sy = 0.1 + std::abs(u(rng));
  const Vec3d emitterNormal = normalize(Vec3d{0.3 * u(rng), 0.3 * u(rng), -1});
  Vec3d eu, ev;
  orthonormalBasis(emitterNormal, eu, ev);
  const Vec3d centre{0.5 * u(rng), 0.5 * u(rng), h};
  if (kind == 0) {
    c.kind = "rectangle";
    // Counter-clockwise seen from the front (along -emitterNormal).
    c.emitters.push_back(
        PolygonEmitter::fromVertices({centre - eu * sx - ev * sy, centre - eu * sx + ev * sy,
                                      centre + eu * sx + ev * sy, centre + eu * sx - ev * sy},
                                     1 + std::abs(u(rng))));
    if (dot(std::get<PolygonEmitter>(c.emitters[0]).normal, emitterNormal) < 0) {
      auto& v = std::get<PolygonEmitter>(c.emitters[0]).vertices;
      std::reverse(v.begin(), v.end());
      c.emitters[0] = PolygonEmitter::fromVertices(v, 1.0);
    }
  } else if (kind == 1) {
    c.kind = "triangle";
    std::vector<Vec3d> v = {centre + eu * sx, centre - eu * (0.5 * sx) + ev * sy,
                            centre - eu * (0.5 * sx) - ev * sy};
    PolygonEmitter p = PolygonEmitter::fromVertices(v, 1.0);
    if (dot(p.normal, emitterNormal) < 0) {
      std::reverse(v.begin(), v.end());
      p = PolygonEmitter::fromVertices(v, 1.0);
    }
    c.emitters.push_back(p);
  } else {
    c.kind = "disc";
    c.emitters.push_back(DiscEmitter{centre, emitterNormal, 0.5 * (sx + sy), 1.0});
  }
  c.normal = normalize(Vec3d{tilt * u(rng), tilt * u(rng), 1});
  const Vec3d dir = normalize(cross(c.normal, testing::randomUnit(rng)));
  const double half = 0.5 + 4 * std::abs(u(rng));
  // The line's centre: in the receiver plane, near below the emitter.
  Vec3d mid{centre.x + 0.8 * u(rng), centre.y + 0.8 * u(rng), 0};
  mid.z = -(c.normal.x * mid.x + c.normal.y * mid.y) / c.normal.z;
  c.from = mid - dir * half;
  c.to = mid + dir * half;
  return c;
}

double goldenSectionMax(const LineFunction& f, double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double a = lo, b = hi;
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f.exactValue(x1), f2 = f.exactValue(x2);
  while (b - a > 1e-12) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f.exactValue(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f.exactValue(x1);
    }
  }
  return 0.5 * (a + b);
}

TEST(CriticalPoints, MaximumAndInflectionsAgreeWithDenseSearches) {
  std::mt19937_64 rng(1993);
  int found = 0, maxIterations = 0, inflectionIterations = 0, inflections = 0, hidden = 0;
  for (int i = 0; i < 400; ++i) {
    LineCase c = randomCase(rng, 0.3);
    LineFunction f(c.emitters, c.from, c.to, c.normal);
    LineSampler sampler(f);
    const CriticalPoints cp = findCriticalPoints(sampler);
    if (!cp.problem.empty() || !cp.tMax) continue;
    ++found;
    maxIterations += cp.maximumIterations;
    // A dense scan brackets the maximum, golden section polishes it. Near the
    // maximum E is flat to second order, so compare positions through E'.
    int best = 0;
    double bestValue = -1;
    for (int k = 0; k <= 2000; ++k) {
      const double v = f.exactValue(k / 2000.0);
      if (v > bestValue) {
        bestValue = v;
        best = k;
      }
    }
    const double tg =
        goldenSectionMax(f, std::max(0.0, (best - 1) / 2000.0), std::min(1.0, (best + 1) / 2000.0));
    // Golden section on a flat top is itself only accurate to about
    // sqrt(eps) relative; E' = 0 is the sharper test of ours.
    EXPECT_NEAR(*cp.tMax, tg, 1e-6) << c.kind << " case " << i;
    const LineDerivatives at =
        irradianceAlongLine(c.emitters[0], c.from, c.to - c.from, c.normal, *cp.tMax);
    EXPECT_LE(std::abs(at.first), 1e-8 * std::abs(at.second) + 1e-12) << c.kind << " case " << i;
    // Inflections: every sign change of E'' on a dense grid is one we found,
    // to the grid's resolution, and vice versa.
    std::vector<double> changes;
    double prev = irradianceAlongLine(c.emitters[0], c.from, c.to - c.from, c.normal, 0).second;
    for (int k = 1; k <= 4000; ++k) {
      const double t = k / 4000.0;
      const double s =
          irradianceAlongLine(c.emitters[0], c.from, c.to - c.from, c.normal, t).second;
      if ((prev > 0) != (s > 0)) changes.push_back(t - 0.5 / 4000);
      prev = s;
    }
    if (changes.size() != cp.inflections.size()) {
      // More sign changes of E'' than the ends and the peak reveal (a disc
      // cut by the horizon): the structure is not the seed's, and the
      // reconstruction must say so rather than trust it.
      LineFunction g(c.emitters, c.from, c.to, c.normal);
      const LineReconstruction r = reconstructLine(g, LineOptions{});
      EXPECT_FALSE(r.unimodal) << c.kind << " case " << i << ": " << changes.size()
                               << " sign changes of E'', " << cp.inflections.size() << " found";
      ++hidden;
      continue;
    }
    for (std::size_t k = 0; k < changes.size(); ++k) {
      EXPECT_NEAR(cp.inflections[k], changes[k], 0.6 / 4000) << c.kind << " case " << i;
      // And E'' vanishes there.
      const LineDerivatives d =
          irradianceAlongLine(c.emitters[0], c.from, c.to - c.from, c.normal, cp.inflections[k]);
      const LineDerivatives dm =
          irradianceAlongLine(c.emitters[0], c.from, c.to - c.from, c.normal, *cp.tMax);
      EXPECT_LE(std::abs(d.second), 1e-6 * std::abs(dm.second)) << c.kind << " case " << i;
    }
    inflections += static_cast<int>(cp.inflections.size());
    inflectionIterations += cp.inflectionIterations;
  }
  EXPECT_GE(found, 200);
  std::printf(
      "[critical] %d lines with an interior maximum: %.1f evaluations per maximum, "
      "%.1f per inflection; %d with inflections the end samples cannot reveal (all fall back)\n",
      found, static_cast<double>(maxIterations) / found,
      static_cast<double>(inflectionIterations) / std::max(1, inflections), hidden);
}

TEST(CriticalPoints, DiscTangencyIsTheMaximumForAParallelReceiver) {
  const DiscEmitter d{{0.2, -0.1, 1.5}, {0, 0, -1}, 0.6, 1.0};
  const std::vector<Emitter> emitters = {d};
  LineFunction f(emitters, {-2, 0.3, 0}, {3, -0.4, 0}, {0, 0, 1});
  const std::optional<double> t = discLineTangency(d, f.from(), f.to());
  ASSERT_TRUE(t);
  LineSampler sampler(f);
  const CriticalPoints cp = findCriticalPoints(sampler);
  ASSERT_TRUE(cp.tMax);
  EXPECT_TRUE(cp.geometricStart);
  EXPECT_NEAR(*t, *cp.tMax, 1e-10);
  EXPECT_LE(cp.maximumIterations, 2);  // Newton only confirms the geometric point
}

struct BoundStats {
  int lines = 0, unimodal = 0, segments = 0, violations = 0, toleranceViolations = 0;
  int brackets = 0;       // inflections left in a bracket, one linear piece each
  double worstRatio = 0;  // true error / bound
};

void checkBounds(const LineCase& c, double tolerance, BoundStats& stats) {
  LineFunction f(c.emitters, c.from, c.to, c.normal);
  LineOptions options;
  options.tolerance = tolerance;
  const LineReconstruction r = reconstructLine(f, options);
  ++stats.lines;
  ASSERT_FALSE(r.poly.empty());
  EXPECT_NEAR(r.poly.segments().front().t0, 0.0, 0.0);
  EXPECT_NEAR(r.poly.segments().back().t1, 1.0, 0.0);
  if (!r.unimodal) return;
  ++stats.unimodal;
  for (const LineRegion& reg : r.regions)
    stats.brackets += reg.inflection ? 1 : 0;
  const std::vector<double> errors = segmentErrors(f, r.poly, 64);
  for (std::size_t i = 0; i < errors.size(); ++i) {
    const Segment& s = r.poly.segments()[i];
    ++stats.segments;
    const double slack = 1e-12 * r.peak;  // the kernel's own rounding
    if (errors[i] > s.bound + slack) {
      ++stats.violations;
      ADD_FAILURE() << c.kind << ": bound " << s.bound << " < true error " << errors[i] << " on ["
                    << s.t0 << ", " << s.t1 << "], degree " << s.degree;
    }
    if (s.bound > 0) stats.worstRatio = std::max(stats.worstRatio, errors[i] / s.bound);
  }
  const LineError e = measureLineError(f, r.poly, options.floor, 2048);
  if (r.converged && e.maxRelative > tolerance * (1 + 1e-9)) {
    ++stats.toleranceViolations;
    ADD_FAILURE() << c.kind << ": true relative error " << e.maxRelative << " at t "
                  << e.tAtMaxRelative << " exceeds the tolerance " << tolerance;
  }
}

TEST(LineSampling, BoundsHoldAndErrorsStayWithinTolerance) {
  std::mt19937_64 rng(42);
  BoundStats stats;
  const double tolerances[] = {0.1, 0.05, 0.01};
  for (int i = 0; i < 1500; ++i) {
    const LineCase c = randomCase(rng, i % 3 == 0 ? 0.0 : 0.3);
    checkBounds(c, tolerances[i % 3], stats);
  }
  std::printf(
      "[bounds] %d lines, %d unimodal, %d segments checked: %d bound violations, "
      "%d tolerance violations; worst true error / bound %.3f; %d inflection brackets\n",
      stats.lines, stats.unimodal, stats.segments, stats.violations, stats.toleranceViolations,
      stats.worstRatio, stats.brackets);
  EXPECT_GE(stats.brackets, 1000);
  EXPECT_EQ(stats.violations, 0);
  EXPECT_EQ(stats.toleranceViolations, 0);
  EXPECT_GE(stats.unimodal, 1200);
}

// The chord across a bracket holding one inflection, against its slope
// bound: brackets of many widths and placements about inflections located
// precisely, the true error by dense evaluation.
TEST(InflectionBracketBound, HoldsOnRandomBracketsAroundInflections) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0, violations = 0;
  double worst = 0;  // true error / bound
  for (int i = 0; i < 600; ++i) {
    const LineCase c = randomCase(rng, 0.3);
    LineFunction f(c.emitters, c.from, c.to, c.normal);
    LineSampler sampler(f);
    const CriticalPoints cp = findCriticalPoints(sampler);
    if (!cp.problem.empty()) continue;
    for (double t1 : cp.inflections) {
      for (int k = 0; k < 8; ++k) {
        const double width = std::pow(10.0, -3 + 2.5 * unit(rng));
        const double lo = std::max(0.0, t1 - unit(rng) * width);
        const double hi = std::min(1.0, lo + width);
        if (!(lo < t1 && t1 < hi)) continue;
        const LineSample a = sampler.at(lo), b = sampler.at(hi);
        // The bound needs E monotone across the bracket.
        if (!((a.first > 0 && b.first > 0) || (a.first < 0 && b.first < 0))) continue;
        const double bound = inflectionBracketBound(a, b);
        double error = 0;
        for (int j = 1; j < 256; ++j) {
          const double t = lo + (hi - lo) * j / 256;
          const double chord = a.value + (b.value - a.value) * (t - lo) / (hi - lo);
          error = std::max(error, std::abs(chord - f.exactValue(t)));
        }
        ++checked;
        const double slack = 1e-12 * std::max(a.value, b.value);
        if (error > bound + slack) {
          ++violations;
          ADD_FAILURE() << c.kind << ": bracket [" << lo << ", " << hi << "] bound " << bound
                        << " < true error " << error;
        }
        if (bound > 0) worst = std::max(worst, error / bound);
      }
    }
  }
  std::printf("[bracket] %d brackets: %d violations, worst true error / bound %.3f\n", checked,
              violations, worst);
  EXPECT_GE(checked, 2000);
  EXPECT_EQ(violations, 0);
}

TEST(LineSampling, MonotoneRegionsGiveMonotoneNonNegativeInterpolants) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 300; ++i) {
    const LineCase c = randomCase(rng, 0.3);
    LineFunction f(c.emitters, c.from, c.to, c.normal);
    const LineReconstruction r = reconstructLine(f, LineOptions{});
    if (!r.unimodal) continue;
    for (const Segment& s : r.poly.segments()) {
      const double mid = 0.5 * (s.t0 + s.t1);
      int direction = 0;
      for (const LineRegion& reg : r.regions)
        if (mid > reg.t0 && mid < reg.t1) direction = reg.direction;
      // Next to a maximum left unlocated the region claims no direction,
      // but each piece in it must still be monotone (no extremum inside).
      if (direction == 0) direction = s(s.t1) >= s(s.t0) ? 1 : -1;
      double prev = s(s.t0);
      for (int k = 1; k <= 32; ++k) {
        const double v = s(s.t0 + (s.t1 - s.t0) * k / 32);
        EXPECT_GE(v, 0.0);
        EXPECT_GE(direction * (v - prev), -1e-12 * r.peak) << "overshoot in " << c.kind;
        prev = v;
      }
    }
  }
}

TEST(LineSampling, StructuredFallsBackForSummedAndNonConvexEmitters) {
  const std::vector<Emitter> two = {
      PolygonEmitter::fromVertices(testing::rectangleDown(-2, -1, -0.5, 0.5, 1), 1),
      PolygonEmitter::fromVertices(testing::rectangleDown(1, 2, -0.5, 0.5, 1), 1)};
  LineFunction f(two, {-4, 0, 0}, {4, 0, 0}, {0, 0, 1});
  const LineReconstruction r = reconstructLine(f, LineOptions{});
  EXPECT_FALSE(r.unimodal);
  EXPECT_EQ(r.fallback, "several emitters summed");
  const LineError e = measureLineError(f, r.poly, LineOptions{}.floor);
  EXPECT_LE(e.maxRelative, LineOptions{}.tolerance);

  // An L-shaped lamp.
  const std::vector<Emitter> ell = {PolygonEmitter::fromVertices(
      {{0, 0, 1}, {0, 2, 1}, {1, 2, 1}, {1, 1, 1}, {2, 1, 1}, {2, 0, 1}}, 1)};
  LineFunction g(ell, {-2, 0.5, 0}, {4, 0.5, 0}, {0, 0, 1});
  const LineReconstruction rl = reconstructLine(g, LineOptions{});
  EXPECT_FALSE(rl.unimodal);
  EXPECT_EQ(rl.fallback, "non-convex emitter");
  EXPECT_LE(measureLineError(g, rl.poly, LineOptions{}.floor).maxRelative, LineOptions{}.tolerance);
}

TEST(LineSampling, DegenerateLines) {
  const std::vector<Emitter> lamp = {
      PolygonEmitter::fromVertices(testing::rectangleDown(-0.5, 0.5, -0.5, 0.5, 1), 1)};
  auto run = [&](const Vec3d& from, const Vec3d& to, const Vec3d& n) {
    LineFunction f(lamp, from, to, n);
    const LineReconstruction r = reconstructLine(f, LineOptions{});
    for (const Segment& s : r.poly.segments()) {
      EXPECT_TRUE(std::isfinite(s.c[0]) && std::isfinite(s.c[1]) && std::isfinite(s.c[2]));
      EXPECT_TRUE(std::isfinite(s.bound));
    }
    EXPECT_LE(measureLineError(f, r.poly, LineOptions{}.floor).maxRelative, 0.05 + 1e-12);
    return r;
  };
  // Entirely in the dark: above the lamp, facing up (behind it).
  LineReconstruction dark = run({-1, 0, 2}, {1, 0, 2}, {0, 0, 1});
  EXPECT_EQ(dark.peak, 0.0);
  // On the plateau under a large emitter, close to it.
  const std::vector<Emitter> big = {
      PolygonEmitter::fromVertices(testing::rectangleDown(-50, 50, -50, 50, 1), 1)};
  LineFunction plateau(big, {-0.5, 0, 0}, {0.5, 0, 0}, {0, 0, 1});
  const LineReconstruction rp = reconstructLine(plateau, LineOptions{});
  EXPECT_LE(rp.poly.segments().size(), 4u);
  EXPECT_LE(measureLineError(plateau, rp.poly, 1e-3).maxRelative, 0.05);
  // Zero length.
  run({0.2, 0.1, 0}, {0.2, 0.1, 0}, {0, 0, 1});
  // Crossing the emitter's plane: a vertical line through the lamp's height.
  run({1.0, 0, -1}, {1.0, 0, 3}, {-1, 0, 0});
}

TEST(HermiteParabola, MidpointMinimizesEquationFour) {
  // Brute force: the parabola through C(u) at u in (a, b) minimizing the
  // integral of (C - Q_u)^2 is the one through C at the midpoint.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 50; ++i) {
    const LineSample a{0.2, 1 + u(rng), u(rng), 0}, b{0.7, 1 + u(rng), u(rng), 0};
    const double h = b.t - a.t;
    auto cubic = [&](double s) {
      const double d0 = h * a.first, d1 = h * b.first, e0 = a.value, e1 = b.value;
      return e0 + d0 * s + (3 * (e1 - e0) - 2 * d0 - d1) * s * s +
             (d0 + d1 - 2 * (e1 - e0)) * s * s * s;
    };
    auto cost = [&](double us) {
      const Segment q = Segment::quadraticThroughMidpoint(0, 1, a.value, 0, b.value);
      (void)q;
      // Parabola through (0, e0), (us, C(us)), (1, e1): chord + k s (s - 1).
      const double k = (cubic(us) - (a.value + (b.value - a.value) * us)) / (us * (us - 1));
      double sum = 0;
      for (int j = 0; j < 2000; ++j) {
        const double s = (j + 0.5) / 2000;
        const double d = cubic(s) - (a.value + (b.value - a.value) * s + k * s * (s - 1));
        sum += d * d;
      }
      return sum;
    };
    double best = 0.5, bestCost = cost(0.5);
    for (int j = 1; j < 200; ++j) {
      const double us = j / 200.0;
      if (cost(us) < bestCost - 1e-15) {
        bestCost = cost(us);
        best = us;
      }
    }
    EXPECT_NEAR(best, 0.5, 1e-12) << i;
  }
}

TEST(EnvelopeBound, TwiceTheChordErrorForAParabolaAndValidForConvexFunctions) {
  // E = s^2 on [0, 1]: chord error 1/4 at s = 1/2, tangents meet at (1/2, 0):
  // the envelope bound of the chord is 1/2.
  const LineSample a{0, 0, 0, 2}, b{1, 1, 2, 2};
  const Segment chord = Segment::linear(0, 1, 0, 1);
  EXPECT_DOUBLE_EQ(envelopeBound(a, b, Curvature::kConvex, chord), 0.5);
  // exp on random intervals, convex: the bound holds for the chord and the
  // midpoint parabola; -exp is concave.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 200; ++i) {
    double t0 = u(rng), t1 = u(rng);
    if (t0 > t1) std::swap(t0, t1);
    if (t1 - t0 < 1e-3) continue;
    for (double sgn : {1.0, -1.0}) {
      auto e = [&](double t) { return sgn * std::exp(t); };
      const LineSample sa{t0, e(t0), e(t0), e(t0)}, sb{t1, e(t1), e(t1), e(t1)};
      const Curvature c = sgn > 0 ? Curvature::kConvex : Curvature::kConcave;
      const Segment l = Segment::linear(t0, t1, e(t0), e(t1));
      const Segment q = Segment::quadraticThroughMidpoint(t0, t1, e(t0), e(0.5 * (t0 + t1)), e(t1));
      const double bl = envelopeBound(sa, sb, c, l), bq = envelopeBound(sa, sb, c, q);
      for (int k = 0; k <= 200; ++k) {
        const double t = t0 + (t1 - t0) * k / 200;
        EXPECT_LE(std::abs(l(t) - e(t)), bl * (1 + 1e-12) + 1e-15);
        EXPECT_LE(std::abs(q(t) - e(t)), bq * (1 + 1e-12) + 1e-15);
      }
    }
  }
}

}  // namespace
}  // namespace isolux

namespace isolux {
namespace {

// Regression (found through `isolux line`): on a line a million times longer
// than the lamp both ends are so dark that E' at the ends says nothing, and
// the structured method used to return a flat zero with bound 0.
TEST(LineSampling, VeryLongLinesFindThePeak) {
  const std::vector<Emitter> lamp = {
      PolygonEmitter::fromVertices(testing::rectangleDown(-0.5, 0.5, -0.5, 0.5, 2.5), 100)};
  const double peak = irradiance(lamp[0], {0, 0, 0}, {0, 0, 1});
  for (double half : {1e4, 1e6, 1e7, 1e10}) {
    LineFunction f(lamp, {-half, 0, 0}, {half, 0, 0}, {0, 0, 1});
    const LineReconstruction r = reconstructLine(f, LineOptions{});
    EXPECT_NEAR(r.peak, peak, 1e-9 * peak) << half;
    EXPECT_LE(r.evaluations.total(), LineOptions{}.maxEvaluations + 100) << half;
    if (r.converged) {
      EXPECT_LE(measureLineError(f, r.poly, LineOptions{}.floor, 4096).maxRelative, 0.05) << half;
    }
    // Wherever the reconstruction stands, it is not the flat zero.
    EXPECT_NEAR(r.poly(0.5), peak, 0.05 * peak) << half;
  }
}

TEST(LineSampling, NoEmittersSaysSo) {
  const std::vector<Emitter> none;
  LineFunction f(none, {0, 0, 0}, {1, 0, 0}, {0, 0, 1});
  const LineReconstruction r = reconstructLine(f, LineOptions{});
  EXPECT_EQ(r.fallback, "no emitters");
  EXPECT_EQ(r.peak, 0.0);
}

}  // namespace
}  // namespace isolux
