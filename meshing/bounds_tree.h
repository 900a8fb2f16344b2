// A bounding-volume hierarchy over axis-aligned boxes (median splits along
// the longest axis), to find the boxes that overlap a query box without
// testing them all: the occluders near a shaft (meshing/occluders.h), in a
// scene of thousands of polygons asked about once per emitter and receiver
// pair and once per shot of the interreflection.
#pragma once

#include <span>
#include <vector>

#include "meshing/shaft.h"

namespace isolux {

class BoundsTree {
 public:
  BoundsTree() = default;
  explicit BoundsTree(std::span<const Bounds> boxes);

  // Appends to `out` the index of every box that overlaps `query` (closed
  // boxes, as Bounds::overlaps), in no particular order.
  void overlapping(const Bounds& query, std::vector<int>& out) const;

 private:
  struct Node {
    Bounds box;
    int first = 0, count = 0;  // a leaf: order_[first, first + count)
    int left = -1, right = -1;
  };
  int build(int first, int count, std::span<const Bounds> boxes);

  std::vector<Bounds> boxes_;
  std::vector<Node> nodes_;
  std::vector<int> order_;
};

}  // namespace isolux
