#include "meshing/projection.h"

#include <cmath>

#include "core/polygon.h"

namespace isolux {

Frame emitterFrame(const PolygonEmitter& emitter) {
  return Frame::fromNormal(polygonCentroid(emitter.vertices), emitter.normal);
}

void clipConvexPolygonInto(std::span<const Vec3d> vertices, const Plane& plane,
                           std::vector<double>& distances, std::vector<Vec3d>& out) {
  out.clear();
  const std::size_t n = vertices.size();
  if (n < 3) return;
  distances.resize(n);
  bool allInside = true;
  for (std::size_t i = 0; i < n; ++i) {
    distances[i] = plane.signedDistance(vertices[i]);
    allInside = allInside && distances[i] >= 0;
  }
  if (allInside) {
    out.assign(vertices.begin(), vertices.end());
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = i + 1 == n ? 0 : i + 1;
    const double di = distances[i], dj = distances[j];
    const bool inI = di >= 0, inJ = dj >= 0;
    if (inI) out.push_back(vertices[i]);
    // A crossing strictly between the two, from the inside endpoint (as
    // core/clip.cpp, so that both give the same doubles).
    if (inI != inJ && di != 0 && dj != 0) {
      const Vec3d& a = inI ? vertices[i] : vertices[j];
      const Vec3d& b = inI ? vertices[j] : vertices[i];
      const double da = inI ? di : dj, db = inI ? dj : di;
      out.push_back(a + (da / (da - db)) * (b - a));
    }
  }
  if (out.size() < 3) out.clear();
}

namespace {

// Per-thread buffers of projectBlockers: the pyramid and the clipping's
// ping-pong polygons keep their capacity from call to call.
struct ProjectionScratch {
  std::vector<Plane> pyramid;
  std::vector<Vec3d> grown, part, clipped;
  std::vector<double> distances;
};

}  // namespace

void projectBlockers(const Frame& frame, std::span<const Vec3d> hull, const Vec3d& x,
                     const OccluderSet& occluders, std::span<const int> candidates,
                     FlatPolygons& out) {
  thread_local ProjectionScratch scratch;
  const Vec3d xl = frame.toLocal(x);
  const double h = xl.z;  // x's height in front of the emitter's plane
  // The pyramid: the emitter's plane and one plane through x and each hull
  // edge, oriented towards the hull's inside.
  std::vector<Plane>& pyramid = scratch.pyramid;
  pyramid.clear();
  pyramid.push_back(Plane::throughPoint(frame.w, frame.origin));
  Vec3d centre{0, 0, 0};
  for (const Vec3d& v : hull)
    centre += v;
  centre = centre / static_cast<double>(hull.size());
  std::vector<Vec3d>& grown = scratch.grown;
  grown.clear();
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

  auto add = [&](std::span<const Vec3d> polygon) {
    // The polygon itself until a plane cuts it (most sides of the pyramid
    // leave a candidate whole: no copy then), clipped copies after.
    std::span<const Vec3d> part = polygon;
    bool copied = false;
    for (const Plane& side : pyramid) {
      bool inside = true, outside = true;
      for (const Vec3d& q : part) {
        const double d = side.signedDistance(q);
        inside = inside && d >= 0;
        outside = outside && d < 0;
      }
      if (inside) continue;  // clipping would give the same polygon
      if (outside) return;   // nothing left
      std::vector<Vec3d>& into =
          copied && part.data() == scratch.part.data() ? scratch.clipped : scratch.part;
      clipConvexPolygonInto(part, side, scratch.distances, into);
      part = into;
      copied = true;
      if (part.size() < 3) return;
    }
    const std::size_t first = out.points.size();
    for (const Vec3d& q : part) {
      const Vec3d ql = frame.toLocal(q);
      const double depth = h - ql.z;  // > 0 inside the pyramid, but at x itself
      if (!(depth > 0)) continue;
      const double t = h / depth;
      out.points.push_back({xl.x + t * (ql.x - xl.x), xl.y + t * (ql.y - xl.y)});
    }
    if (out.points.size() - first >= 3) {
      out.offsets.push_back(out.points.size());
    } else {
      out.points.resize(first);
    }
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
      if (piece.bounds.overlaps(box)) add(piece.vertices);
    }
  }
}

std::vector<std::vector<Vec2d>> projectBlockers(const Frame& frame, std::span<const Vec3d> hull,
                                                const Vec3d& x, const OccluderSet& occluders,
                                                std::span<const int> candidates) {
  FlatPolygons flat;
  projectBlockers(frame, hull, x, occluders, candidates, flat);
  std::vector<std::vector<Vec2d>> out;
  for (std::size_t k = 0; k < flat.size(); ++k)
    out.emplace_back(flat[k].begin(), flat[k].end());
  return out;
}

}  // namespace isolux
