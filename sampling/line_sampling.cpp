#include "sampling/line_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace isolux {

namespace {

int sign(double x, double zero) {
  return x > zero ? 1 : (x < -zero ? -1 : 0);
}

// Adaptive subdivision of one region or, in the generic scheme, of the
// whole line. Every segment it emits carries its bound.
class Subdivider {
 public:
  enum class Mode { kCentral, kTail, kGeneric };

  Subdivider(LineSampler& sampler, const LineOptions& options, PiecewisePolynomial& out)
      : sampler_(sampler), options_(options), out_(out) {}

  // Seed Sec. 5.1 (central) or 5.2 (tail) on [a, b], or the generic scheme.
  void refine(const LineSample& a, const LineSample& b, Mode mode, Curvature curvature) {
    if (b.t - a.t < options_.minLength ||
        sampler_.function().counts().total() >= options_.maxEvaluations) {
      emitLinear(a, b, curvature, /*trusted=*/mode != Mode::kGeneric || consistent(a, b));
      return;
    }
    if (mode == Mode::kCentral) {
      // The parabola through the Hermite cubic's midpoint costs nothing.
      Segment q = hermiteParabola(a, b);
      if (!extremumInside(q) && shapeHolds(a, b, curvature)) {
        q.bound = envelopeBound(a, b, curvature, q);
        if (accepted(q.bound, a, b)) {
          out_.segments().push_back(q);
          return;
        }
      }
    }
    // A sample the critical-point search already took near the middle
    // serves as well as the midpoint (seed Sec. 5: every value is reused).
    const double mid = 0.5 * (a.t + b.t), quarter = 0.25 * (b.t - a.t);
    const std::optional<LineSample> cached = sampler_.nearest(mid, mid - quarter, mid + quarter);
    const LineSample m = cached ? *cached : sampler_.at(mid);
    if (mode == Mode::kGeneric) {
      curvature = curvatureOf(a, m, b);
      if (!consistent(a, m) || !consistent(m, b) || !shapeHolds(a, m, curvature) ||
          !shapeHolds(m, b, curvature)) {
        // An inflection (or a kink) inside a monotone stretch: once the
        // stretch is short enough, E lies between its end values, and the
        // chord is within |E(b) - E(a)| of it.
        if (monotone(a, m, b)) {
          Segment l = Segment::linear(a.t, b.t, a.value, b.value);
          l.bound = std::abs(b.value - a.value);
          if (accepted(l.bound, a, b)) {
            out_.segments().push_back(l);
            return;
          }
        }
        refine(a, m, mode, curvature);
        refine(m, b, mode, curvature);
        return;
      }
    } else if (!shapeHolds(a, m, curvature) || !shapeHolds(m, b, curvature)) {
      contradicted_ = true;  // the region is not what the critical points said
    }
    // The parabola through a, m, b, bounded on each half with the
    // derivatives at a, m and b (Sec. 5.2, Fig. 6b).
    Segment q = Segment::quadraticThrough(a.t, b.t, a.value, m.t, m.value, b.value);
    if (!extremumInside(q)) {
      const Segment left = restricted(q, a.t, m.t), right = restricted(q, m.t, b.t);
      const double bl = envelopeBound(a, m, curvature, left);
      const double br = envelopeBound(m, b, curvature, right);
      if (accepted(bl, a, m) && accepted(br, m, b)) {
        q.bound = std::max(bl, br);
        out_.segments().push_back(q);
        return;
      }
    }
    // Linear on each half (Fig. 6c); subdivide only the half that fails.
    halve(a, m, mode, curvature);
    halve(m, b, mode, curvature);
  }

  // The chord across a bracket holding one inflection (its bound from the
  // end slopes, inflectionBracketBound).
  void emitInflectionBracket(const LineSample& a, const LineSample& b) {
    Segment l = Segment::linear(a.t, b.t, a.value, b.value);
    l.bound = inflectionBracketBound(a, b);
    if (!accepted(l.bound, a, b)) converged_ = false;
    out_.segments().push_back(l);
  }

  bool converged() const { return converged_; }
  // True if samples inside a region contradicted its claimed convexity.
  bool contradicted() const { return contradicted_; }

 private:
  void halve(const LineSample& a, const LineSample& b, Mode mode, Curvature curvature) {
    Segment l = Segment::linear(a.t, b.t, a.value, b.value);
    l.bound = envelopeBound(a, b, curvature, l);
    if (accepted(l.bound, a, b)) {
      out_.segments().push_back(l);
    } else {
      refine(a, b, mode, curvature);
    }
  }

  void emitLinear(const LineSample& a, const LineSample& b, Curvature curvature, bool trusted) {
    Segment l = Segment::linear(a.t, b.t, a.value, b.value);
    l.bound = envelopeBound(a, b, curvature, l);
    if (!trusted) l.bound = std::max(l.bound, std::abs(b.value - a.value));
    if (!accepted(l.bound, a, b)) converged_ = false;
    out_.segments().push_back(l);
  }

 public:
  double allowed(const LineSample& a, const LineSample& b) const {
    return std::max(options_.tolerance *
                        std::max(std::min(a.value, b.value), options_.floor * sampler_.maxValue()),
                    options_.absolute);
  }
  bool accepted(double bound, const LineSample& a, const LineSample& b) const {
    return bound <= allowed(a, b);
  }

 private:
  // The data of a convex (concave) function: the chord's slope lies between
  // the end slopes, in order. A kink (E' jumping where the line crosses an
  // emitter's plane) or a missed inflection violates it, and the envelope
  // bounds would then be wrong.
  bool shapeHolds(const LineSample& a, const LineSample& b, Curvature curvature) const {
    const double h = b.t - a.t;
    const double slope = (b.value - a.value) / h;
    // Relative slack, plus the rounding of the slope itself on short
    // intervals.
    const double tol =
        1e-9 * (std::abs(a.first) + std::abs(b.first) + std::abs(slope)) +
        8 * std::numeric_limits<double>::epsilon() * (std::abs(a.value) + std::abs(b.value)) / h +
        1e-300;
    if (curvature == Curvature::kConvex) return a.first <= slope + tol && slope <= b.first + tol;
    return a.first >= slope - tol && slope >= b.first - tol;
  }

  // E' has one sign at a, m and b (zero agrees with anything).
  bool monotone(const LineSample& a, const LineSample& m, const LineSample& b) const {
    const double z1 = zero1();
    const int sa = sign(a.first, z1), sm = sign(m.first, z1), sb = sign(b.first, z1);
    return sa * sm >= 0 && sm * sb >= 0 && sa * sb >= 0;
  }

  // E' and E'' keep their signs from a to b (zero agrees with anything).
  bool consistent(const LineSample& a, const LineSample& b) const {
    const double z1 = zero1(), z2 = zero2();
    return sign(a.first, z1) * sign(b.first, z1) >= 0 &&
           sign(a.second, z2) * sign(b.second, z2) >= 0;
  }
  Curvature curvatureOf(const LineSample& a, const LineSample& m, const LineSample& b) const {
    const double z2 = zero2();
    const int s = sign(a.second, z2) + sign(m.second, z2) + sign(b.second, z2);
    return s < 0 ? Curvature::kConcave : Curvature::kConvex;
  }
  // Dead zones for the signs: relative to the largest value on the line
  // (per unit t, per unit t^2; t spans the segment).
  double zero1() const { return 1e-10 * sampler_.maxValue(); }
  double zero2() const { return 1e-10 * sampler_.maxValue(); }

  // The same polynomial on a sub-interval, in that sub-interval's local
  // coordinate.
  static Segment restricted(const Segment& p, double t0, double t1) {
    const double h = p.t1 - p.t0;
    const double s0 = (t0 - p.t0) / h, w = (t1 - t0) / h;
    Segment r = p;
    r.t0 = t0;
    r.t1 = t1;
    // P(s0 + w u) = c0 + c1 (s0 + w u) + c2 (s0 + w u)^2
    r.c = {p.c[0] + s0 * (p.c[1] + s0 * p.c[2]), w * (p.c[1] + 2 * s0 * p.c[2]), w * w * p.c[2]};
    return r;
  }

  LineSampler& sampler_;
  const LineOptions& options_;
  PiecewisePolynomial& out_;
  bool converged_ = true;
  bool contradicted_ = false;
};

// The regions between the critical points, with their shapes.
std::vector<LineRegion> regionsOf(const CriticalPoints& cp) {
  std::vector<double> cuts = {0.0};
  for (double t : cp.inflections)
    if (t < cp.tPeak) cuts.push_back(t);
  if (cp.tMax || cp.maximumBracketed) cuts.push_back(cp.tPeak);
  for (double t : cp.inflections)
    if (t > cp.tPeak) cuts.push_back(t);
  cuts.push_back(1.0);
  std::vector<LineRegion> regions;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    LineRegion r;
    r.t0 = cuts[i];
    r.t1 = cuts[i + 1];
    if (r.t1 - r.t0 <= 0) continue;
    const double mid = 0.5 * (r.t0 + r.t1);
    r.direction = mid < cp.tPeak ? 1 : -1;
    // Convex beyond the inflections, concave between them and the peak.
    bool beyond = false;
    for (double t : cp.inflections)
      beyond |= mid < cp.tPeak ? (t < cp.tPeak && mid < t) : (t > cp.tPeak && mid > t);
    r.curvature = beyond ? Curvature::kConvex : Curvature::kConcave;
    // Next to a maximum that was bracketed, not located, E rises and falls
    // within one concave region: no direction is claimed there.
    if (cp.maximumBracketed && (r.t0 == cp.tPeak || r.t1 == cp.tPeak)) r.direction = 0;
    regions.push_back(r);
  }
  return regions;
}

// Each inflection left in a bracket becomes a region of its own between
// the convex and the concave region it separates.
void splitAtBrackets(std::vector<LineRegion>& regions, const CriticalPoints& cp) {
  for (std::size_t k = 0; k < cp.inflectionBrackets.size(); ++k) {
    const auto [lo, hi] = cp.inflectionBrackets[k];
    const double cut = cp.inflections[k];
    for (std::size_t i = 0; i + 1 < regions.size(); ++i) {
      if (regions[i].t1 != cut) continue;
      regions[i].t1 = lo;
      regions[i + 1].t0 = hi;
      LineRegion bracket;
      bracket.t0 = lo;
      bracket.t1 = hi;
      bracket.direction = cut < cp.tPeak ? 1 : -1;
      bracket.inflection = true;
      regions.insert(regions.begin() + static_cast<std::ptrdiff_t>(i) + 1, bracket);
      break;
    }
  }
  // A bracket may end on the sample that splits the central stretch.
  std::erase_if(regions, [](const LineRegion& r) { return !(r.t1 > r.t0); });
}

// Does every sample agree with the claimed shape of its region?
// Dead zones are relative to the largest |E'| and |E''| sampled, so that
// samples the root finders took next to a critical point (within 1e-12 of
// it, on either side) do not count against it.
std::string verify(const std::vector<LineRegion>& regions, const std::vector<LineSample>& samples) {
  double maxFirst = 0, maxSecond = 0;
  for (const LineSample& s : samples) {
    maxFirst = std::max(maxFirst, std::abs(s.first));
    maxSecond = std::max(maxSecond, std::abs(s.second));
  }
  const double zero1 = 1e-7 * maxFirst, zero2 = 1e-7 * maxSecond;
  for (const LineSample& s : samples) {
    for (const LineRegion& r : regions) {
      if (s.t <= r.t0 || s.t >= r.t1) continue;  // critical points themselves are exempt
      if (sign(s.first, zero1) * r.direction < 0)
        return "E' has the wrong sign at t = " + std::to_string(s.t);
      if (!r.inflection && sign(s.second, zero2) * static_cast<int>(r.curvature) < 0)
        return "E'' has the wrong sign at t = " + std::to_string(s.t);
    }
  }
  return {};
}

void finishReconstruction(LineReconstruction& r, const LineSampler& sampler,
                          const LineFunction& f) {
  r.poly.finish();
  r.peak = sampler.maxValue();
  r.evaluations = f.counts();
}

}  // namespace

// The generic scheme on [0, 1], first split at each emitter's geometric
// peak guess, so that no lamp whose light misses both ends and the
// midpoints goes unseen.
void refineGeneric(LineSampler& sampler, Subdivider& sub) {
  std::vector<double> cuts = {0.0, 1.0};
  for (std::size_t e = 0; e < sampler.function().emitters().size(); ++e)
    if (const std::optional<double> t = geometricPeakGuess(sampler.function(), e))
      cuts.push_back(*t);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    sub.refine(sampler.at(cuts[i]), sampler.at(cuts[i + 1]), Subdivider::Mode::kGeneric,
               Curvature::kConvex);
}

LineReconstruction reconstructLineGeneric(LineFunction& f, const LineOptions& options) {
  LineSampler sampler(f);
  LineReconstruction r;
  Subdivider sub(sampler, options, r.poly);
  refineGeneric(sampler, sub);
  r.converged = sub.converged();
  r.unimodal = false;
  r.fallback = "generic scheme requested";
  finishReconstruction(r, sampler, f);
  return r;
}

LineReconstruction reconstructLine(LineFunction& f, const LineOptions& options) {
  LineSampler sampler(f);
  LineReconstruction r;
  auto generic = [&](std::string why) {
    r.poly.segments().clear();
    r.regions.clear();
    r.unimodal = false;
    r.fallback = std::move(why);
    Subdivider sub(sampler, options, r.poly);
    refineGeneric(sampler, sub);
    r.converged = sub.converged();
    finishReconstruction(r, sampler, f);
    return r;
  };
  if (!expectUnimodal(f.emitters())) {
    const std::size_t n = f.emitters().size();
    return generic(n == 0 ? "no emitters"
                          : (n == 1 ? "non-convex emitter" : "several emitters summed"));
  }

  // The subdivider's acceptance rule also ends the inflection searches.
  PiecewisePolynomial scratch;
  const Subdivider rule(sampler, options, scratch);
  CriticalPointSearch search;
  if (!options.locateCriticalPoints) {
    search.allowance = [&](double smallerValue) {
      LineSample end;
      end.value = smallerValue;
      return rule.allowed(end, end);
    };
  }
  r.critical = findCriticalPoints(sampler, search);
  if (!r.critical.problem.empty()) return generic(r.critical.problem);
  r.regions = regionsOf(r.critical);
  // A side without an inflection has one shape throughout: the sign of E''
  // at its outer end decides it (a short line near the peak is concave).
  for (LineRegion& reg : r.regions) {
    const bool hasInflection =
        std::any_of(r.critical.inflections.begin(), r.critical.inflections.end(),
                    [&](double t) { return t == reg.t0 || t == reg.t1; });
    if (hasInflection) continue;
    const LineSample end = sampler.at(reg.direction > 0 ? reg.t0 : reg.t1);
    reg.curvature = end.second > 0 ? Curvature::kConvex : Curvature::kConcave;
  }
  splitAtBrackets(r.regions, r.critical);
  Subdivider sub(sampler, options, r.poly);
  for (LineRegion& reg : r.regions) {
    if (reg.inflection) {
      sub.emitInflectionBracket(sampler.at(reg.t0), sampler.at(reg.t1));
      continue;
    }
    // Tails are the outer regions, where E is convex (Sec. 5.2).
    reg.tail = reg.curvature == Curvature::kConvex;
    sub.refine(sampler.at(reg.t0), sampler.at(reg.t1),
               reg.tail ? Subdivider::Mode::kTail : Subdivider::Mode::kCentral, reg.curvature);
  }
  if (const std::string problem = verify(r.regions, sampler.samples()); !problem.empty()) {
    return generic("unimodality check failed: " + problem);
  }
  if (sub.contradicted())
    return generic("unimodality check failed: samples contradict a region's convexity");
  r.converged = sub.converged();
  r.unimodal = true;
  finishReconstruction(r, sampler, f);
  return r;
}

}  // namespace isolux
