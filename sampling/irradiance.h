// Exact irradiance from diffuse emitters of uniform radiance (seed Sec. 3.2,
// Eq. (2), Lambert's formula), with exact derivatives along receiver lines.
//
// Units: positions in metres, radiance L in W/(m^2 sr), irradiance E in W/m^2.
// The kernels return the dimensionless geometric factor G = E / L (pi times
// the point-to-emitter form factor), so that colour channels share one
// evaluation: E_c = L_c G.
//
// Conventions, shared by all kernels:
//  - x is the receiver point, n its unit normal; light arrives from the
//    half-space n . (y - x) > 0 (the receiver's horizon clips the emitter).
//  - Emitters are one-sided: a point on or behind the emitter's plane gets 0.
//  - The result is continuous as an emitter crosses the horizon.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>

#include "core/jet.h"
#include "core/vecmath.h"
#include "sampling/emitter.h"

namespace isolux {

// --- Counting. The seed compares methods by number of evaluations; every
// counted entry point below adds to an EvaluationCounter.
struct EvaluationCounts {
  std::uint64_t values = 0;       // evaluations of E alone
  std::uint64_t derivatives = 0;  // evaluations of E with E' and E''
  EvaluationCounts& operator+=(const EvaluationCounts& o) {
    values += o.values;
    derivatives += o.derivatives;
    return *this;
  }
  std::uint64_t total() const { return values + derivatives; }
};

// Thread-safe (relaxed atomics); batch entry points add once per chunk.
class EvaluationCounter {
 public:
  void add(const EvaluationCounts& c) {
    values_.fetch_add(c.values, std::memory_order_relaxed);
    derivatives_.fetch_add(c.derivatives, std::memory_order_relaxed);
  }
  EvaluationCounts counts() const {
    return {values_.load(std::memory_order_relaxed), derivatives_.load(std::memory_order_relaxed)};
  }
  void reset() {
    values_ = 0;
    derivatives_ = 0;
  }

 private:
  std::atomic<std::uint64_t> values_{0}, derivatives_{0};
};

// --- Pure kernels (uncounted). Defined in irradiance_kernel.h for any scalar
// type; instantiated here for double.

// G(x, n) for a polygon given by its vertices and unit front normal.
double polygonFactor(std::span<const Vec3d> vertices, const Vec3d& frontNormal, const Vec3d& x,
                     const Vec3d& n);
double discFactor(const DiscEmitter& disc, const Vec3d& x, const Vec3d& n);
// One directed edge's share of Lambert's formula: polygonFactor of a
// polygon wholly above x's horizon is the sum of edgeFactor(v_i, v_{i+1})
// over its edges (counter-clockwise seen from the front). Sums over edge
// fragments that close into loops (the boundary of a visible region, holes
// clockwise) give that region's G, whatever the order of the fragments.
double edgeFactor(const Vec3d& a, const Vec3d& b, const Vec3d& x, const Vec3d& n);

// Irradiance E(x, n) = L G(x, n), W/m^2.
double irradiance(const Emitter& emitter, const Vec3d& x, const Vec3d& n);

// The sum over emitters: the direct irradiance from all of them (uncounted).
double irradiance(std::span<const Emitter> emitters, const Vec3d& x, const Vec3d& n);

// E and its first and second derivatives with respect to t of
// E(origin + t direction, n): exact, by forward-mode differentiation
// through the kernel (core/jet.h). Units: W/m^2, per metre of t times
// |direction|, per its square.
struct LineDerivatives {
  double value = 0, first = 0, second = 0;
};
LineDerivatives irradianceAlongLine(const Emitter& emitter, const Vec3d& origin,
                                    const Vec3d& direction, const Vec3d& n, double t);

// --- Counted entry points.
double irradiance(const Emitter& emitter, const Vec3d& x, const Vec3d& n,
                  EvaluationCounter& counter);
LineDerivatives irradianceAlongLine(const Emitter& emitter, const Vec3d& origin,
                                    const Vec3d& direction, const Vec3d& n, double t,
                                    EvaluationCounter& counter);

// Many receiver points, one emitter: out[i] = E(points[i], normals[i]).
// Parallel over points (TBB). normals.size() is either points.size() or 1
// (one normal for all, as on a planar receiver).
void irradianceBatch(const Emitter& emitter, std::span<const Vec3d> points,
                     std::span<const Vec3d> normals, std::span<double> out,
                     EvaluationCounter& counter);

}  // namespace isolux
