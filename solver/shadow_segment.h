// Shadow segments between two points on surfaces, shortened at both ends so
// that Embree's single precision (solver/ray_scene.h) does not find the end
// points' own surfaces in the way.
//
// A single relative gap is not enough near grazing angles: Embree works in
// single precision, so a surface through an end point is only known to
// within a few float ulps of the scene's size, and a segment leaving that
// surface at angle theta is that close to it over a length of
// (ulps / sin theta). Each end is therefore cut by the larger of a relative
// gap and the length over which the segment is within kPlaneTolerance x
// (scene size) of the end's plane. A blocker closer than that to an end
// point (about 1.5e-5 of the scene's size, measured off the plane) is
// missed; the light it would block is of measure nearly zero.
#pragma once

#include "core/vecmath.h"
#include "solver/ray_scene.h"

namespace isolux {

// How far off an end's plane (m) a segment must be before it is traced, in
// a scene whose largest absolute coordinate is `sceneScale` metres: 2^-16
// of it, 256 float ulps, well above Embree's single-precision error.
double shadowPlaneTolerance(double sceneScale);

// The segment from x to y (distinct points), cut at each end where it is
// within `tolerance` metres of that end's plane: cosX and cosY (> 0) are
// the cosines between the segment and the planes' normals at x and at y
// (the distance from x's plane grows as t |y - x| cosX). Each end is cut
// by at least 1e-9 and at most 0.25 of the segment (a segment that close
// to both planes carries light ~ cos^2, negligible). Trace the result with
// RayScene::occluded(..., endGap = 0).
ShadowRay cutShadowSegment(const Vec3d& x, const Vec3d& y, double cosX, double cosY,
                           double tolerance);

}  // namespace isolux
