// Shadows of luminaires (solver/luminaire_light.h).
#include "solver/luminaire_light.h"

#include <algorithm>
#include <cmath>

#include "core/triangulate.h"
#include "meshing/shaft.h"
#include "solver/direct_light.h"

namespace isolux {

namespace {

// True if the segment from x to p crosses an occluder's triangle strictly
// between its ends (an occluder whose plane holds either end blocks
// nothing, as in backprojection).
bool segmentBlocked(const Vec3d& x, const Vec3d& p, const OccluderSet& occluders,
                    std::span<const int> candidates) {
  const double scale = std::max({maxAbsComponent(x), maxAbsComponent(p), length(p - x)});
  const double eps = 1e-12 * scale;
  for (int k : candidates) {
    const Plane& plane = occluders.plane(k);
    const double dx = plane.signedDistance(x), dp = plane.signedDistance(p);
    if (std::abs(dx) <= eps || std::abs(dp) <= eps || (dx > 0) == (dp > 0)) continue;
    const Vec3d q = x + (dx / (dx - dp)) * (p - x);
    const auto [first, last] = occluders.piecesOf(k);
    for (int i = first; i < last; ++i) {
      const std::array<Vec3d, 3>& t = occluders.pieces()[static_cast<std::size_t>(i)].vertices;
      const double s0 = dot(cross(t[1] - t[0], q - t[0]), plane.normal);
      const double s1 = dot(cross(t[2] - t[1], q - t[1]), plane.normal);
      const double s2 = dot(cross(t[0] - t[2], q - t[2]), plane.normal);
      if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<Vec3d> luminaireHull(const LuminaireEmitter& luminaire, const Vec3d& x) {
  const LuminousOpening& o = luminaire.opening;
  double a = 0.5 * o.length, b = 0.5 * o.width;
  if (o.shape == LuminousOpening::Shape::kDisc) a = b = std::sqrt(2.0) * 0.5 * o.length;
  // Counter-clockwise about +w (seen from above), reversed for x below.
  std::vector<Vec3d> out;
  for (const auto& [u, v] : {std::pair{-a, -b}, {a, -b}, {a, b}, {-a, b}})
    out.push_back(luminaire.frame.toWorld({u, v, 0}));
  if (luminaire.frame.toLocal(x).z < 0) std::reverse(out.begin(), out.end());
  return out;
}

OccludedLuminaireIrradiance occludedLuminaireIrradiance(const LuminaireEmitter& luminaire,
                                                        const Vec3d& x, const Vec3d& n,
                                                        const OccluderSet& occluders,
                                                        const LuminaireSettings& settings,
                                                        int luminaireIndex) {
  OccludedLuminaireIrradiance out;
  const Frame& frame = luminaire.frame;
  const Vec3d xs[] = {x};
  if (luminaire.opening.shape == LuminousOpening::Shape::kPoint) {
    const Vec3d centre[] = {frame.origin};
    const std::vector<int> near = occluders.candidates(Shaft(centre, xs));
    if (segmentBlocked(x, frame.origin, occluders, near)) {
      out.visibility = Visibility::kNone;
      out.light.pointModel = true;
      return out;
    }
    out.light = luminaireIrradiance(luminaire, x, n, settings);
    return out;
  }
  const std::vector<Vec3d> hull = luminaireHull(luminaire, x);
  const std::vector<int> near = occluders.candidates(Shaft(hull, xs));
  if (near.empty()) {
    out.light = luminaireIrradiance(luminaire, x, n, settings);
    return out;
  }
  if (frame.toLocal(x).z == 0) {
    out.light = luminaireIrradiance(luminaire, x, n, settings);
    if (out.light.upper <= 0) return out;
    throw UnsupportedOcclusion(luminaireIndex,
                               "lights a point in its opening's own plane that another surface "
                               "may shadow: that edge-on light is not computed with occlusion");
  }
  const VisibleRegion region =
      visibleRegion(PolygonEmitter::fromVertices(hull, 1), x, n, occluders, near);
  out.visibility = region.visibility;
  if (region.visibility == Visibility::kFull) {
    out.light = luminaireIrradiance(luminaire, x, n, settings);
    return out;
  }
  if (region.visibility == Visibility::kNone) return out;
  // The visible region's triangles in the luminaire's frame.
  std::vector<std::vector<Vec3d>> pieces;
  for (const VisibleRegion::Part& part : region.parts) {
    std::vector<Vec3d> all = part.outer;
    for (const std::vector<Vec3d>& hole : part.holes)
      all.insert(all.end(), hole.begin(), hole.end());
    for (const Triangle& t : triangulatePolygon(part.outer, part.holes)) {
      std::vector<Vec3d> piece;
      for (int i : t)
        piece.push_back(frame.toLocal(all[static_cast<std::size_t>(i)]));
      pieces.push_back(std::move(piece));
    }
  }
  out.light = visibleLuminaireIrradiance(luminaire, x, n, pieces, settings);
  return out;
}

}  // namespace isolux
