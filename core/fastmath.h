// Elementary functions the irradiance kernel spends its time in, as inline
// code the compiler can schedule (and vectorize) instead of a libm call.
#pragma once

#include <numbers>

namespace isolux {

// The angle of the vector (d, s) with s >= 0, in [0, pi]: atan2(s, d) for
// non-negative s, which is how Lambert's formula meets it (s = |a x b|,
// d = a . b). Cephes' atan reduction to |z| <= tan(pi/8) and its rational
// approximation (Moshier, "Methods and Programs for Mathematical Functions",
// 1989), accurate to about 1 ulp; tests/core/fastmath_test.cpp measures it
// against std::atan2.
inline double angleOf(double s, double d) {
  constexpr double kPi = std::numbers::pi;
  constexpr double kTan3Pi8 = 2.41421356237309504880;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - double(pi/2)
  const double ad = d < 0 ? -d : d;
  // Reduce atan(s / ad) to atan(z) + base with |z| <= tan(pi/8).
  double z, base, correction;
  if (s > kTan3Pi8 * ad) {  // beyond 3pi/8 (and d == 0)
    z = -ad / s;
    base = kPi / 2;
    correction = kMoreBits;
  } else if (s > 0.66 * ad) {  // beyond about pi/6 (Cephes' split)
    z = (s - ad) / (s + ad);
    base = kPi / 4;
    correction = 0.5 * kMoreBits;
  } else {
    if (!(ad > 0)) return s == s ? 0.0 : s;  // s = d = 0; NaN propagates
    z = s / ad;
    base = 0;
    correction = 0;
  }
  const double z2 = z * z;
  const double p =
      (((-8.750608600031904122785e-1 * z2 - 1.615753718733365076637e1) * z2 -
        7.500855792314704667340e1) * z2 - 1.228866684490136173410e2) * z2 -
      6.485021904942025371773e1;
  const double q =
      ((((z2 + 2.485846490142306297962e1) * z2 + 1.650270098316988542046e2) * z2 +
        4.328810604912902668951e2) * z2 + 4.853903996359136964868e2) * z2 +
      1.945506571482613964425e2;
  const double angle = base + (z + z * (z2 * p / q) + correction);
  return d < 0 ? kPi - angle : angle;
}

}  // namespace isolux
