#include "meshing/projection.h"

#include <cmath>

#include "core/clip.h"
#include "core/polygon.h"

namespace isolux {

Frame emitterFrame(const PolygonEmitter& emitter) {
  return Frame::fromNormal(polygonCentroid(emitter.vertices), emitter.normal);
}

std::vector<std::vector<Vec2d>> projectBlockers(const Frame& frame, std::span<const Vec3d> hull,
                                                const Vec3d& x, const OccluderSet& occluders,
                                                std::span<const int> candidates) {
  const Vec3d xl = frame.toLocal(x);
  const double h = xl.z;  // x's height in front of the emitter's plane
  // The pyramid: the emitter's plane and one plane through x and each hull
  // edge, oriented towards the hull's inside.
  std::vector<Plane> pyramid;
  pyramid.push_back(Plane::throughPoint(frame.w, frame.origin));
  Vec3d centre{0, 0, 0};
  for (const Vec3d& v : hull)
    centre += v;
  centre = centre / static_cast<double>(hull.size());
  std::vector<Vec3d> grown;
  for (const Vec3d& v : hull)
    grown.push_back(centre + 1.01 * (v - centre));
  for (std::size_t i = 0; i < grown.size(); ++i) {
    const Vec3d& a = grown[i];
    const Vec3d& b = grown[(i + 1) % grown.size()];
    Vec3d normal = cross(a - x, b - x);
    const double size = length(normal);
    if (!(size > 0)) continue;
    normal = normal / size;
    if (dot(normal, centre - x) < 0) normal = -normal;
    pyramid.push_back(Plane::throughPoint(normal, x));
  }
  Bounds box = Bounds::of(grown);
  box.extend(x);

  std::vector<std::vector<Vec2d>> out;
  auto add = [&](std::vector<Vec3d> part) {
    for (const Plane& side : pyramid) {
      part = clipConvexPolygon(part, side);
      if (part.size() < 3) return;
    }
    std::vector<Vec2d> flat;
    flat.reserve(part.size());
    for (const Vec3d& q : part) {
      const Vec3d ql = frame.toLocal(q);
      const double depth = h - ql.z;  // > 0 inside the pyramid, but at x itself
      if (!(depth > 0)) continue;
      const double t = h / depth;
      flat.push_back({xl.x + t * (ql.x - xl.x), xl.y + t * (ql.y - xl.y)});
    }
    if (flat.size() >= 3) out.push_back(std::move(flat));
  };
  for (int k : candidates) {
    const Bounds& ob = occluders.bounds(k);
    if (!ob.overlaps(box)) continue;
    const Plane& plane = occluders.plane(k);
    const double scale = ob.diagonal() + length(x - ob.lower);
    // Edge-on from x (x lies in its plane): no solid angle, blocks nothing.
    if (std::abs(plane.signedDistance(x)) <= 1e-10 * scale) continue;
    // In the emitter's plane: at the emitter's depth, blocks nothing.
    if (std::abs(dot(plane.normal, frame.w)) >= 1 - 1e-14 &&
        std::abs(dot(frame.w, ob.lower - frame.origin)) <= 1e-10 * scale &&
        std::abs(dot(frame.w, ob.upper - frame.origin)) <= 1e-10 * scale)
      continue;
    if (occluders.convex(k)) {
      add(occluders.occluders()[static_cast<std::size_t>(k)].vertices);
      continue;
    }
    const auto [first, last] = occluders.piecesOf(k);
    for (int p = first; p < last; ++p) {
      const OccluderPiece& piece = occluders.pieces()[static_cast<std::size_t>(p)];
      if (piece.bounds.overlaps(box)) add({piece.vertices.begin(), piece.vertices.end()});
    }
  }
  return out;
}

}  // namespace isolux
