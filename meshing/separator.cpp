#include "meshing/separator.h"

#include <algorithm>
#include <cmath>

#include "core/polygon.h"

namespace isolux {

namespace {

// The extent of convex polygon `p` along direction `d`.
void extent(std::span<const Vec2d> p, const Vec2d& d, double& lo, double& hi) {
  lo = 1e300;
  hi = -1e300;
  for (const Vec2d& v : p) {
    const double s = v.x * d.x + v.y * d.y;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
}

// Whether two convex polygons (counter-clockwise) overlap by more than
// `tolerance` (m): no edge normal of either separates them (separating axis
// theorem). Touching is not overlapping.
bool convexOverlap(std::span<const Vec2d> a, std::span<const Vec2d> b, double tolerance) {
  for (std::span<const Vec2d> p : {a, b}) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2d e{p[(i + 1) % p.size()].x - p[i].x, p[(i + 1) % p.size()].y - p[i].y};
      const double len = std::hypot(e.x, e.y);
      if (len == 0) continue;
      const Vec2d n{e.y / len, -e.x / len};
      double aLo, aHi, bLo, bHi;
      extent(a, n, aLo, aHi);
      extent(b, n, bLo, bHi);
      if (aHi <= bLo + tolerance || bHi <= aLo + tolerance) return false;
    }
  }
  return true;
}

}  // namespace

Separator::Separator(std::span<const Vec3d> outer, std::span<const std::vector<Vec3d>> holes) {
  const Vec3d n = normalize(newellNormal(outer));
  plane_ = Plane::throughPoint(n, polygonCentroid(outer));
  frame_ = Frame::fromNormal(plane_.normal * plane_.offset, n);
  if (!isConvex(outer)) return;
  const auto flat = [this](std::span<const Vec3d> loop) {
    std::vector<Vec2d> out;
    out.reserve(loop.size());
    for (const Vec3d& p : loop) {
      const Vec3d q = frame_.toLocal(p);
      out.push_back({q.x, q.y});
    }
    return convexHull2(std::move(out));  // counter-clockwise, collinear points gone
  };
  const std::vector<Vec2d> loop = flat(outer);
  if (loop.size() < 3) return;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec2d& e0 = loop[k];
    const Vec2d& e1 = loop[(k + 1) % loop.size()];
    const double len = std::hypot(e1.x - e0.x, e1.y - e0.y);
    // Counter-clockwise: the inside is on the left of each edge.
    const double nx = -(e1.y - e0.y) / len, ny = (e1.x - e0.x) / len;
    edges_.push_back({nx, ny, -(nx * e0.x + ny * e0.y)});
  }
  for (const std::vector<Vec3d>& hole : holes)
    holes2d_.push_back(flat(hole));
}

bool Separator::separates(std::span<const Vec3d> a, std::span<const Vec3d> b, double eps) const {
  if (edges_.empty()) return false;
  if (lowest(a, plane_) < -eps) std::swap(a, b);
  if (lowest(a, plane_) < -eps || highest(b, plane_) > eps) return false;
  // Each strictly on its side somewhere: a polygon in the separator's plane
  // (a wall back to back with it) is not kept from anything by it.
  if (highest(a, plane_) <= eps || lowest(b, plane_) >= -eps) return false;
  // The cross-section is the convex hull of the points where the segments
  // between their vertices cross the plane (a vertex in the plane is its
  // own crossing): inside the convex outer loop (to within eps) when each
  // of them is, which is tested as they come, so that most failures stop
  // at the first point and nothing is allocated. The hull itself is built
  // only to test the holes.
  const bool holes = !holes2d_.empty();
  thread_local std::vector<Vec2d> section;
  section.clear();
  const auto take = [&](const Vec3d& p) {
    const Vec3d q = frame_.toLocal(p);
    for (const EdgeLine& e : edges_)
      if (e.nx * q.x + e.ny * q.y + e.c < -eps) return false;
    if (holes) section.push_back({q.x, q.y});
    return true;
  };
  for (const Vec3d& p : a) {
    const double dp = plane_.signedDistance(p);
    for (const Vec3d& q : b) {
      const double dq = plane_.signedDistance(q);
      if (dp - dq <= eps) {
        if (!take(p) || !take(q)) return false;
      } else if (!take(p + (dp / (dp - dq)) * (q - p))) {
        return false;
      }
    }
  }
  if (!holes) return true;
  // Through no hole (a cross-section that is a segment or a point too: the
  // separating axis test holds for them).
  const std::vector<Vec2d> hull = convexHull2(section);
  for (const std::vector<Vec2d>& hole : holes2d_)
    if (hole.size() >= 3 && convexOverlap(hull, hole, eps)) return false;
  return true;
}

}  // namespace isolux
