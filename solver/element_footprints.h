// Where reflected light on a surface jumps: the footprints of occluders that
// stand on it or lie flat just in front of it, so that the radiosity
// elements (solver/radiosity_elements.h) can follow them.
//
// Why: the elements receive at their centroids and the indirect field
// (solver/indirect_field.h) averages them at shared vertices, so a shadow
// much sharper than an element is lost. Two such shadows are common and
// sharp whatever the light: under a box standing on a floor (nothing reaches
// the floor inside its foot; a D0 discontinuity of the reflected light) and
// on a ceiling above a luminaire panel hung a few centimetres below it (the
// panel hides all but the grazing directions: the office's ceiling was lit
// at 150 lx above its panels where the path tracer finds 7 lx). Meshing the
// footprint as a region of its own, with its own vertices, keeps light
// outside it from leaking in and darkness inside from leaking out.
//
// A footprint on surface s comes from other surfaces in front of s (no
// vertex behind s's plane by more than the tolerance):
//  - contact: the edges of other surfaces that lie in s's plane (both ends
//    within the tolerance), chained end to end into closed loops (a box's
//    four sides give the loop of its foot; a single upright quad gives an
//    open chain and no footprint);
//  - near and parallel: a surface parallel to s whose vertices all lie in
//    front of s at a distance at most min(maxEdge / 2, sqrt(area) / 4):
//    its outer loop projected onto s (a panel 5 cm under a ceiling, 0.6 m
//    wide, at 1 m elements).
// A loop is kept only where meshing it is simple and safe: a simple polygon
// strictly inside s's outer loop, clear of s's holes and of the footprints
// kept before it (nothing touching within the tolerance), and not narrow
// for the elements: twice its area over its perimeter (the width of a
// strip, half the side of a square) at least maxEdge / 8. A desk's leg at
// 1 m elements is not worth it: its elements could not follow it, and the
// region around it would be cut into slivers whose centroids lie next to
// the leg (measured in the office: more flux received than shot).
// Others (a partition against a wall, overlapping feet) are dropped: the
// elements are then as before there. A narrow foot with a lid is kept as
// dark (below).
#pragma once

#include <span>
#include <vector>

#include "core/vecmath.h"
#include "solver/radiosity_elements.h"

namespace isolux {

// A surface's footprints: loops in its plane, counter-clockwise seen from
// its front, m.
struct SurfaceFootprints {
  std::vector<std::vector<Vec3d>> meshed;  // meshed as regions of their own
  // Feet too narrow to mesh but closed above (a lid parallel to the surface
  // where the foot's sides end, covering it: a partition's top, a desk's
  // top over its legs): no light reaches inside them (the indirect field
  // is 0 there, solver/indirect_field.h).
  std::vector<std::vector<Vec3d>> dark;
};

// For each surface (same order), its footprints. `maxEdge` is the element
// size (m, > 0). The tolerance is 1e-9 of the largest surface's diameter.
std::vector<SurfaceFootprints> elementFootprints(std::span<const RadiositySurface> surfaces,
                                                 double maxEdge);

}  // namespace isolux
