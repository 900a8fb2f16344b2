// The illumination along a line on a receiver plane, E(t) with
// p(t) = from + t (to - from), t in [0, 1] (seed Sec. 3.2: "a one-dimensional
// cross section of the full illumination function").
#pragma once

#include <algorithm>
#include <optional>
#include <span>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/irradiance.h"

namespace isolux {

// E and its derivatives with respect to t (W/m^2, per unit t, per unit t^2).
struct LineSample {
  double t = 0, value = 0, first = 0, second = 0;
};

// E(t) summed over a set of emitters, counting its evaluations. Not thread
// safe: one LineFunction per line.
class LineFunction {
 public:
  // The emitters are referenced, not copied: they must outlive this object.
  LineFunction(std::span<const Emitter> emitters, const Vec3d& from, const Vec3d& to,
               const Vec3d& normal);

  // E, E', E'' at t: one derivative evaluation per emitter.
  LineSample sample(double t);
  // E at t: one value evaluation per emitter.
  double value(double t);

  // E at t without counting: for oracles and error measurement only.
  double exactValue(double t) const;

  Vec3d point(double t) const { return from_ + direction_ * t; }
  const Vec3d& from() const { return from_; }
  const Vec3d& to() const { return to_; }
  const Vec3d& normal() const { return normal_; }
  std::span<const Emitter> emitters() const { return emitters_; }
  double length() const { return length(direction_); }

  const EvaluationCounts& counts() const { return counts_; }

 private:
  static double length(const Vec3d& v) { return isolux::length(v); }
  std::span<const Emitter> emitters_;
  Vec3d from_, to_, direction_, normal_;
  EvaluationCounts counts_;
};

// Every derivative sample taken on a line, kept so that no value is ever
// computed twice (seed Sec. 5: "all function values previously computed are
// reused").
class LineSampler {
 public:
  explicit LineSampler(LineFunction& f) : f_(f) {}
  LineSample at(double t);
  LineFunction& function() { return f_; }
  // All samples, sorted by t.
  std::vector<LineSample> samples() const;
  // The sample already taken in [lo, hi] closest to `target`, if any.
  std::optional<LineSample> nearest(double target, double lo, double hi) const;
  double maxValue() const { return maxValue_; }

 private:
  LineFunction& f_;
  std::vector<LineSample> cache_;  // small (tens of samples): a sorted vector
  double maxValue_ = 0;
};

// True when the structure of the seed (one maximum, two inflections) is
// expected: a single convex polygon or a disc. Summed emitters and
// non-convex polygons go straight to the generic scheme.
bool expectUnimodal(std::span<const Emitter> emitters);

}  // namespace isolux
