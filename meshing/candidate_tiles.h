// Candidate occluders per tile of a receiver, for the exact values of its
// shadow field (meshing/shadow_field.h): a point's own shaft to the emitter
// lies inside the shaft of the tile holding it, so the receiver-wide
// candidates culled once by the tile's shaft serve every point of the tile,
// and each point then culls only that short list (in a room full of desks
// the receiver's shaft holds a hundred polygons, a tile's a handful).
#pragma once

#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "core/vecmath.h"
#include "meshing/discontinuities.h"
#include "meshing/occluders.h"

namespace isolux {

class CandidateTiles {
 public:
  CandidateTiles() = default;
  // The receiver's bounding rectangle (its frame) cut into square tiles,
  // `tilesAcross` along its longer side. `emitter`: the points whose hull
  // with a tile makes its shaft (an emitter polygon's vertices); `among`:
  // the candidates for the whole receiver (indices into
  // occluders.occluders()), whose order every tile keeps. `occluders` must
  // outlive this object.
  CandidateTiles(const ReceiverPlane& receiver, std::span<const Vec3d> emitter,
                 const OccluderSet& occluders, std::span<const int> among, int tilesAcross = 32);

  // Those of `among` that may meet the shaft of the tile holding q
  // (receiver frame; points off the rectangle take the nearest tile, so q
  // must lie on the receiver, up to rounding): every occluder that may
  // block light from the emitter to q is among them. Each tile's list is
  // built on first use; safe to call from several threads at once.
  std::span<const int> near(const Vec2d& q) const;

  // The number of tiles (u, v).
  int tilesU() const { return tilesU_; }
  int tilesV() const { return tilesV_; }

 private:
  std::vector<int> build(int tile) const;

  const OccluderSet* occluders_ = nullptr;
  ReceiverPlane receiver_;
  std::vector<Vec3d> emitter_;
  std::vector<int> among_;
  double u0_ = 0, v0_ = 0, side_ = 1;
  int tilesU_ = 0, tilesV_ = 0;
  // Per tile: built once (std::call_once), then read only.
  std::unique_ptr<std::once_flag[]> once_;
  mutable std::vector<std::vector<int>> lists_;
};

}  // namespace isolux
