#include "meshing/segment_grid.h"

#include <algorithm>
#include <cmath>

namespace isolux {

SegmentGrid::SegmentGrid(std::vector<Segment> segments, double reach, int cellsAcross)
    : segments_(std::move(segments)) {
  if (segments_.empty()) return;
  double x1 = -1e300, y1 = -1e300;
  x0_ = y0_ = 1e300;
  for (const auto& [a, b] : segments_) {
    x0_ = std::min({x0_, a.x, b.x});
    y0_ = std::min({y0_, a.y, b.y});
    x1 = std::max({x1, a.x, b.x});
    y1 = std::max({y1, a.y, b.y});
  }
  x0_ -= reach;
  y0_ -= reach;
  x1 += reach;
  y1 += reach;
  const int across = std::max(cellsAcross, 1);
  const double longer = std::max(x1 - x0_, y1 - y0_);
  side_ = longer > 0 ? longer / across : 1;
  auto count = [&](double extent) {
    return std::clamp(static_cast<int>(std::ceil(extent / side_)), 1, across);
  };
  cellsX_ = count(x1 - x0_);
  cellsY_ = count(y1 - y0_);
  cells_.resize(static_cast<std::size_t>(cellsX_) * static_cast<std::size_t>(cellsY_));
  auto cell = [&](double t, int cells) {
    return std::clamp(static_cast<int>(std::floor(t / side_)), 0, cells - 1);
  };
  // Each segment into every cell its grown box meets, in index order, so
  // that every cell's list is ascending.
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const auto& [a, b] = segments_[k];
    const int i0 = cell(std::min(a.x, b.x) - reach - x0_, cellsX_);
    const int i1 = cell(std::max(a.x, b.x) + reach - x0_, cellsX_);
    const int j0 = cell(std::min(a.y, b.y) - reach - y0_, cellsY_);
    const int j1 = cell(std::max(a.y, b.y) + reach - y0_, cellsY_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        cells_[static_cast<std::size_t>(i + cellsX_ * j)].push_back(static_cast<int>(k));
  }
}

std::span<const int> SegmentGrid::near(const Vec2d& p) const {
  if (segments_.empty()) return {};
  const double fx = std::floor((p.x - x0_) / side_), fy = std::floor((p.y - y0_) / side_);
  // Off the grid (or NaN): no grown box holds p.
  if (!(fx >= 0 && fx < cellsX_ && fy >= 0 && fy < cellsY_)) return {};
  return cells_[static_cast<std::size_t>(static_cast<int>(fx) + cellsX_ * static_cast<int>(fy))];
}

}  // namespace isolux
