#include "meshing/bounds_tree.h"

#include <algorithm>
#include <numeric>

namespace isolux {

namespace {

constexpr int kLeafSize = 4;

double centre(const Bounds& b, int axis) {
  return axis == 0   ? b.lower.x + b.upper.x
         : axis == 1 ? b.lower.y + b.upper.y
                     : b.lower.z + b.upper.z;
}

}  // namespace

BoundsTree::BoundsTree(std::span<const Bounds> boxes)
    : boxes_(boxes.begin(), boxes.end()), order_(boxes.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  if (!boxes.empty()) build(0, static_cast<int>(boxes.size()), boxes);
}

int BoundsTree::build(int first, int count, std::span<const Bounds> boxes) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Bounds box, centres;
  for (int k = first; k < first + count; ++k) {
    const Bounds& b = boxes[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
    box.extend(b.lower);
    box.extend(b.upper);
    centres.extend(0.5 * (b.lower + b.upper));
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  const Vec3d extent = centres.upper - centres.lower;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count, [&](int a, int b) {
                     return centre(boxes[static_cast<std::size_t>(a)], axis) <
                            centre(boxes[static_cast<std::size_t>(b)], axis);
                   });
  const int left = build(first, half, boxes);
  const int right = build(first + half, count - half, boxes);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

void BoundsTree::overlapping(const Bounds& query, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (!node.box.overlaps(query)) continue;
    if (node.left < 0) {
      for (int k = node.first; k < node.first + node.count; ++k) {
        const int i = order_[static_cast<std::size_t>(k)];
        if (boxes_[static_cast<std::size_t>(i)].overlaps(query)) out.push_back(i);
      }
      continue;
    }
    stack[top++] = node.left;
    stack[top++] = node.right;
  }
}

}  // namespace isolux
