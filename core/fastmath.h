// Elementary functions the irradiance kernel spends its time in, as inline
// code the compiler can schedule (and vectorize) instead of a libm call.
#pragma once

#include <numbers>

#include "core/simd.h"

namespace isolux {

// The angle of the vector (d, s) with s >= 0, in [0, pi]: atan2(s, d) for
// non-negative s, which is how Lambert's formula meets it (s = |a x b|,
// d = a . b). Cephes' atan reduction to |z| <= tan(pi/8) and its rational
// approximation (Moshier, "Methods and Programs for Mathematical Functions",
// 1989), accurate to about 1 ulp; tests/core/fastmath_test.cpp measures it
// against std::atan2.
//
// Branch-free: the reduction is chosen by selects, so random directions cost
// no mispredicted branches. One template for one double and for four lanes
// (core/simd.h): each lane computes exactly what the scalar does.
template <class T>
[[gnu::always_inline]] inline T angleOfLanes(T s, T d) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTan3Pi8 = 2.41421356237309504880;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - double(pi/2)
  const T zero = broadcast<T>(0.0);
  const T ad = pick(d < 0, -d, d);
  // Reduce atan(s / ad) to base + atan(z) with |z| <= tan(pi/8): beyond
  // 3pi/8 (and for d == 0) z = -ad/s, beyond about pi/6 (Cephes' split)
  // z = (s - ad)/(s + ad), else z = s/ad.
  const auto steep = s > kTan3Pi8 * ad;
  const auto middle = maskAnd(maskNot(steep), s > 0.66 * ad);
  const T num = pick(steep, -ad, pick(middle, s - ad, s));
  T den = pick(steep, s, pick(middle, s + ad, ad));
  den = pick(den > 0, den, broadcast<T>(1.0));  // s = d = 0 gives num = 0: angle 0
  const T base = pick(steep, broadcast<T>(kPi / 2), pick(middle, broadcast<T>(kPi / 4), zero));
  const T correction =
      pick(steep, broadcast<T>(kMoreBits), pick(middle, broadcast<T>(0.5 * kMoreBits), zero));
  const T z = num / den;
  const T z2 = z * z;
  const T p = (((-8.750608600031904122785e-1 * z2 - 1.615753718733365076637e1) * z2 -
                7.500855792314704667340e1) *
                   z2 -
               1.228866684490136173410e2) *
                  z2 -
              6.485021904942025371773e1;
  const T q = ((((z2 + 2.485846490142306297962e1) * z2 + 1.650270098316988542046e2) * z2 +
                4.328810604912902668951e2) *
                   z2 +
               4.853903996359136964868e2) *
                  z2 +
              1.945506571482613964425e2;
  const T angle = base + (z + z * (z2 * p / q) + correction);
  return pick(d < 0, kPi - angle, angle);
}

inline double angleOf(double s, double d) {
  return angleOfLanes(s, d);
}

}  // namespace isolux
