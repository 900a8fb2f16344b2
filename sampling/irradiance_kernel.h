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

}  // namespace isolux::kernel

#include "sampling/disc_kernel.h"
