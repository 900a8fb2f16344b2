#include "sampling/face_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

#include "core/polygon.h"
#include "sampling/face_reconstruction.h"

namespace isolux {

namespace {

struct Range {
  double lo = 0, hi = 0;
};

// The emitter's extent along w (its support in both directions).
Range emitterRange(const Emitter& e, const Vec3d& w) {
  if (const auto* p = std::get_if<PolygonEmitter>(&e)) {
    Range r{dot(w, p->vertices[0]), dot(w, p->vertices[0])};
    for (const Vec3d& v : p->vertices) {
      r.lo = std::min(r.lo, dot(w, v));
      r.hi = std::max(r.hi, dot(w, v));
    }
    return r;
  }
  const auto& d = std::get<DiscEmitter>(e);
  const double c = dot(w, d.center), wm = dot(w, d.normal);
  const double half = d.radius * std::sqrt(std::max(0.0, dot(w, w) - wm * wm));
  return {c - half, c + half};
}

Range cornersRange(const Vec3d (&corners)[4], const Vec3d& w) {
  Range r{dot(w, corners[0]), dot(w, corners[0])};
  for (const Vec3d& c : corners) {
    r.lo = std::min(r.lo, dot(w, c));
    r.hi = std::max(r.hi, dot(w, c));
  }
  return r;
}

double emitterArea(const Emitter& e) {
  if (const auto* p = std::get_if<PolygonEmitter>(&e)) return polygonArea(p->vertices);
  const auto& d = std::get<DiscEmitter>(e);
  return std::numbers::pi * d.radius * d.radius;
}

// x^n for a small n >= 0.
double power(double x, int n) {
  double r = 1;
  for (int i = 0; i < n; ++i)
    r *= x;
  return r;
}

// q^(k/2) for q >= 0.
double halfPower(double q, int k) {
  return k % 2 == 0 ? power(q, k / 2) : power(q, k / 2) * std::sqrt(q);
}

// max over a in [amin, amax] of a^p / r^k, where r^2 >= max(dmin^2, a^2 +
// b^2): a^p / (a^2 + b^2)^(k/2) rises to its maximum at a^2 = p b^2 / (k -
// p) and falls after it; a^p / dmin^k bounds it too.
double offsetPower(double amin, double amax, double b, double dmin, int p, int k) {
  double bound = power(amax, p) / power(dmin, k);
  if (b > 0) {
    const double a = std::clamp(b * std::sqrt(static_cast<double>(p) / (k - p)), amin, amax);
    bound = std::min(bound, power(a, p) / halfPower(a * a + b * b, k));
  }
  return bound;
}

// max over x in [lo, hi] (0 <= lo <= hi <= 1) of |24 x^2 - 4| (monotone in
// x) and of |72 x - 192 x^3| (its interior extremum at x^2 = 1/8).
double quadraticFactor(double lo, double hi) {
  return std::max(std::abs(24 * lo * lo - 4), std::abs(24 * hi * hi - 4));
}
double cubicFactor(double lo, double hi) {
  auto f = [](double x) { return std::abs(72 * x - 192 * x * x * x); };
  const double xStar = std::sqrt(0.125);
  return std::max({f(lo), f(hi), lo < xStar && xStar < hi ? f(xStar) : 0.0});
}

// Bounds on the integrand's pure derivatives along one axis w of the
// plane (unit, in the receiver's plane), per unit emitter area and
// radiance. With a = d.w, x = a / r, g = r^-4:
//   g_ww  = 24 a^2 r^-8 - 4 r^-6,      g_w = -4 a r^-6,
//   g_www = 72 a r^-8 - 192 a^3 r^-10,
//   f_ww  = N M g_ww + 2 N mu g_w,     f_www = N M g_www + 3 N mu g_ww,
// each difference of two non-negative terms at most the larger.
// N <= min(hmax, r) and M <= min(mmax, r) trade a power of r for a height.
//
// Or, with x = a / r in [xlo, xhi] (xlo = amin / rmax, xhi = amax / dmin):
//   f_ww  = N M r^-6 (24 x^2 - 4) - 8 N mu x r^-5
//   f_www = N M r^-7 x (72 - 192 x^2) + 3 N mu r^-6 (24 x^2 - 4),
// whose factors in x are bounded on that range: on an emitter piece seen
// from the cell in a narrow range of directions this keeps the sign
// changes of 24 x^2 - 4 that the first form loses. The smaller of the two.
struct AxisPowers {
  double amin, amax, b, dmin, rmax, hmax, mmax;
  double offset(int p, int k) const { return offsetPower(amin, amax, b, dmin, p, k); }
  // max of N M a^p r^-k and of N a^p r^-k over the pairs.
  double nm(int p, int k) const {
    return std::min(
        {hmax * mmax * offset(p, k), std::min(hmax, mmax) * offset(p, k - 1), offset(p, k - 2)});
  }
  double n(int p, int k) const { return std::min(hmax * offset(p, k), offset(p, k - 1)); }
  // max of N M r^-k and of N r^-k.
  double nmPower(int k) const {
    return std::min({hmax * mmax / power(dmin, k), std::min(hmax, mmax) / power(dmin, k - 1),
                     1 / power(dmin, k - 2)});
  }
  double nPower(int k) const { return std::min(hmax / power(dmin, k), 1 / power(dmin, k - 1)); }
  double xlo() const { return std::min(1.0, amin / rmax); }
  double xhi() const { return std::min(1.0, amax / dmin); }
  double second(double mu) const {
    const double offsets = std::max(24 * nm(2, 8), 4 * nm(0, 6)) + 8 * mu * n(1, 6);
    const double directions =
        nmPower(6) * quadraticFactor(xlo(), xhi()) + 8 * mu * nPower(5) * xhi();
    return std::min(offsets, directions);
  }
  double third(double mu) const {
    const double offsets =
        std::max(72 * nm(1, 8), 192 * nm(3, 10)) + 3 * mu * std::max(24 * n(2, 8), 4 * n(0, 6));
    const double directions =
        nmPower(7) * cubicFactor(xlo(), xhi()) + 3 * mu * nPower(6) * quadraticFactor(xlo(), xhi());
    return std::min(offsets, directions);
  }
};

// The pieces an emitter is bounded in: a convex polygon large against its
// distance from the cell (roughly: the choice only affects tightness) as the triangles of its fan,
// each cut into four by its midpoints until they are small against that distance; otherwise the
// emitter itself. Bounding each piece on its own keeps the range of directions (and distances) from
// the cell to it narrow.
void emitterPieces(const Emitter& e, const Vec3d& from, std::vector<Emitter>& out) {
  const auto* p = std::get_if<PolygonEmitter>(&e);
  const double diameter = p ? polygonDiameter(p->vertices) : 0;
  const double distance = p ? length(polygonCentroid(p->vertices) - from) - 0.5 * diameter : 0;
  if (!p || !(distance > 0) || diameter <= 0.35 * distance || !isConvex(p->vertices)) {
    out.push_back(e);
    return;
  }
  std::vector<std::array<Vec3d, 3>> triangles, next;
  for (std::size_t i = 1; i + 1 < p->vertices.size(); ++i)
    triangles.push_back({p->vertices[0], p->vertices[i], p->vertices[i + 1]});
  for (int level = 0; level < 2; ++level) {
    next.clear();
    for (const auto& t : triangles) {
      const double size = std::max({length(t[1] - t[0]), length(t[2] - t[1]), length(t[0] - t[2])});
      if (size <= 0.35 * distance) {
        next.push_back(t);
        continue;
      }
      const Vec3d a = 0.5 * (t[0] + t[1]), b = 0.5 * (t[1] + t[2]), c = 0.5 * (t[2] + t[0]);
      next.push_back({t[0], a, c});
      next.push_back({a, t[1], b});
      next.push_back({c, b, t[2]});
      next.push_back({a, b, c});
    }
    triangles.swap(next);
  }
  for (const auto& t : triangles)
    out.push_back(PolygonEmitter{{t[0], t[1], t[2]}, p->normal, p->radiance});
}

void addPieceBounds(const Emitter& e, const Vec3d (&corners)[4], const Vec3d& centre,
                    const FaceFrame& frame, CellDerivativeBounds& b);

}  // namespace

CellDerivativeBounds cellDerivativeBounds(std::span<const Emitter> emitters, const FaceFrame& frame,
                                          double s0, double s1, double t0, double t1) {
  const Vec3d corners[4] = {frame.point(s0, t0), frame.point(s1, t0), frame.point(s1, t1),
                            frame.point(s0, t1)};
  const Vec3d centre = frame.point(0.5 * (s0 + s1), 0.5 * (t0 + t1));
  CellDerivativeBounds b;
  std::vector<Emitter> pieces;
  for (const Emitter& whole : emitters) {
    pieces.clear();
    emitterPieces(whole, centre, pieces);
    for (const Emitter& e : pieces)
      addPieceBounds(e, corners, centre, frame, b);
  }
  return b;
}

namespace {

void addPieceBounds(const Emitter& e, const Vec3d (&corners)[4], const Vec3d& centre,
                    const FaceFrame& frame, CellDerivativeBounds& b) {
  const Vec3d& n = frame.normal;
  const Vec3d& u = frame.u;
  const Vec3d& v = frame.v;
  const double plane = dot(n, corners[0]);
  {
    const double radiance = std::visit([](const auto& x) { return x.radiance; }, e);
    const Vec3d m = std::visit([](const auto& x) { return x.normal; }, e);
    // Heights of the emitter above the receiver's plane: none above, no
    // light anywhere on the plane.
    const double hmax = emitterRange(e, n).hi - plane;
    if (hmax <= 0 || radiance <= 0) return;
    // Signed distances of the cell's corners to the emitter's plane
    // (positive in front); none in front, no light on the cell.
    const double emitterPlane = std::visit(
        [&](const auto& x) {
          if constexpr (std::is_same_v<std::decay_t<decltype(x)>, PolygonEmitter>) {
            return dot(m, x.vertices[0]);
          } else {
            return dot(m, x.center);
          }
        },
        e);
    const Range front = cornersRange(corners, m);
    const double mlo = front.lo - emitterPlane, mhi = front.hi - emitterPlane;
    if (mhi <= 0) return;
    // A lower bound on |p - q|: the largest separation along a few
    // directions (the planes' normals, the frame's axes, the world axes,
    // centre to centre).
    const Vec3d toEmitter =
        std::visit(
            [](const auto& x) {
              if constexpr (std::is_same_v<std::decay_t<decltype(x)>, PolygonEmitter>) {
                return polygonCentroid(x.vertices);
              } else {
                return x.center;
              }
            },
            e) -
        centre;
    Vec3d directions[8] = {n, m, u, v, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
    if (length(toEmitter) > 0) directions[7] = normalize(toEmitter);
    double dmin = 0;
    Range alongU{}, alongV{}, cellU{}, cellV{};
    for (int k = 0; k < 8; ++k) {
      const Range a = emitterRange(e, directions[k]), c = cornersRange(corners, directions[k]);
      dmin = std::max({dmin, a.lo - c.hi, c.lo - a.hi});
      if (k == 2) {
        alongU = a;
        cellU = c;
      } else if (k == 3) {
        alongV = a;
        cellV = c;
      }
    }
    const double area = emitterArea(e);
    if (!(dmin > 0)) {
      b.smooth = false;
      b.upper += radiance * std::numbers::pi;
      return;
    }
    const double cr = std::min(1.0, hmax / dmin), ce = std::min(1.0, mhi / dmin);
    b.upper += radiance * std::min(std::numbers::pi, area * cr * ce / (dmin * dmin));
    // The emitter's plane crossing the cell puts a kink in E. A cell that
    // only touches it (a wall whose top edge lies in a ceiling panel's
    // plane) keeps M >= 0 throughout, and f = N M r^-4 there unclipped; the
    // slack covers the rounding of M at corners on the plane (E is
    // proportional to M next to it).
    if (mlo < -1e-12 * dmin) {
      b.smooth = false;
      return;
    }
    // Offsets along each axis (a = d.u at most amax), and the part of r
    // across it: at least the separations along the two other axes.
    const auto separation = [](const Range& x, const Range& y) {
      return std::max({0.0, x.lo - y.hi, y.lo - x.hi});
    };
    const double sepN = std::max(0.0, emitterRange(e, n).lo - plane);
    const double sepU = separation(alongU, cellU), sepV = separation(alongV, cellV);
    const double offsetU = std::max(std::abs(cellU.hi - alongU.lo), std::abs(alongU.hi - cellU.lo));
    const double offsetV = std::max(std::abs(cellV.hi - alongV.lo), std::abs(alongV.hi - cellV.lo));
    // The smallest |a| (0 when the ranges overlap), and the largest r.
    const double rmax = std::sqrt(
        power(std::max(std::abs(cellU.hi - alongU.lo), std::abs(alongU.hi - cellU.lo)), 2) +
        power(std::max(std::abs(cellV.hi - alongV.lo), std::abs(alongV.hi - cellV.lo)), 2) +
        power(std::max(std::abs(emitterRange(e, n).lo - plane), hmax), 2));
    const AxisPowers pu{sepU, offsetU, std::hypot(sepN, sepV), dmin, rmax, hmax, mhi};
    const AxisPowers pv{sepV, offsetV, std::hypot(sepN, sepU), dmin, rmax, hmax, mhi};
    const double muU = std::abs(dot(m, u)), muV = std::abs(dot(m, v));
    const double weight = radiance * area;
    b.uu += weight * pu.second(muU);
    b.vv += weight * pv.second(muV);
    b.uuu += weight * pu.third(muU);
    b.vvv += weight * pv.third(muV);
  }
}

}  // namespace

double interpolantLowerBound(int degreeU, int degreeV, double nodeMin, double nodeMax) {
  const double lebesgue = (degreeU == 2 ? 1.25 : 1.0) * (degreeV == 2 ? 1.25 : 1.0);
  return nodeMin - 0.5 * (lebesgue - 1) * (nodeMax - nodeMin);
}

double cellErrorBound(const CellDerivativeBounds& b, int degreeU, int degreeV, double hu, double hv,
                      double nodeMin, double nodeMax) {
  // The range bound: E in [0, upper], P in [lower, upper'] (weights that
  // sum to 1, absolute sum at most Lambda_u Lambda_v).
  const double lebesgue = (degreeU == 2 ? 1.25 : 1.0) * (degreeV == 2 ? 1.25 : 1.0);
  const double pLow = interpolantLowerBound(degreeU, degreeV, nodeMin, nodeMax);
  const double pHigh = nodeMax + 0.5 * (lebesgue - 1) * (nodeMax - nodeMin);
  const double range = std::max(b.upper - pLow, pHigh);
  if (!b.smooth) return range;
  const CellAxisErrors e = cellAxisErrors(b, degreeU, degreeV, hu, hv);
  const double lu = degreeU == 2 ? 1.25 : 1.0, lv = degreeV == 2 ? 1.25 : 1.0;
  return std::min({range, e.u + lu * e.v, e.v + lv * e.u});
}

CellAxisErrors cellAxisErrors(const CellDerivativeBounds& b, int degreeU, int degreeV, double hu,
                              double hv) {
  if (!b.smooth) return {INFINITY, INFINITY};
  // Interpolation error per axis on every row (column) of the cell: the
  // remainder of linear interpolation, h^2/8 f'', and of quadratic on
  // three equispaced nodes, h^3/(72 sqrt 3) f''' (max |s (s - h/2)(s - h)|
  // = h^3 / (12 sqrt 3), over 3!).
  const double cubic = 1 / (72 * std::sqrt(3.0));
  return {degreeU == 1 ? hu * hu / 8 * b.uu : hu * hu * hu * cubic * b.uuu,
          degreeV == 1 ? hv * hv / 8 * b.vv : hv * hv * hv * cubic * b.vvv};
}

}  // namespace isolux
