// The polygon kernel for four receiver points at once, on GCC vector types
// (AVX2 registers in the x86-64-v3 clone, pairs of SSE2 registers in the
// baseline one; core/target.h). Used by the batch entry point for convex
// emitters.
//
// The clipped polygon is summed edge by edge without branches: each edge
// contributes its part above the horizon (from a' to b', either end
// replaced by the edge's horizon crossing when it lies below), and the
// chord from the exit crossing to the entry crossing closes it. For a
// convex polygon there is at most one of each.
//
// Lanes that need the scalar kernel's exact arithmetic (an edge seen at
// nearly pi, a horizon crossing much closer to the point than its edge's
// ends, more than one exit) are reported, not computed: the caller runs
// polygonFactor for them. All other lanes agree with polygonFactor to
// rounding (the same formulas, summed in another order).
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

#include "core/fastmath.h"
#include "core/simd.h"
#include "core/vecmath.h"

namespace isolux::kernel {

inline constexpr int kLanes = 4;
inline constexpr std::size_t kMaxLaneVertices = 8;

[[gnu::always_inline]] inline v4d splat(double x) {
  return broadcast<v4d>(x);
}

struct V4Vec {
  v4d x, y, z;
};

namespace lanes {

[[gnu::always_inline]] inline v4d sqrt(v4d x) {
  return v4d{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
}
[[gnu::always_inline]] inline v4d dot(const V4Vec& a, const V4Vec& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline V4Vec select(v4m m, const V4Vec& a, const V4Vec& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}

// edgeTerm's common path per lane; `scalar` collects the lanes where it
// does not apply (beta > 150 degrees).
[[gnu::always_inline]] inline v4d edgeTerms(const V4Vec& a, const V4Vec& b, const V4Vec& n,
                                            bool alongHorizon, v4m& scalar) {
  const V4Vec e{b.x - a.x, b.y - a.y, b.z - a.z};
  const v4m useA = dot(a, a) < dot(b, b);
  const V4Vec s = select(useA, a, b);
  const V4Vec c{s.y * e.z - s.z * e.y, s.z * e.x - s.x * e.z, s.x * e.y - s.y * e.x};
  const v4d c2 = dot(c, c);
  const v4d d = dot(a, b);
  scalar |= (d < 0) & (c2 < (1.0 / 3.0) * (d * d));
  const v4d len = lanes::sqrt(c2);
  const v4d beta = angleOfLanes(len, d);
  const v4d nc = dot(n, c);
  const v4m positive = c2 > 0;
  const v4d t = alongHorizon ? (nc > 0 ? beta : -beta) : beta * nc / (positive ? len : splat(1.0));
  return positive ? t : splat(0.0);
}

}  // namespace lanes

// G(x_l, n_l) for four lanes and a convex polygon with at most
// kMaxLaneVertices vertices. Returns a bit mask of the lanes computed; the
// others are left for polygonFactor.
[[gnu::always_inline]] inline unsigned polygonFactorLanes(std::span<const Vec3d> vertices,
                                                          const Vec3d& frontNormal, const V4Vec& x,
                                                          const V4Vec& n, double (&out)[kLanes]) {
  const std::size_t count = vertices.size();
  // Vertices relative to each point, their heights above the horizon, and
  // the point's height in front of the emitter.
  V4Vec r[kMaxLaneVertices];
  v4d h[kMaxLaneVertices];
  v4d front = splat(0.0);
  for (std::size_t i = 0; i < count; ++i) {
    r[i] = {vertices[i].x - x.x, vertices[i].y - x.y, vertices[i].z - x.z};
    h[i] = lanes::dot(n, r[i]);
    front -= frontNormal.x * r[i].x + frontNormal.y * r[i].y + frontNormal.z * r[i].z;
  }
  v4d sum = splat(0.0);
  v4m scalar = {0, 0, 0, 0};
  v4m exits = {0, 0, 0, 0};  // minus the number of exits (masks are -1)
  V4Vec exitPoint{splat(0.0), splat(0.0), splat(0.0)}, entryPoint = exitPoint;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t j = i + 1 == count ? 0 : i + 1;
    const V4Vec& a = r[i];
    const V4Vec& b = r[j];
    const v4m inA = h[i] > 0, inB = h[j] > 0;
    const v4m crosses = inA ^ inB;
    const v4d s = (crosses ? h[i] : splat(0.0)) / (crosses ? h[i] - h[j] : splat(1.0));
    const V4Vec p{a.x + (b.x - a.x) * s, a.y + (b.y - a.y) * s, a.z + (b.z - a.z) * s};
    // The part of the edge above the horizon.
    const V4Vec from = lanes::select(inA, a, p), to = lanes::select(inB, b, p);
    const v4m exit = inA & ~inB, entry = ~inA & inB;
    exits += exit;
    exitPoint = lanes::select(exit, p, exitPoint);
    entryPoint = lanes::select(entry, p, entryPoint);
    // A crossing much closer to x than the edge's ends: the scalar kernel
    // keeps it exactly on the edge line.
    const v4d da = lanes::dot(a, a), db = lanes::dot(b, b);
    const v4d far = da > db ? da : db;
    scalar |= crosses & ~(lanes::dot(p, p) > (1.0 / 256) * far);
    const v4d term = lanes::edgeTerms(to, from, n, false, scalar);
    sum += (inA | inB) ? term : splat(0.0);
  }
  // The chord along the horizon, from the exit to the entry.
  const v4d chord = lanes::edgeTerms(entryPoint, exitPoint, n, true, scalar);
  const v4d g = 0.5 * (sum + (exits == -1 ? chord : splat(0.0)));
  const v4d result = (front > 0) & (g > 0) ? g : splat(0.0);
  const v4m ok = ~scalar & (exits >= -1);
  unsigned done = 0;
  for (int l = 0; l < kLanes; ++l) {
    out[l] = result[l];
    done |= ok[l] ? 1u << l : 0u;
  }
  return done;
}

}  // namespace isolux::kernel
