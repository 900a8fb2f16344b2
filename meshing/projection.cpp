#include "meshing/projection.h"

#include <algorithm>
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
  // Convex solids seen from this point: per solid, -1 not looked at yet,
  // -2 projected face by face, or its slot in `outlines`.
  std::vector<int> solidState;
  std::vector<int> seenSolids;
  std::vector<std::vector<Vec2d>> outlines;
  std::vector<Vec2d> hull;
};

// The convex hull of `points` (sorted in place), counter-clockwise, without
// collinear points, by Andrew's monotone chain: a solid's outline has a few
// dozen points, where a general hull's set-up costs more than the scan.
void convexHullInto(std::vector<Vec2d>& points, std::vector<Vec2d>& hull) {
  hull.clear();
  if (points.size() < 3) return;
  std::sort(points.begin(), points.end(),
            [](const Vec2d& a, const Vec2d& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto turn = [](const Vec2d& o, const Vec2d& a, const Vec2d& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  hull.resize(2 * points.size());
  std::size_t k = 0;
  for (const Vec2d& p : points) {  // lower chain
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], p) <= 0)
      --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {  // upper chain
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first
}

// Whether a convex solid's projection from x is the union of its polygons'
// (so that one convex outline can stand for them): x outside the solid
// (in front of one of its planes) and in front of none of its holes (no
// ray from x enters through a hole, so every ray that meets the solid
// enters through a polygon facing x; a ray from a point in a hole's plane
// never crosses that plane, so a box standing on the floor keeps its
// outline for every floor point outside it), and the solid clear of the
// emitter's plane (a polygon lying there blocks nothing, its outline
// would). "In front" means by more than the edge-on tolerance of
// projectBlockers.
bool outlineStandsForSolid(const OccluderSet& occluders, const ConvexSolid& solid, const Vec3d& x,
                           const Frame& frame) {
  const double margin = 1e-10 * (solid.bounds.diagonal() + length(x - solid.bounds.lower));
  bool outside = false;
  for (int k : solid.occluders)
    outside = outside || occluders.plane(k).signedDistance(x) > margin;
  if (!outside) return false;
  for (const Plane& hole : solid.openings)
    if (hole.signedDistance(x) > margin) return false;
  const Bounds& b = solid.bounds;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3d c{corner & 1 ? b.upper.x : b.lower.x, corner & 2 ? b.upper.y : b.lower.y,
                  corner & 4 ? b.upper.z : b.lower.z};
    if (!(dot(frame.w, c - frame.origin) > margin)) return false;
  }
  return true;
}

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

  // Clips a polygon to the pyramid and projects what is left: into `out`
  // as a blocker of its own, or (outline >= 0) into that solid's points.
  auto add = [&](std::span<const Vec3d> polygon, int outline) {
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
      const Vec2d p{xl.x + t * (ql.x - xl.x), xl.y + t * (ql.y - xl.y)};
      if (outline >= 0) {
        scratch.outlines[static_cast<std::size_t>(outline)].push_back(p);
      } else {
        out.points.push_back(p);
      }
    }
    if (outline >= 0) return;
    if (out.points.size() - first >= 3) {
      out.offsets.push_back(out.points.size());
    } else {
      out.points.resize(first);
    }
  };
  std::vector<int>& solidState = scratch.solidState;
  solidState.resize(occluders.solids().size(), -1);
  std::size_t outlines = 0;
  for (int k : candidates) {
    const Bounds& ob = occluders.bounds(k);
    if (!ob.overlaps(box)) continue;
    const Plane& plane = occluders.plane(k);
    const double scale = ob.diagonal() + length(x - ob.lower);
    // A polygon of a convex solid whose outline stands for it: only those
    // facing x (or edge-on) are needed, and go to the outline.
    int outline = -1;
    if (const int s = occluders.solidOf(k); s >= 0) {
      int& state = solidState[static_cast<std::size_t>(s)];
      if (state == -1) {
        scratch.seenSolids.push_back(s);
        state = -2;
        if (outlineStandsForSolid(occluders, occluders.solids()[static_cast<std::size_t>(s)], x,
                                  frame)) {
          state = static_cast<int>(outlines++);
          if (scratch.outlines.size() < outlines) scratch.outlines.emplace_back();
          scratch.outlines[static_cast<std::size_t>(state)].clear();
        }
      }
      outline = state;
    }
    if (outline >= 0) {
      if (plane.signedDistance(x) < -1e-10 * scale) continue;  // facing away
      if (occluders.convex(k)) {
        add(occluders.occluders()[static_cast<std::size_t>(k)].vertices, outline);
      } else {
        const auto [first, last] = occluders.piecesOf(k);
        for (int p = first; p < last; ++p) {
          const OccluderPiece& piece = occluders.pieces()[static_cast<std::size_t>(p)];
          if (piece.bounds.overlaps(box)) add(piece.vertices, outline);
        }
      }
      continue;
    }
    // Edge-on from x (x lies in its plane): no solid angle, blocks nothing.
    if (std::abs(plane.signedDistance(x)) <= 1e-10 * scale) continue;
    // In the emitter's plane: at the emitter's depth, blocks nothing.
    if (std::abs(dot(plane.normal, frame.w)) >= 1 - 1e-14 &&
        std::abs(dot(frame.w, ob.lower - frame.origin)) <= 1e-10 * scale &&
        std::abs(dot(frame.w, ob.upper - frame.origin)) <= 1e-10 * scale)
      continue;
    if (occluders.convex(k)) {
      add(occluders.occluders()[static_cast<std::size_t>(k)].vertices, -1);
      continue;
    }
    const auto [first, last] = occluders.piecesOf(k);
    for (int p = first; p < last; ++p) {
      const OccluderPiece& piece = occluders.pieces()[static_cast<std::size_t>(p)];
      if (piece.bounds.overlaps(box)) add(piece.vertices, -1);
    }
  }
  // Each solid's outline: the convex hull of its projected points.
  for (std::size_t i = 0; i < outlines; ++i) {
    convexHullInto(scratch.outlines[i], scratch.hull);
    if (scratch.hull.size() < 3) continue;
    out.points.insert(out.points.end(), scratch.hull.begin(), scratch.hull.end());
    out.offsets.push_back(out.points.size());
  }
  for (int s : scratch.seenSolids)
    solidState[static_cast<std::size_t>(s)] = -1;
  scratch.seenSolids.clear();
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
