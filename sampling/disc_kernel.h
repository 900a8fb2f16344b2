// The disc emitter's irradiance kernel, templated on the scalar type like the
// polygon kernel (included from sampling/irradiance_kernel.h; it uses that
// header's edgeTerm for the chord a horizon cuts off).
#pragma once

#include <cmath>
#include <numbers>

#include "core/jet.h"
#include "core/quadrature.h"
#include "core/vecmath.h"
#include "sampling/emitter.h"

namespace isolux::kernel {

// --- Disc.
//
// With the disc's frame (u, v, w), radius a, the receiver point at
// p = (p_u, p_v, h) in that frame, rho^2 = p_u^2 + p_v^2, A = a^2 + rho^2 + h^2,
// B = 2 a rho and S = sqrt(A^2 - B^2) = sqrt(((a - rho)^2 + h^2)((a + rho)^2 + h^2)),
// the contour form of Lambert's law, G = (1/2) n . oint (dr x r)/|r|^2 over the
// rim, integrates in closed form when the whole disc is above the horizon:
//   G = -2 a^2 h (n_u p_u + n_v p_v) / (S (A + S)) + n_w D_w,
//   D_w = -2 a^2 h^2 / (S (S + m))   if m = rho^2 + h^2 - a^2 > 0,
//   D_w = -(S - m) / (2 S)            otherwise (the two forms avoid cancellation),
// all times pi. On the sphere through the rim with centre c + s w (radius
// R = sqrt(a^2 + s^2)), m = 2 h s and S = 2 h R, so the axial component
// -pi D_w = (pi / 2)(1 - s / R) is constant: the seed's isolux sphere
// (Sec. 3.1, Eq. (1)), E_w = (pi L / 2)(1 - s / R) = pi L a^2 / (a^2 + z0^2)
// with z0 = s + R the sphere's point opposite the disc centre.
//
// A disc straddling the horizon is the visible arc plus the chord where the
// horizon cuts it; the chord is a straight edge (edgeTerm), the arc is
// integrated by Gauss-Legendre when B/A < 0.1 (the integrand's poles are then
// far from the arc: 32 nodes give ~1e-23 relative) and in closed form
// otherwise.

template <class T>
struct DiscLocal {
  T pu, pv, h;
};

// The arc integral  I = -int_{phi0}^{phi1} n . (r x dr/dphi) / |r|^2 dphi  in the
// disc frame, where n = (nu, nv, nw).
template <class T, class N>
T discArcIntegral(const DiscLocal<T>& p, const T& a, N nu, N nv, N nw, const T& phi0,
                  const T& phi1) {
  using std::abs;
  using std::atan2;
  using std::cos;
  using std::log1p;
  using std::sin;
  using std::sqrt;
  const T rho2 = p.pu * p.pu + p.pv * p.pv;
  const T A = a * a + rho2 + p.h * p.h;
  const T c1 = a * (nu * p.h - nw * p.pu);  // coefficient of cos(phi) in n.(r x dr)
  const T c2 = a * (nv * p.h - nw * p.pv);  // coefficient of sin(phi)
  const T c0 = nw * a * a;
  const T B2 = T(4) * a * a * rho2;
  if (B2 < T(0.01) * A * A) {
    const GaussLegendreRule rule = gaussLegendre(32);
    const T half = (phi1 - phi0) * T(0.5), mid = (phi1 + phi0) * T(0.5);
    T sum = T(0);
    for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
      const T phi = mid + half * T(rule.nodes[k]);
      const T cp = cos(phi), sp = sin(phi);
      const T den = A - T(2) * a * (p.pu * cp + p.pv * sp);
      sum += T(rule.weights[k]) * (c0 + c1 * cp + c2 * sp) / den;
    }
    return -sum * half;
  }
  // Closed form in theta = phi - psi, psi the direction of (p_u, p_v):
  // |r|^2 = A - B cos(theta).
  const T rho = sqrt(rho2);
  const T B = T(2) * a * rho;
  const T cpsi = p.pu / rho, spsi = p.pv / rho;
  const T psi = atan2(p.pv, p.pu);
  const T P1 = c1 * cpsi + c2 * spsi;              // coefficient of cos(theta)
  const T P2 = -c1 * spsi + c2 * cpsi;             // coefficient of sin(theta)
  const T Am = (a - rho) * (a - rho) + p.h * p.h;  // A - B
  const T Ap = (a + rho) * (a + rho) + p.h * p.h;  // A + B
  const T S = sqrt(Am * Ap);
  const T k = sqrt(Ap / Am);
  const T twoPi = T(2 * std::numbers::pi);
  // Antiderivative of 1/(A - B cos theta), continuous over the reals.
  auto J0 = [&](const T& theta) {
    const T turns(std::floor(static_cast<double>(valueOf((theta + T(std::numbers::pi)) / twoPi))));
    const T t = theta - turns * twoPi;  // in [-pi, pi)
    return (T(2) * atan2(k * sin(t * T(0.5)), cos(t * T(0.5))) + turns * twoPi) / S;
  };
  const T th0 = phi0 - psi, th1 = phi1 - psi;
  const T j0 = J0(th1) - J0(th0);
  const T jc = (A * j0 - (th1 - th0)) / B;
  const T d0 = A - B * cos(th0);
  const T y = B * (cos(th0) - cos(th1)) / d0;  // ln(d1/d0) = log1p(y)
  const T js = log1p(y) / B;
  return -(c0 * j0 + P1 * jc + P2 * js);
}

template <class T, class N>
T discFactor(const DiscEmitter& disc, const Vec3<T>& x, const Vec3<N>& n) {
  using std::acos;
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  Vec3d u, v;
  orthonormalBasis(disc.normal, u, v);
  const Vec3d& w = disc.normal;
  const Vec3<T> rel = x - Vec3<T>(disc.center);
  const DiscLocal<T> p{dotN(u, rel), dotN(v, rel), dotN(w, rel)};
  if (!(p.h > T(0))) return T(0);
  const N nu = dot(n, Vec3<N>(u)), nv = dot(n, Vec3<N>(v)), nw = dot(n, Vec3<N>(w));
  const T a = T(disc.radius);

  // Horizon: the rim point at angle phi is visible when
  // a (nu cos phi + nv sin phi) > n . p =: np.
  const T np = nu * p.pu + nv * p.pv + nw * p.h;
  const N K = N(disc.radius) * sqrt(nu * nu + nv * nv);
  if (!(np < T(K))) return T(0);  // the whole disc is at or below the horizon
  if (np < -T(K)) {
    // The whole disc is above the horizon: closed form.
    const T rho2 = p.pu * p.pu + p.pv * p.pv;
    const T A = a * a + rho2 + p.h * p.h;
    const T m = rho2 + p.h * p.h - a * a;
    T S;
    if (T(16) * a * a * rho2 > A * A) {
      const T rho = sqrt(rho2);
      S = sqrt(((a - rho) * (a - rho) + p.h * p.h) * ((a + rho) * (a + rho) + p.h * p.h));
    } else {
      S = sqrt(A * A - T(4) * a * a * rho2);
    }
    const T radial = -T(2) * a * a * p.h * (nu * p.pu + nv * p.pv) / (S * (A + S));
    const T axial = m > T(0) ? -T(2) * a * a * p.h * p.h / (S * (S + m)) : -(S - m) / (T(2) * S);
    return T(std::numbers::pi) * (radial + nw * axial);
  }

  // Straddling: visible arc phi in (chi - alpha, chi + alpha), then the chord.
  const N chi = atan2(nv, nu);
  const T alpha = acos(np / T(K));
  const T phi0 = T(chi) - alpha, phi1 = T(chi) + alpha;
  const T arc = discArcIntegral(p, a, nu, nv, nw, phi0, phi1);
  auto rim = [&](const T& phi) { return Vec3<T>(a * cos(phi) - p.pu, a * sin(phi) - p.pv, -p.h); };
  const Vec3<N> nLocal(nu, nv, nw);
  // Chord from q(phi1) back to q(phi0): term beta n . unit(r_next x r_cur).
  const T chord = edgeTerm(rim(phi0), rim(phi1), nLocal);
  return T(0.5) * (arc + chord);
}

}  // namespace isolux::kernel
