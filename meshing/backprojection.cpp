#include "meshing/backprojection.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>

#include "core/clip.h"
#include "core/polygon.h"
#include "core/triangulate.h"
#include "meshing/projection.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

// A polygon of CGAL points from 2D coordinates, counter-clockwise, with
// repeated points removed; none if it has no area (exactly).
bool toPolygon(const std::vector<Vec2d>& points, Polygon& out) {
  out.clear();
  for (const Vec2d& p : points) {
    const Point q(p.x, p.y);
    if (out.size() > 0 && (q == *(out.vertices_end() - 1) || q == *out.vertices_begin())) continue;
    out.push_back(q);
  }
  if (out.size() < 3) return false;
  // A convex polygon's projection is convex; rounding may leave a vertex a
  // hair inside the hull, so the hull is taken (exactly) when the polygon
  // is not simple.
  if (!out.is_simple()) {
    std::vector<Point> hull;
    CGAL::convex_hull_2(out.vertices_begin(), out.vertices_end(), std::back_inserter(hull));
    out = Polygon(hull.begin(), hull.end());
    if (out.size() < 3) return false;
  }
  const CGAL::Orientation o = out.orientation();
  if (o == CGAL::COLLINEAR) return false;
  if (o == CGAL::CLOCKWISE) out.reverse_orientation();
  return true;
}

// The emitter's part above x's horizon, in the emitter's frame, as a set of
// polygons, and the hull of its vertices in 3D (for the shaft from x).
struct Base {
  PolygonSet set;
  std::vector<Vec3d> hull;  // convex, counter-clockwise seen from the emitter's front
  double area = 0;
};

// Andrew's monotone chain on 2D points: counter-clockwise hull.
std::vector<Vec2d> convexHull(std::vector<Vec2d> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2d& a, const Vec2d& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  auto turn = [](const Vec2d& o, const Vec2d& a, const Vec2d& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Vec2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

bool makeBase(const PolygonEmitter& emitter, const Frame& frame, const Vec3d& x, const Vec3d& n,
              Base& base) {
  const Plane horizon = Plane::throughPoint(n, x);
  std::vector<Vec2d> all;
  std::vector<Polygon> polygons;
  auto addPiece = [&](const std::vector<Vec3d>& piece) {
    const std::vector<Vec3d> clipped = clipConvexPolygon(piece, horizon);
    if (clipped.size() < 3) return;
    std::vector<Vec2d> flat;
    for (const Vec3d& p : clipped)
      flat.push_back(local2(frame, p));
    Polygon polygon;
    if (!toPolygon(flat, polygon)) return;
    all.insert(all.end(), flat.begin(), flat.end());
    polygons.push_back(std::move(polygon));
  };
  if (isConvex(emitter.vertices)) {
    addPiece(emitter.vertices);
  } else {
    for (const std::array<int, 3>& t : triangulatePolygon(emitter.vertices))
      addPiece({emitter.vertices[static_cast<std::size_t>(t[0])],
                emitter.vertices[static_cast<std::size_t>(t[1])],
                emitter.vertices[static_cast<std::size_t>(t[2])]});
  }
  if (polygons.empty()) return false;
  base.set.join(polygons.begin(), polygons.end());
  for (const Vec2d& p : convexHull(all))
    base.hull.push_back(frame.toWorld({p.x, p.y, 0}));
  return base.hull.size() >= 3;
}

// The blockers (meshing/projection.h) as exact polygons.
std::vector<Polygon> projectedBlockers(const Frame& frame, const Base& base, const Vec3d& x,
                                       const OccluderSet& occluders,
                                       std::span<const int> candidates) {
  std::vector<Polygon> out;
  for (const std::vector<Vec2d>& flat :
       projectBlockers(frame, base.hull, x, occluders, candidates)) {
    Polygon polygon;
    if (toPolygon(flat, polygon)) out.push_back(std::move(polygon));
  }
  return out;
}

std::vector<Vec3d> toWorld(const Frame& frame, const Polygon& polygon, bool reverse) {
  std::vector<Vec3d> out;
  out.reserve(polygon.size());
  for (auto it = polygon.vertices_begin(); it != polygon.vertices_end(); ++it)
    out.push_back(frame.toWorld({CGAL::to_double(it->x()), CGAL::to_double(it->y()), 0}));
  if (reverse) std::reverse(out.begin(), out.end());
  return out;
}

// G of a polygon set on the emitter's plane: outer loops minus holes.
double setFactor(const PolygonSet& set, const Frame& frame, const Vec3d& x, const Vec3d& n) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  double g = 0;
  for (const PolygonWithHoles& part : parts) {
    g += polygonFactor(toWorld(frame, part.outer_boundary(), false), frame.w, x, n);
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole)
      g -= polygonFactor(toWorld(frame, *hole, true), frame.w, x, n);
  }
  return g;
}

double setArea(const PolygonSet& set) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  Kernel::FT area = 0;
  for (const PolygonWithHoles& part : parts) {
    area += part.outer_boundary().area();
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole)
      area += hole->area();  // holes are clockwise: negative area
  }
  return CGAL::to_double(area);
}

struct Analysis {
  Visibility visibility = Visibility::kFull;
  PolygonSet visible, blocked;
  double visibleArea = 0, baseArea = 0;
};

Analysis analyse(const PolygonEmitter& emitter, const Frame& frame, const Vec3d& x, const Vec3d& n,
                 const OccluderSet& occluders, std::span<const int> candidates, bool wantBlocked) {
  Analysis a;
  if (!(frame.toLocal(x).z > 0)) return a;  // behind the emitter: the kernel gives 0
  Base base;
  if (!makeBase(emitter, frame, x, n, base)) return a;  // below the horizon
  std::vector<Polygon> blockers = projectedBlockers(frame, base, x, occluders, candidates);
  if (blockers.empty()) return a;
  PolygonSet united;
  united.join(blockers.begin(), blockers.end());
  a.visible = base.set;
  a.visible.difference(united);
  if (a.visible.is_empty()) {
    a.visibility = Visibility::kNone;
    return a;
  }
  a.baseArea = setArea(base.set);
  a.visibleArea = setArea(a.visible);
  if (wantBlocked) {
    a.blocked = base.set;
    a.blocked.intersection(united);
    if (a.blocked.is_empty()) return a;  // blockers met only the boundary
  } else {
    PolygonSet blocked = base.set;
    blocked.intersection(united);
    if (blocked.is_empty()) return a;
  }
  a.visibility = Visibility::kPartial;
  return a;
}

}  // namespace

VisibleRegion visibleRegion(const PolygonEmitter& emitter, const Vec3d& x, const Vec3d& n,
                            const OccluderSet& occluders, std::span<const int> candidates) {
  const Frame frame = emitterFrame(emitter);
  const Analysis a = analyse(emitter, frame, x, n, occluders, candidates, false);
  VisibleRegion out;
  out.visibility = a.visibility;
  if (a.visibility != Visibility::kPartial) return out;
  std::vector<PolygonWithHoles> parts;
  a.visible.polygons_with_holes(std::back_inserter(parts));
  for (const PolygonWithHoles& part : parts) {
    VisibleRegion::Part p;
    p.outer = toWorld(frame, part.outer_boundary(), false);
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole)
      p.holes.push_back(toWorld(frame, *hole, false));
    out.parts.push_back(std::move(p));
  }
  return out;
}

OccludedFactor occludedFactorExact(const PolygonEmitter& emitter, const Vec3d& x, const Vec3d& n,
                                   const OccluderSet& occluders, std::span<const int> candidates) {
  const Frame frame = emitterFrame(emitter);
  const Analysis a = analyse(emitter, frame, x, n, occluders, candidates, true);
  switch (a.visibility) {
    case Visibility::kFull:
      return {polygonFactor(emitter.vertices, emitter.normal, x, n), Visibility::kFull};
    case Visibility::kNone:
      return {0, Visibility::kNone};
    case Visibility::kPartial:
      break;
  }
  double g;
  if (a.visibleArea > 0.5 * a.baseArea) {
    g = polygonFactor(emitter.vertices, emitter.normal, x, n) - setFactor(a.blocked, frame, x, n);
  } else {
    g = setFactor(a.visible, frame, x, n);
  }
  return {std::max(g, 0.0), Visibility::kPartial};
}

}  // namespace isolux
