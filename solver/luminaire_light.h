// Direct light from a luminaire (sampling/luminaire.h) past occluders:
// shadows of tabulated luminaires, exact in their geometry and bounded in
// their value as the unoccluded kernel is (docs/luminaires.md).
//
// An opening (rectangle or disc) is treated as backprojection treats a
// uniform emitter (meshing/backprojection.h): from the receiver point x,
// the visible part of a convex polygon holding the opening (the rectangle
// itself; for a disc, the square of half side sqrt(2) R, which holds every
// polar cell's outer polygon), facing x, is that polygon minus the central
// projections of the occluders in the shaft, exactly (CGAL). That region,
// triangulated, goes to visibleLuminaireIrradiance: the opening's adaptive
// cubature with each cell's exact factors taken over its visible part, so
// the value keeps its rigorous bound (the interpolant's exact field over
// the visible opening is in [lower, upper]). Nothing blocked: the
// unoccluded kernel, bit for bit; all blocked: 0.
//
// A point opening casts a hard shadow: one exact test of the segment from x
// to the point against the candidates' triangles.
//
// Conventions as backprojection's: occluders whose plane passes through x
// (the receiver's own surface, a wall meeting it at x) or through the
// opening's plane block nothing; so neither does a ceiling in which the
// opening is recessed. A point x in the opening's own plane sees it edge-on:
// its light (nonzero only for a receiver normal with a part in that plane)
// is refused as UnsupportedOcclusion when an occluder may block it.
#pragma once

#include "meshing/backprojection.h"
#include "meshing/occluders.h"
#include "sampling/luminaire.h"

namespace isolux {

struct OccludedLuminaireIrradiance {
  LuminaireIrradiance light;  // of the visible opening; its bound as the kernel's
  Visibility visibility = Visibility::kFull;
};

// E at x (unit normal n) from the luminaire, every occluder of `occluders`
// a possible blocker. Throws UnsupportedOcclusion (emitter index
// `luminaireIndex`) for the edge-on case above.
OccludedLuminaireIrradiance occludedLuminaireIrradiance(const LuminaireEmitter& luminaire,
                                                        const Vec3d& x, const Vec3d& n,
                                                        const OccluderSet& occluders,
                                                        const LuminaireSettings& settings,
                                                        int luminaireIndex = 0);

// The polygon whose visible part is computed (see above), in the world,
// counter-clockwise seen from the side of the opening that `x` is on.
std::vector<Vec3d> luminaireHull(const LuminaireEmitter& luminaire, const Vec3d& x);

}  // namespace isolux
