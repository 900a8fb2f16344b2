// Separators: a planar polygon that keeps two others apart, so that no
// segment between them is free (used by the zone search, solver/zones.h,
// and by the shots of the radiosity solution, solver/shot_occluders.h, to
// rule out whole pairs of surfaces without tracing a ray).
//
// A polygon S separates A from B when S's plane has A on one closed side
// and B on the other (each strictly on its side somewhere) and S covers the
// whole cross-section in that plane of the shaft between them, the convex
// hull of A and B: every segment from A to B then crosses S. The
// cross-section is the convex hull of the points where the segments
// between A's and B's vertices cross the plane (A's and B's holes ignored:
// a larger shaft); S covers it when S's outer loop is convex and contains
// it and no hole of S (each taken as its convex hull) overlaps it. The test
// is conservative: a wall with a door, or two walls that together cover the
// shaft, do not separate.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "core/geometry.h"
#include "core/vecmath.h"
#include "meshing/shaft.h"

namespace isolux {

// The rounding the separators of a scene allow (Separator::separates'
// eps): 1e-9 of the diagonal of its bounding box, as solver/enclosure.h's,
// so that polygons sharing an edge lie on each other's planes.
inline double separatorTolerance(const Bounds& scene) {
  return 1e-9 * std::max(scene.diagonal(), 1e-300);
}

class Separator {
 public:
  Separator() = default;
  // `outer` a valid planar polygon, `holes` inside it. A non-convex outer
  // loop gives a separator that never separates.
  explicit Separator(std::span<const Vec3d> outer, std::span<const std::vector<Vec3d>> holes = {});

  // The polygon's plane (unit normal from its Newell normal, through its
  // centroid).
  const Plane& plane() const { return plane_; }
  // Whether it separates `a` from `b` (the vertices of two polygons, in
  // either order), with `eps` (m) the rounding allowed: a vertex within
  // eps of the plane is on it, the cross-section may leave the outer loop
  // by eps and touch a hole by eps.
  bool separates(std::span<const Vec3d> a, std::span<const Vec3d> b, double eps) const;

 private:
  // An edge of the convex outer loop as the line nx x + ny y + c = 0 of
  // its frame, the inside where the left side is positive (unit normal:
  // the value is a distance, m).
  struct EdgeLine {
    double nx = 0, ny = 0, c = 0;
  };
  Plane plane_;
  Frame frame_;
  std::vector<EdgeLine> edges_;              // empty: never separates (not convex)
  std::vector<std::vector<Vec2d>> holes2d_;  // each hole's convex hull
};

}  // namespace isolux
