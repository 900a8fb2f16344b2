// Direct light with exact visibility at any receiver point: every emitter's
// irradiance, each through backprojection past the occluders in the shaft
// between the point and that emitter (meshing/backprojection.h).
#pragma once

#include <span>
#include <stdexcept>
#include <vector>

#include "core/vecmath.h"
#include "meshing/backprojection.h"
#include "meshing/occluders.h"
#include "meshing/separator.h"
#include "sampling/emitter.h"

namespace isolux {

// A disc emitter with an occluder in its shaft: backprojection works on
// polygons, so such a disc would need its circular boundary clipped
// exactly; refused rather than approximated. `emitter` is its index.
struct UnsupportedOcclusion : std::domain_error {
  UnsupportedOcclusion(int emitterIndex, const std::string& what)
      : std::domain_error(what), emitter(emitterIndex) {}
  int emitter;
};

class DirectLight {
 public:
  // emitterIds[i]: the occluder id of emitter i's own surface (an emitter
  // never blocks itself; it does block the others), or -1.
  DirectLight(std::vector<Emitter> emitters, std::vector<int> emitterIds, OccluderSet occluders);

  // E(x, n), W/m^2, summed over emitters. Throws UnsupportedOcclusion for a
  // disc emitter some occluder may shadow at x.
  double irradiance(const Vec3d& x, const Vec3d& n) const;
  // One emitter's share, and how much of it x sees.
  OccludedFactor factor(int emitter, const Vec3d& x, const Vec3d& n) const;

  // Many points, in parallel (TBB); normals.size() is points.size() or 1.
  std::vector<double> irradiance(std::span<const Vec3d> points,
                                 std::span<const Vec3d> normals) const;

  std::span<const Emitter> emitters() const { return emitters_; }
  const OccluderSet& occluders() const { return occluders_; }
  // The occluders that may block light between the emitter and any of the
  // points (the shaft of the emitter and the points' hull), without the
  // emitter itself and without `excludedIds` (the receiver's faces).
  std::vector<int> candidates(int emitter, std::span<const Vec3d> points,
                              std::span<const int> excludedIds = {}) const;
  // The emitter's radiance (its luminance), W/(m^2 sr).
  double radiance(int emitter) const;
  // True when one of `candidates` (occluders in the emitter's shaft to
  // `points`) covers the whole shaft (meshing/separator.h: a wall between
  // two rooms): no point of the points' hull sees any of the emitter.
  // Polygon emitters only (a disc: false).
  bool separated(int emitter, std::span<const Vec3d> points, std::span<const int> candidates) const;

 private:
  std::vector<Emitter> emitters_;
  std::vector<int> emitterIds_;
  OccluderSet occluders_;
  std::vector<Separator> separators_;  // per occluder
  double separatorEps_ = 0;            // m
};

// The points that bound an emitter: a polygon's vertices, a disc's
// circumscribed square.
std::vector<Vec3d> emitterHull(const Emitter& emitter);

}  // namespace isolux
