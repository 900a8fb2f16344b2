// The first half of backprojection (meshing/backprojection.h), in doubles:
// from a receiver point x, the occluders' parts inside the pyramid from x to
// the emitter, centrally projected from x onto the emitter's plane. Both
// ways of finishing the computation start here: exactly with CGAL's
// Boolean operations (backprojection.cpp) and by clipping boundary
// fragments in doubles (fragment_backprojection.cpp).
#pragma once

#include <span>
#include <vector>

#include "core/geometry.h"
#include "meshing/occluders.h"
#include "sampling/emitter.h"

namespace isolux {

// The emitter's frame: origin at its centroid, w along its front normal.
Frame emitterFrame(const PolygonEmitter& emitter);

// 2D coordinates of a point in a frame's (u, v) plane.
inline Vec2d local2(const Frame& frame, const Vec3d& p) {
  const Vec3d l = frame.toLocal(p);
  return {l.x, l.y};
}

// Polygons in the plane, stored flat: polygon k is
// points[offsets[k], offsets[k + 1]). Kept between calls by the hot loops so
// that their buffers are allocated once per thread, not once per point.
struct FlatPolygons {
  std::vector<Vec2d> points;
  std::vector<std::size_t> offsets{0};

  std::size_t size() const { return offsets.size() - 1; }
  std::span<const Vec2d> operator[](std::size_t k) const {
    return {points.data() + offsets[k], offsets[k + 1] - offsets[k]};
  }
  void clear() {
    points.clear();
    offsets.assign(1, 0);
  }
};

// The blockers seen from x against `hull` (the convex hull, counter-
// clockwise seen from the emitter's front, of the emitter's part above x's
// horizon): each candidate's parts inside the pyramid from x through the
// hull scaled by 1.01 about its centre (so that projections reach past the
// emitter's edges, which the caller then cuts exactly), projected onto the
// emitter's plane, in `frame`'s 2D coordinates. Each polygon is convex (up
// to rounding) and in the order clipping left it; degenerate ones (fewer
// than 3 points) are dropped. Occluders seen edge-on from x and occluders
// in the emitter's plane block nothing and are skipped. Convex occluders
// are clipped whole, others piece by piece (triangles).
// The polygons are appended to `out` (not cleared first); no allocation
// once out's and this thread's buffers have grown.
void projectBlockers(const Frame& frame, std::span<const Vec3d> hull, const Vec3d& x,
                     const OccluderSet& occluders, std::span<const int> candidates,
                     FlatPolygons& out);
// The same as separate polygons.
std::vector<std::vector<Vec2d>> projectBlockers(const Frame& frame, std::span<const Vec3d> hull,
                                                const Vec3d& x, const OccluderSet& occluders,
                                                std::span<const int> candidates);

// clipConvexPolygon (core/clip.h), the same arithmetic and result, into
// `out` (cleared first; must not alias `vertices`), with `distances` as
// scratch: no allocation once both have grown.
void clipConvexPolygonInto(std::span<const Vec3d> vertices, const Plane& plane,
                           std::vector<double>& distances, std::vector<Vec3d>& out);

}  // namespace isolux
