// Segments of a plane bucketed in a uniform grid, to ask which of them pass
// near a point when "near" is far below the grid's cells: the shadow
// field's D0 lines (occluders standing on the receiver), asked about at
// every evaluation point (meshing/shadow_field.cpp), where a scan of all
// of them per point made the serial part of each refinement round grow
// with the number of boxes on the floor.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "core/geometry.h"

namespace isolux {

class SegmentGrid {
 public:
  using Segment = std::pair<Vec2d, Vec2d>;

  SegmentGrid() = default;
  // `reach` (m, >= 0): the distance within which near() must find a
  // segment; about `cellsAcross` cells along the longer side of the
  // segments' box.
  SegmentGrid(std::vector<Segment> segments, double reach, int cellsAcross = 64);

  // Indices into segments(), ascending: the segments listed in the cell
  // holding p, among them every segment whose box grown by `reach` holds p,
  // so every segment within `reach` of p (and some farther ones).
  std::span<const int> near(const Vec2d& p) const;

  std::span<const Segment> segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }

 private:
  std::vector<Segment> segments_;
  double x0_ = 0, y0_ = 0, side_ = 1;
  int cellsX_ = 0, cellsY_ = 0;
  std::vector<std::vector<int>> cells_;
};

}  // namespace isolux
