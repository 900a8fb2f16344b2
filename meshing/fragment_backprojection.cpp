// Backprojection by boundary fragments, in doubles (meshing/backprojection.h
// occludedFactor): Lambert's formula is a sum over the boundary edges of the
// visible region V = B \ (P_1 u ... u P_m), B the emitter's part above the
// horizon (convex), P_i the projected blockers (convex). That boundary is
// made of
//  - the parts of B's edges outside every P_i (counter-clockwise), and
//  - the parts of each P_i's edges inside B and outside every other P_j,
//    reversed (V lies outside P_i),
// so each edge is clipped against the convex polygons (Cyrus-Beck) and the
// surviving fragments' terms are summed; the blocked region's boundary is
// the complement (B's edges inside some P_i, and the same P_i fragments
// forward), so G(B) - G(blocked) is available from the same pass.
//
// The only decisions that are not stable under rounding are fragments
// lying along another polygon's edge (shared edges of adjacent faces,
// silhouettes where a solid's front and back faces project onto one line).
// Such a collinear fragment (both ends within 1e-12 of the scale of the
// edge's line) is ruled on by orientation, as the exact union would:
//  - another blocker on the same side (same direction): the edge is on the
//    union's boundary once, so the copy of the lower-indexed polygon stays;
//  - on the other side (opposite direction): the edge is inside the union;
//    both copies stay and their terms cancel (to rounding, exactly when
//    their ends are the same doubles);
//  - B's edge with a blocker on B's side: blocked; on the other side: kept;
//  - a blocker's edge along B's edge: dropped either way (B's copy decides).
// Any other rounding moves a fragment's end by a few ulps, so the result
// differs from the exact one by rounding only (tests compare the two).
#include <algorithm>
#include <cmath>

#include "core/polygon.h"
#include "meshing/backprojection.h"
#include "meshing/projection.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {

struct Box2 {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  static Box2 of(std::span<const Vec2d> p) {
    Box2 b;
    for (const Vec2d& q : p) {
      b.x0 = std::min(b.x0, q.x);
      b.x1 = std::max(b.x1, q.x);
      b.y0 = std::min(b.y0, q.y);
      b.y1 = std::max(b.y1, q.y);
    }
    return b;
  }
  static Box2 of(const Vec2d& a, const Vec2d& b) {
    return {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
  }
  bool overlaps(const Box2& o, double margin) const {
    return x0 <= o.x1 + margin && o.x0 <= x1 + margin && y0 <= o.y1 + margin && o.y0 <= y1 + margin;
  }
};

double signedArea(std::span<const Vec2d> p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2d& u = p[i];
    const Vec2d& v = p[(i + 1) % p.size()];
    a += u.x * v.y - u.y * v.x;
  }
  return 0.5 * a;
}

// One edge of a polygon, from p0 along e (length len), prepared once per
// polygon rather than once per clipped segment (the hypot dominated).
struct EdgeLine {
  Vec2d p0, e;
  double len = 0;
};

// How a fragment lying along one of a polygon's edges is ruled.
enum class Along { kInside, kOutside };

// The parameter interval [t0, t1] of a + t (b - a), t in [0, 1], inside the
// convex counter-clockwise polygon whose edges are `q`. `along(sameDirection)`
// rules a segment lying along one of q's edges. False if the interval is
// empty.
template <class Rule>
bool insideInterval(const Vec2d& a, const Vec2d& b, std::span<const EdgeLine> q, double tol,
                    Rule along, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  const Vec2d d{b.x - a.x, b.y - a.y};
  for (const EdgeLine& edge : q) {
    const Vec2d& p0 = edge.p0;
    const Vec2d& e = edge.e;
    const double len = edge.len;
    if (!(len > 0)) continue;
    // Signed distances of a and b to the edge's line (left: inside).
    const double da = (e.x * (a.y - p0.y) - e.y * (a.x - p0.x)) / len;
    const double db = (e.x * (b.y - p0.y) - e.y * (b.x - p0.x)) / len;
    if (std::abs(da) <= tol && std::abs(db) <= tol) {
      if (along(e.x * d.x + e.y * d.y > 0) == Along::kOutside) return false;
      continue;
    }
    if (da <= 0 && db <= 0) return false;
    if (da < 0 || db < 0) {
      const double t = da / (da - db);
      if (da < 0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
    if (!(t0 < t1)) return false;
  }
  return t0 < t1;
}

using Intervals = std::vector<std::pair<double, double>>;

// The union of the intervals in `cut` (sorted in place), as sorted disjoint
// intervals in `out`.
void mergeInto(Intervals& cut, Intervals& out) {
  std::sort(cut.begin(), cut.end());
  out.clear();
  for (const auto& c : cut) {
    if (!out.empty() && c.first <= out.back().second) {
      out.back().second = std::max(out.back().second, c.second);
    } else {
      out.push_back(c);
    }
  }
}

// Calls f(from, to) for each interval of [0, 1] minus sorted disjoint
// intervals.
template <class F>
void forComplement(const Intervals& cut, F f) {
  double from = 0;
  for (const auto& [c0, c1] : cut) {
    if (c0 > from) f(from, c0);
    from = std::max(from, c1);
  }
  if (from < 1) f(from, 1.0);
}

// Per-thread buffers of occludedFactor (it runs for every exact value of a
// shadow field: a few hundred thousand calls per receiver).
struct FragmentScratch {
  std::vector<Vec3d> above;
  std::vector<double> distances;
  FlatPolygons blockers;
  FlatPolygons polygons;  // 0: the base B, then the blockers, counter-clockwise
  std::vector<Box2> boxes;
  std::vector<EdgeLine> lines;  // per point of `polygons`: the edge to the next point
  Intervals cut, merged;
};

}  // namespace

OccludedFactor occludedFactor(const PolygonEmitter& emitter, const Vec3d& x, const Vec3d& n,
                              const OccluderSet& occluders, std::span<const int> candidates) {
  if (!isConvex(emitter.vertices)) return occludedFactorExact(emitter, x, n, occluders, candidates);
  thread_local FragmentScratch scratch;
  const Frame frame = emitterFrame(emitter);
  auto full = [&]() -> OccludedFactor {
    return {polygonFactor(emitter.vertices, emitter.normal, x, n), Visibility::kFull};
  };
  if (!(frame.toLocal(x).z > 0)) return full();  // behind the emitter: the kernel gives 0
  std::vector<Vec3d>& above = scratch.above;
  clipConvexPolygonInto(emitter.vertices, Plane::throughPoint(n, x), scratch.distances, above);
  if (above.size() < 3) return full();  // below the horizon
  FlatPolygons& polygons = scratch.polygons;
  polygons.clear();
  for (const Vec3d& v : above)
    polygons.points.push_back(local2(frame, v));
  polygons.offsets.push_back(polygons.points.size());
  const double baseArea = signedArea(polygons[0]);
  if (!(baseArea > 0)) return full();
  FlatPolygons& blockers = scratch.blockers;
  blockers.clear();
  projectBlockers(frame, above, x, occluders, candidates, blockers);
  for (std::size_t k = 0; k < blockers.size(); ++k) {
    const std::span<const Vec2d> p = blockers[k];
    const double a = signedArea(p);
    if (!(std::abs(a) > 1e-24 * baseArea)) continue;
    if (a < 0) {
      polygons.points.insert(polygons.points.end(), p.rbegin(), p.rend());
    } else {
      polygons.points.insert(polygons.points.end(), p.begin(), p.end());
    }
    polygons.offsets.push_back(polygons.points.size());
  }
  if (polygons.size() == 1) return full();

  std::vector<Box2>& boxes = scratch.boxes;
  boxes.clear();
  std::vector<EdgeLine>& lines = scratch.lines;
  lines.resize(polygons.points.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::span<const Vec2d> p = polygons[i];
    boxes.push_back(Box2::of(p));
    for (std::size_t m = 0; m < p.size(); ++m) {
      const Vec2d& p0 = p[m];
      const Vec2d& p1 = p[(m + 1) % p.size()];
      const Vec2d e{p1.x - p0.x, p1.y - p0.y};
      lines[polygons.offsets[i] + m] = {p0, e, std::hypot(e.x, e.y)};
    }
  }
  auto edgesOf = [&](std::size_t i) {
    return std::span<const EdgeLine>(lines.data() + polygons.offsets[i],
                                     polygons.offsets[i + 1] - polygons.offsets[i]);
  };
  const Box2& base = boxes[0];
  const double tol = 1e-12 * (std::hypot(base.x1 - base.x0, base.y1 - base.y0) +
                              std::hypot(base.x0, base.y0) + std::hypot(base.x1, base.y1));

  // Terms and areas of the visible region's boundary and the blocked
  // region's, fragment by fragment.
  double gVisible = 0, gBlocked = 0, aVisible = 0, aBlocked = 0;
  auto term = [&](const Vec2d& a, const Vec2d& b) {
    return edgeFactor(frame.toWorld({a.x, a.y, 0}), frame.toWorld({b.x, b.y, 0}), x, n);
  };
  auto cross2 = [](const Vec2d& a, const Vec2d& b) { return 0.5 * (a.x * b.y - a.y * b.x); };
  auto lerp = [](const Vec2d& a, const Vec2d& b, double t) {
    return Vec2d{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  };

  Intervals& cut = scratch.cut;
  Intervals& merged = scratch.merged;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::span<const Vec2d> p = polygons[i];
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec2d& a = p[k];
      const Vec2d& b = p[(k + 1) % p.size()];
      if (a.x == b.x && a.y == b.y) continue;
      double keep0 = 0, keep1 = 1;  // a blocker's edge: its part inside B
      if (i > 0) {
        if (!Box2::of(a, b).overlaps(base, tol)) continue;
        if (!insideInterval(
                a, b, edgesOf(0), tol, [](bool) { return Along::kOutside; }, keep0, keep1))
          continue;
      }
      const Vec2d from = lerp(a, b, keep0), to = lerp(a, b, keep1);
      const Box2 edgeBox = Box2::of(from, to);
      cut.clear();  // parts inside another blocker
      for (std::size_t j = 1; j < polygons.size(); ++j) {
        if (j == i || !edgeBox.overlaps(boxes[j], tol)) continue;
        double t0, t1;
        const bool inside = insideInterval(
            from, to, edgesOf(j), tol,
            [&](bool same) { return same && (i == 0 || j < i) ? Along::kInside : Along::kOutside; },
            t0, t1);
        if (inside) cut.push_back({t0, t1});
      }
      mergeInto(cut, merged);
      if (i == 0) {
        // B's edge: outside every blocker visible, inside some blocked.
        for (const auto& [t0, t1] : merged) {
          const Vec2d u = lerp(from, to, t0), v = lerp(from, to, t1);
          gBlocked += term(u, v);
          aBlocked += cross2(u, v);
        }
        forComplement(merged, [&](double t0, double t1) {
          const Vec2d u = lerp(from, to, t0), v = lerp(from, to, t1);
          gVisible += term(u, v);
          aVisible += cross2(u, v);
        });
      } else {
        // A blocker's edge inside B and outside the others: the blocked
        // region's boundary forward, the visible region's reversed.
        forComplement(merged, [&](double t0, double t1) {
          const Vec2d u = lerp(from, to, t0), v = lerp(from, to, t1);
          const double g = term(u, v);
          gBlocked += g;
          gVisible -= g;
          aBlocked += cross2(u, v);
          aVisible -= cross2(u, v);
        });
      }
    }
  }
  // Rounding-sized areas decide nothing: below 1e-12 of B's area the region
  // counts as empty.
  const double tiny = 1e-12 * baseArea;
  if (aBlocked <= tiny) return full();
  if (aVisible <= tiny) return {0, Visibility::kNone};
  const double g = aVisible > 0.5 * baseArea ? full().factor - gBlocked : gVisible;
  return {std::max(g, 0.0), Visibility::kPartial};
}

}  // namespace isolux
