// Exact irradiance under occlusion by backprojection (Drettakis and Fiume
// 1994; Stewart and Ghali 1994): from a receiver point x, the visible part
// of an emitter is the emitter (clipped to x's horizon) minus the central
// projections from x, onto the emitter's plane, of every occluder's part
// lying between x and that plane. The difference is computed exactly with
// CGAL's 2D Boolean set operations on the projected polygons (exact
// constructions), and Lambert's formula is applied to every boundary loop of
// the result (outer boundaries counter-clockwise, holes subtracted).
//
// Exact up to the rounding of the projected vertices into doubles (each
// within a few ulps of the true projection): no sampling, no tolerance on
// the region's shape.
#pragma once

#include <span>
#include <vector>

#include "core/vecmath.h"
#include "meshing/occluders.h"
#include "sampling/emitter.h"

namespace isolux {

enum class Visibility {
  kFull,     // nothing blocks any of the emitter above x's horizon
  kPartial,  // some is blocked, some is visible
  kNone,     // all of the emitter above x's horizon is blocked
};

struct VisibleRegion {
  Visibility visibility = Visibility::kFull;
  // For kPartial: the visible part, as polygons with holes on the emitter's
  // plane (m). Outer loops counter-clockwise seen from the emitter's front,
  // holes clockwise.
  struct Part {
    std::vector<Vec3d> outer;
    std::vector<std::vector<Vec3d>> holes;
  };
  std::vector<Part> parts;
};

// What the receiver point x (unit normal n) sees of the emitter past the
// candidate occluders (indices into occluders.occluders(); typically
// OccluderSet::candidates of a shaft holding x and the emitter, without the
// emitter itself). Occluders whose plane passes through x are seen edge-on
// and block nothing (the receiver's own surface, a wall meeting it at x);
// occluders in the emitter's plane block nothing either.
VisibleRegion visibleRegion(const PolygonEmitter& emitter, const Vec3d& x, const Vec3d& n,
                            const OccluderSet& occluders, std::span<const int> candidates);

// The geometric factor G = E / L of the visible part of the emitter (see
// sampling/irradiance.h), exact. When more than half of the emitter's area
// is visible, G is computed as G(emitter) - G(blocked part), otherwise from
// the visible part directly: the smaller region is integrated, so that the
// result keeps its relative accuracy both near full light and near umbra.
struct OccludedFactor {
  double factor = 0;
  Visibility visibility = Visibility::kFull;
};
//
// occludedFactor clips the boundaries of the emitter and the projected
// blockers against each other in doubles (meshing/fragment_backprojection.cpp)
// and sums Lambert's formula over the surviving fragments, 10-100x faster
// than the exact Boolean operations and equal to them to rounding (tests);
// a non-convex emitter takes the exact path. Visibility kNone and kFull are
// decided on areas below 1e-12 of the emitter's visible base.
// occludedFactorExact is the CGAL computation, the oracle.
OccludedFactor occludedFactor(const PolygonEmitter& emitter, const Vec3d& x, const Vec3d& n,
                              const OccluderSet& occluders, std::span<const int> candidates);
OccludedFactor occludedFactorExact(const PolygonEmitter& emitter, const Vec3d& x, const Vec3d& n,
                                   const OccluderSet& occluders, std::span<const int> candidates);

}  // namespace isolux
