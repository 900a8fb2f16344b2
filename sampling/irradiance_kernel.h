// The irradiance kernels, templated on the scalar type.
//
// Instantiated for double (the production kernel), for Jet<double> (exact
// derivatives along a line), and in tests for a high-precision type (the
// stress test's oracle). Include this header only where a new instantiation
// is needed; everything else uses sampling/irradiance.h.
//
// T is the scalar of the receiver point (double, Jet<double>, float128...);
// N is the scalar of the receiver normal, which is constant along a line,
// so Jets need not carry its (zero) derivatives.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <type_traits>
#include <vector>

#include "core/fastmath.h"
#include "core/jet.h"
#include "core/quadrature.h"
#include "core/robust.h"
#include "core/vecmath.h"
#include "sampling/emitter.h"

namespace isolux::kernel {

// dot product of a normal (scalar N) with a point-dependent vector (T).
template <class N, class T>
T dotN(const Vec3<N>& n, const Vec3<T>& v) {
  return n.x * v.x + n.y * v.y + n.z * v.z;
}

// A few vertices live on the stack, uninitialized (the kernel writes before
// it reads); larger polygons fall back to the heap.
template <class V>
class Scratch {
 public:
  explicit Scratch(std::size_t capacity) {
    if constexpr (std::is_trivially_copyable_v<V>) {
      if (capacity <= kInline) {
        data_ = reinterpret_cast<V*>(inline_);
        return;
      }
    }
    heap_.resize(capacity);
    data_ = heap_.data();
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  V* data() { return data_; }

 private:
  static constexpr std::size_t kInline = 24;
  alignas(V) std::byte inline_[kInline * sizeof(V)];
  std::vector<V> heap_;
  V* data_ = nullptr;
};

// --- Vertex positions relative to the receiver point, and the operations
// Lambert's formula needs on them. For double these are exact differences
// (hi + lo) and compensated cross products (core/robust.h): the direction
// of r_i x r_{i+1} is what the formula weighs, and it is ill-conditioned
// exactly where it matters (points near an edge, just above the plane).
// Other scalar types use plain arithmetic.

template <class T>
struct RelativeVertex {
  using Type = Vec3<T>;
  template <class V>
  static Type make(const V& v, const Vec3<T>& x) {
    return Vec3<T>(v) - x;
  }
  static Vec3<T> value(const Type& r) { return r; }
};
template <>
struct RelativeVertex<double> {
  using Type = Vec3dd;
  static Type make(const Vec3d& v, const Vec3d& x) { return exactDifference(v, x); }
  static Vec3d value(const Type& r) { return r.hi + r.lo; }
};

inline double dotN(const Vec3d& n, const Vec3dd& r) {
  return dotN(n, r.hi) + dotN(n, r.lo);
}

// One edge's term of Eq. (2): beta * n . unit(a x b), beta the angle the
// edge subtends at x, computed as atan2(|a x b|, a . b) (never an acos).
//
// An edge along the horizon (both ends on the receiver's tangent plane, as
// the chord a clipping leaves) lies in a plane through x whose normal is n
// itself, so n . unit(a x b) = +-1 exactly; computing it would instead
// amplify the rounding of the clipped ends by 1/distance when x lies close
// to the chord (a receiver point just in front of the emitter's plane).
template <class N, class T>
T edgeTerm(const Vec3<T>& a, const Vec3<T>& b, const Vec3<N>& n, bool alongHorizon = false) {
  using std::atan2;
  using std::sqrt;
  const Vec3<T> c = cross(a, b);
  const T c2 = dot(c, c);
  if (!(c2 > T(0))) return T(0);  // a, b parallel: beta = 0 (x is never on an edge)
  const T s = sqrt(c2);
  const T beta = atan2(s, dot(a, b));
  if (alongHorizon) return dotN(n, c) > T(0) ? beta : -beta;
  return beta * dotN(n, c) / s;
}
// In double, a x b is computed as s x (b - a) with s the shorter of a and b
// (the identity a x b = a x (b - a) = b x (b - a)): for nearly parallel a, b
// (a small or distant edge) the edge vector b - a is exact and small, and
// crossing it with the shorter vector keeps a receiver point next to a
// vertex exact too. Only for nearly opposite a and b (x close to the edge
// itself, beta near pi, where the direction of a x b is ill-conditioned and
// beta/sin(beta) amplifies its error) is the compensated product needed.
inline double edgeTerm(const Vec3dd& a, const Vec3dd& b, const Vec3d& n,
                       bool alongHorizon = false) {
  const Vec3d e = b.hi - a.hi;
  Vec3d c = lengthSquared(a.hi) < lengthSquared(b.hi) ? cross(a.hi, e) : cross(b.hi, e);
  double c2 = dot(c, c);
  double d = dot(a.hi, b.hi);
  // |c|^2 + d^2 = |a|^2 |b|^2, so this is beta > 150 degrees.
  if (d < 0 && c2 < (1.0 / 3.0) * (d * d)) {
    c = accurateCross(a, b);
    c2 = dot(c, c);
    d += dot(a.hi, b.lo) + dot(a.lo, b.hi);
  }
  if (!(c2 > 0)) return 0;
  const double s = std::sqrt(c2);
  const double beta = angleOf(s, d);
  if (alongHorizon) return dot(n, c) > 0 ? beta : -beta;
  return beta * dot(n, c) / s;
}

// The point where edge (a, b) crosses the horizon plane, given the signed
// heights da > 0 >= db of its ends above that plane.
template <class T>
Vec3<T> horizonCrossing(const Vec3<T>& a, const Vec3<T>& b, const T& da, const T& db) {
  const T s = da / (da - db);
  return a + (b - a) * s;
}
// In double the crossing is kept exactly on the edge line (core/robust.h):
// the clipped edge's direction, seen from a receiver point next to it, is as
// ill-conditioned as the unclipped one.
// Computed plainly unless the crossing is much closer to x than the ends:
// its direction from x then has an error of eps |far end| / |p| <= 16 eps.
inline Vec3dd horizonCrossing(const Vec3dd& a, const Vec3dd& b, double da, double db) {
  const double s = da / (da - db);
  const Vec3d p = a.hi + (b.hi - a.hi) * s;
  const double far = std::max(lengthSquared(a.hi), lengthSquared(b.hi));
  if (lengthSquared(p) > (1.0 / 256) * far) return {p, {}};
  return pointOnLine(a, b, s);
}

// --- Polygon (seed Eq. (2)).
//
// G(x, n) = (1/2) sum_i beta_i n . unit(r_{i+1} x r_i), r_i = v_i - x, over
// the polygon clipped to the receiver's horizon {y : n . (y - x) > 0}.
// Clipping a non-convex polygon by one plane (Sutherland-Hodgman) may leave
// zero-width bridges along the horizon; they are traversed once each way, so
// their terms cancel and the sum stays exact.
//
// If `magnitude` is given it receives (1/2) sum_i |term_i|: the size of the
// numbers the sum cancels, so that magnitude / G is the kernel's condition
// number (used by the stress test). V, the vertex type, is Vec3d but for the
// stress test's perturbed high-precision inputs.
template <class T, class N, class V = Vec3d>
T polygonFactor(std::span<const V> vertices, const Vec3d& frontNormal, const Vec3<T>& x,
                const Vec3<N>& n, T* magnitude = nullptr) {
  using Rel = RelativeVertex<T>;
  using R = typename Rel::Type;
  if (magnitude) *magnitude = T(0);
  const std::size_t count = vertices.size();
  if (count < 3) return T(0);

  // Vertices relative to x, their heights above the horizon, and x's height
  // in front of the emitter (mean over vertices, robust to slight
  // non-planarity).
  Scratch<R> relative(count);
  Scratch<T> heights(count);
  R* r = relative.data();
  T* h = heights.data();
  T front = T(0);
  int above = 0;
  for (std::size_t i = 0; i < count; ++i) {
    r[i] = Rel::make(vertices[i], x);
    h[i] = dotN(n, r[i]);
    front -= dotN(frontNormal, r[i]);
    if (h[i] > T(0)) ++above;
  }
  if (!(front > T(0)) || above == 0) return T(0);  // behind the emitter, or below the horizon

  T sum = T(0);
  // onHorizon[i]: ring vertex i is a clipping crossing (nullptr: none is).
  auto accumulate = [&](const R* ring, std::size_t size, const unsigned char* onHorizon) {
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t j = i + 1 == size ? 0 : i + 1;  // no integer division on the hot path
      const bool horizonEdge = onHorizon && onHorizon[i] && onHorizon[j];
      const T term = edgeTerm(ring[j], ring[i], n, horizonEdge);
      sum += term;
      if (magnitude) *magnitude += T(0.5) * (term < T(0) ? -term : term);
    }
    // G >= 0; a rounding below zero (an emitter barely above the horizon)
    // is clamped.
    return sum > T(0) ? sum * T(0.5) : T(0);
  };
  if (above == static_cast<int>(count)) return accumulate(r, count, nullptr);

  // Clip to the horizon (Sutherland-Hodgman against one plane).
  Scratch<R> clippedStore(2 * count);
  Scratch<unsigned char> crossingStore(2 * count);
  R* clipped = clippedStore.data();
  unsigned char* crossing = crossingStore.data();
  std::size_t m = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = i + 1 == count ? 0 : i + 1;
    const bool inI = h[i] > T(0), inJ = h[j] > T(0);
    if (inI) {
      crossing[m] = 0;
      clipped[m++] = r[i];
    }
    if (inI != inJ) {
      crossing[m] = 1;
      clipped[m++] =
          inI ? horizonCrossing(r[i], r[j], h[i], h[j]) : horizonCrossing(r[j], r[i], h[j], h[i]);
    }
  }
  return accumulate(clipped, m, crossing);
}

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
