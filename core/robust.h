// Floating-point robustness in one place: error-free transformations and
// compensated products (Kahan; Ogita, Rump & Oishi 2005). The irradiance
// kernel uses them where cancellation would otherwise destroy the result:
// vertex positions relative to a receiver point, and the edge cross
// products, whose direction is what Lambert's formula weighs.
#pragma once

#include <cmath>

#include "core/vecmath.h"

namespace isolux {

// a + b = s + e exactly (Knuth's TwoSum; no ordering precondition).
struct TwoSum {
  double s, e;
};
inline TwoSum twoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  const double e = (a - (s - bb)) + (b - bb);
  return {s, e};
}

// a*b - c*d with one rounding error at most 1.5 ulp of the result
// (Kahan's algorithm with fused multiply-adds).
inline double differenceOfProducts(double a, double b, double c, double d) {
  const double cd = c * d;
  const double err = std::fma(-c, d, cd);
  const double dop = std::fma(a, b, -cd);
  return dop + err;
}

// a + b = s + e exactly, given |a| >= |b| or a == 0 (Dekker's FastTwoSum).
inline TwoSum fastTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// A vector held as an unevaluated sum hi + lo, as produced by subtracting
// two points exactly.
struct Vec3dd {
  Vec3d hi, lo;
};

inline Vec3dd exactDifference(const Vec3d& a, const Vec3d& b) {
  const TwoSum x = twoSum(a.x, -b.x);
  const TwoSum y = twoSum(a.y, -b.y);
  const TwoSum z = twoSum(a.z, -b.z);
  return {{x.s, y.s, z.s}, {x.e, y.e, z.e}};
}

// a + (b - a) s in double-double arithmetic: the point at parameter s on
// the line through a and b, exactly on that line to O(eps^2) even when it is
// close to the origin (the receiver point). A rounding of s only slides the
// point along the line.
inline Vec3dd pointOnLine(const Vec3dd& a, const Vec3dd& b, double s) {
  auto component = [s](double ah, double al, double bh, double bl) {
    const TwoSum e = twoSum(bh, -ah);
    const double elo = e.e + (bl - al);
    const double ph = e.s * s;
    const double plo = std::fma(e.s, s, -ph) + elo * s;
    const TwoSum sum = twoSum(ah, ph);
    const TwoSum out = fastTwoSum(sum.s, sum.e + (al + plo));
    return out;
  };
  const TwoSum x = component(a.hi.x, a.lo.x, b.hi.x, b.lo.x);
  const TwoSum y = component(a.hi.y, a.lo.y, b.hi.y, b.lo.y);
  const TwoSum z = component(a.hi.z, a.lo.z, b.hi.z, b.lo.z);
  return {{x.s, y.s, z.s}, {x.e, y.e, z.e}};
}

// Cross product of two vectors given as hi + lo, accurate to a few ulp of
// each component of the result even when a and b are nearly parallel: the
// hi x hi part is computed with compensated products, the hi x lo parts are
// small corrections for which plain arithmetic suffices (their rounding is
// of order eps^2 |a||b|).
inline Vec3d accurateCross(const Vec3dd& a, const Vec3dd& b) {
  const Vec3d main{differenceOfProducts(a.hi.y, b.hi.z, a.hi.z, b.hi.y),
                   differenceOfProducts(a.hi.z, b.hi.x, a.hi.x, b.hi.z),
                   differenceOfProducts(a.hi.x, b.hi.y, a.hi.y, b.hi.x)};
  return main + (cross(a.hi, b.lo) + cross(a.lo, b.hi));
}

}  // namespace isolux
