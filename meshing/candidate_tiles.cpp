#include "meshing/candidate_tiles.h"

#include <algorithm>
#include <cmath>

#include "meshing/shaft.h"

namespace isolux {

CandidateTiles::CandidateTiles(const ReceiverPlane& receiver, std::span<const Vec3d> emitter,
                               const OccluderSet& occluders, std::span<const int> among,
                               int tilesAcross)
    : occluders_(&occluders),
      receiver_(receiver),
      emitter_(emitter.begin(), emitter.end()),
      among_(among.begin(), among.end()) {
  double u1 = -1e300, v1 = -1e300;
  u0_ = v0_ = 1e300;
  for (const Vec2d& p : receiver.outer) {
    u0_ = std::min(u0_, p.x);
    v0_ = std::min(v0_, p.y);
    u1 = std::max(u1, p.x);
    v1 = std::max(v1, p.y);
  }
  const double longer = std::max(u1 - u0_, v1 - v0_);
  side_ = longer > 0 ? longer / std::max(tilesAcross, 1) : 1;
  auto count = [&](double extent) {
    return std::clamp(static_cast<int>(std::ceil(extent / side_)), 1, std::max(tilesAcross, 1));
  };
  tilesU_ = count(u1 - u0_);
  tilesV_ = count(v1 - v0_);
  const std::size_t tiles = static_cast<std::size_t>(tilesU_) * static_cast<std::size_t>(tilesV_);
  once_ = std::make_unique<std::once_flag[]>(tiles);
  lists_.resize(tiles);
}

std::vector<int> CandidateTiles::build(int tile) const {
  const int i = tile % tilesU_, j = tile / tilesU_;
  // The tile grown by 1e-9 of its side, so that a point on its border (or
  // a rounding off it) is inside.
  const double grow = 1e-9 * side_;
  const double a0 = u0_ + i * side_ - grow, a1 = u0_ + (i + 1) * side_ + grow;
  const double b0 = v0_ + j * side_ - grow, b1 = v0_ + (j + 1) * side_ + grow;
  const Vec3d corners[] = {receiver_.toWorld({a0, b0}), receiver_.toWorld({a1, b0}),
                           receiver_.toWorld({a1, b1}), receiver_.toWorld({a0, b1})};
  const Shaft shaft(emitter_, corners);
  // Enlarged, not shrunk as OccluderSet::candidatesAmong does: a point's
  // shrunk shaft lies inside, so no occluder a point may keep is lost.
  const double margin = 1e-9 * shaft.bounds().diagonal();
  std::vector<int> out;
  for (int k : among_) {
    const std::size_t o = static_cast<std::size_t>(k);
    if (shaft.mayIntersect(occluders_->occluders()[o].vertices, occluders_->bounds(k), margin))
      out.push_back(k);
  }
  return out;
}

std::span<const int> CandidateTiles::near(const Vec2d& q) const {
  if (tilesU_ == 0) return {};
  auto index = [&](double t, int count) {
    const double f = std::floor(t / side_);
    return !(f >= 0) ? 0 : f >= count ? count - 1 : static_cast<int>(f);
  };
  const int tile = index(q.x - u0_, tilesU_) + tilesU_ * index(q.y - v0_, tilesV_);
  const std::size_t t = static_cast<std::size_t>(tile);
  std::call_once(once_[t], [&] { lists_[t] = build(tile); });
  return lists_[t];
}

}  // namespace isolux
