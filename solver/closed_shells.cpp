#include "solver/closed_shells.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <tuple>

#include "core/clip.h"
#include "core/polygon.h"
#include "core/triangulate.h"

namespace isolux {

namespace {

struct ShellSurface {
  std::span<const Vec3d> outer;
  Plane plane;
  Bounds box;
};

// A convex polytope as its faces, each a convex polygon in the plane of a
// surface (`plane`, its index) or of the starting box (-1).
struct Polytope {
  std::vector<std::vector<Vec3d>> faces;
  std::vector<int> plane;

  double lowest(const Plane& p) const {
    double l = 1e300;
    for (const std::vector<Vec3d>& f : faces)
      l = std::min(l, isolux::lowest(f, p));
    return l;
  }
  double highest(const Plane& p) const {
    double h = -1e300;
    for (const std::vector<Vec3d>& f : faces)
      h = std::max(h, isolux::highest(f, p));
    return h;
  }
};

Polytope boxPolytope(const Bounds& b) {
  const Vec3d l = b.lower, u = b.upper;
  Polytope p;
  p.faces = {{{l.x, l.y, l.z}, {l.x, u.y, l.z}, {l.x, u.y, u.z}, {l.x, l.y, u.z}},
             {{u.x, l.y, l.z}, {u.x, u.y, l.z}, {u.x, u.y, u.z}, {u.x, l.y, u.z}},
             {{l.x, l.y, l.z}, {u.x, l.y, l.z}, {u.x, l.y, u.z}, {l.x, l.y, u.z}},
             {{l.x, u.y, l.z}, {u.x, u.y, l.z}, {u.x, u.y, u.z}, {l.x, u.y, u.z}},
             {{l.x, l.y, l.z}, {u.x, l.y, l.z}, {u.x, u.y, l.z}, {l.x, u.y, l.z}},
             {{l.x, l.y, u.z}, {u.x, l.y, u.z}, {u.x, u.y, u.z}, {l.x, u.y, u.z}}};
  p.plane.assign(6, -1);
  return p;
}

// The convex hull of points of one plane (frame `f`), back in 3D.
std::vector<Vec3d> planarHull(std::span<const Vec3d> points, const Frame& f) {
  std::vector<Vec2d> p;
  for (const Vec3d& v : points) {
    const Vec3d q = f.toLocal(v);
    p.push_back({q.x, q.y});
  }
  if (p.size() < 3) return {};
  const std::vector<Vec2d> h = convexHull2(std::move(p));
  std::vector<Vec3d> out;
  for (const Vec2d& v : h)
    out.push_back(f.toWorld({v.x, v.y, 0}));
  return out;
}

// Cuts `p` by the half-space in front of `plane` (surface `id`); false
// when nothing of positive volume is left. A plane that cuts nothing off
// changes nothing.
bool cut(Polytope& p, const Plane& plane, int id, double eps) {
  if (p.lowest(plane) >= -eps) return true;
  if (p.highest(plane) <= eps) return false;
  Polytope out;
  std::vector<Vec3d> section;
  for (std::size_t k = 0; k < p.faces.size(); ++k) {
    std::vector<Vec3d> c = clipConvexPolygon(p.faces[k], plane);
    if (c.size() < 3 || polygonArea(c) <= eps * eps) continue;
    for (const Vec3d& v : c)
      if (std::abs(plane.signedDistance(v)) <= eps) section.push_back(v);
    out.faces.push_back(std::move(c));
    out.plane.push_back(p.plane[k]);
  }
  std::vector<Vec3d> cap =
      planarHull(section, Frame::fromNormal(plane.normal * plane.offset, plane.normal));
  if (cap.size() >= 3) {
    out.faces.push_back(std::move(cap));
    out.plane.push_back(id);
  }
  if (out.faces.size() < 4) return false;
  p = std::move(out);
  return true;
}

// The area of the part of triangle (or convex polygon) `t` in front of
// every plane of `planes`.
std::vector<Vec3d> clipToPlanes(std::vector<Vec3d> t, std::span<const Plane> planes) {
  for (const Plane& q : planes) {
    if (t.size() < 3) break;
    t = clipConvexPolygon(t, q);
  }
  return t;
}

class ShellSearch {
 public:
  ShellSearch(std::span<const RadiositySurface> surfaces, double eps)
      : surfaces_(surfaces), eps_(eps) {
    for (const RadiositySurface& s : surfaces) {
      const Vec3d n = normalize(newellNormal(s.outer));
      shell_.push_back(
          {s.outer, Plane::throughPoint(n, polygonCentroid(s.outer)), Bounds::of(s.outer)});
      scene_.extend(shell_.back().box.lower);
      scene_.extend(shell_.back().box.upper);
    }
    const double margin = 0.01 * scene_.diagonal() + 1e3 * eps_;
    scene_.lower = scene_.lower - Vec3d{margin, margin, margin};
    scene_.upper = scene_.upper + Vec3d{margin, margin, margin};
  }

  std::vector<ClosedShell> run() {
    std::vector<ClosedShell> out;
    std::set<std::vector<long long>> seen;
    for (std::size_t s = 0; s < shell_.size(); ++s) {
      // P_s less the planes of faces that nothing covers (a panel just
      // under the ceiling, a partition: not walls of the room), until every
      // face is covered or P_s is unbounded.
      std::vector<char> dropped(shell_.size(), 0);
      for (int round = 0; round < kMaxRounds; ++round) {
        std::optional<Polytope> p = candidate(s, dropped);
        if (!p) break;
        ClosedShell shell;
        for (std::size_t k = 0; k < p->faces.size(); ++k) {
          shell.planes.push_back(shell_[static_cast<std::size_t>(p->plane[k])].plane);
          for (const Vec3d& v : p->faces[k])
            shell.box.extend(v);
        }
        if (seen.count(key(shell))) break;
        const std::vector<std::size_t> open = uncovered(*p, shell.planes);
        if (!open.empty()) {
          for (std::size_t k : open)
            dropped[static_cast<std::size_t>(p->plane[k])] = 1;
          continue;
        }
        seen.insert(key(shell));
        shell.side.resize(shell_.size());
        for (std::size_t x = 0; x < shell_.size(); ++x)
          shell.side[x] = sideOf(x, shell);
        out.push_back(std::move(shell));
        break;
      }
    }
    return out;
  }

 private:
  // Rounds of dropping uncovered faces' planes for one candidate.
  static constexpr int kMaxRounds = 8;

  // P_s without the `dropped` planes, when bounded.
  std::optional<Polytope> candidate(std::size_t s, const std::vector<char>& dropped) const {
    std::vector<std::pair<double, std::size_t>> planes;
    const Vec3d c = polygonCentroid(shell_[s].outer);
    for (std::size_t t = 0; t < shell_.size(); ++t) {
      if (dropped[t]) continue;
      const Plane& q = shell_[t].plane;
      bool inFront = true;
      for (const Vec3d& v : shell_[s].outer)
        if (q.signedDistance(v) < -eps_) {
          inFront = false;
          break;
        }
      if (inFront) planes.push_back({std::abs(q.signedDistance(c)), t});
    }
    // The nearest planes first: the rest then mostly cut nothing.
    std::sort(planes.begin(), planes.end());
    Polytope p = boxPolytope(scene_);
    for (const auto& [distance, t] : planes)
      if (!cut(p, shell_[t].plane, static_cast<int>(t), eps_)) return std::nullopt;
    for (int id : p.plane)
      if (id < 0) return std::nullopt;  // unbounded: the box still bounds it
    return p;
  }

  // The polytope's identity: its box and face count, rounded to 1e3 eps.
  std::vector<long long> key(const ClosedShell& shell) const {
    const double unit = 1e3 * eps_;
    std::vector<long long> k{static_cast<long long>(shell.planes.size())};
    for (const Vec3d& v : {shell.box.lower, shell.box.upper})
      for (double x : {v.x, v.y, v.z})
        k.push_back(std::llround(x / unit));
    return k;
  }

  // The faces not covered by the surfaces in their plane that face
  // inwards.
  std::vector<std::size_t> uncovered(const Polytope& p, std::span<const Plane> planes) const {
    std::vector<std::size_t> open;
    for (std::size_t k = 0; k < p.faces.size(); ++k) {
      const Plane& plane = planes[k];
      std::vector<Plane> others;
      for (std::size_t m = 0; m < planes.size(); ++m)
        if (m != k) others.push_back(planes[m]);
      const double faceArea = polygonArea(p.faces[k]);
      // The covering triangles, clipped to the face, with their surface.
      std::vector<std::vector<Vec3d>> pieces;
      std::vector<std::size_t> owner;
      double sum = 0;
      for (std::size_t u = 0; u < shell_.size(); ++u) {
        const ShellSurface& su = shell_[u];
        if (dot(su.plane.normal, plane.normal) < 1 - 1e-9) continue;
        bool inPlane = true;
        for (const Vec3d& v : su.outer)
          if (std::abs(plane.signedDistance(v)) > eps_) {
            inPlane = false;
            break;
          }
        if (!inPlane) continue;
        const RadiositySurface& r = surfaces_[u];
        std::vector<Vec3d> all(r.outer.begin(), r.outer.end());
        for (const std::vector<Vec3d>& h : r.holes)
          all.insert(all.end(), h.begin(), h.end());
        for (const Triangle& t : triangulatePolygon(r.outer, r.holes)) {
          std::vector<Vec3d> c = clipToPlanes({all[t[0]], all[t[1]], all[t[2]]}, others);
          if (c.size() < 3) continue;
          sum += polygonArea(c);
          pieces.push_back(std::move(c));
          owner.push_back(u);
        }
      }
      if (sum < faceArea * (1 - 1e-10)) {
        open.push_back(k);
        continue;
      }
      // Less the pairwise overlaps of different surfaces' pieces.
      double overlap = 0;
      for (std::size_t a = 0; a < pieces.size(); ++a) {
        const Bounds ba = Bounds::of(pieces[a]);
        for (std::size_t b = a + 1; b < pieces.size(); ++b) {
          if (owner[a] == owner[b] || !ba.overlaps(Bounds::of(pieces[b]))) continue;
          std::vector<Plane> edges;
          const std::vector<Vec3d>& pb = pieces[b];
          for (std::size_t e = 0; e < pb.size(); ++e) {
            const Vec3d d = pb[(e + 1) % pb.size()] - pb[e];
            edges.push_back(Plane::throughPoint(normalize(cross(plane.normal, d)), pb[e]));
          }
          const std::vector<Vec3d> both = clipToPlanes(pieces[a], edges);
          if (both.size() >= 3) overlap += polygonArea(both);
        }
      }
      if (sum - overlap < faceArea * (1 - 1e-10)) open.push_back(k);
    }
    return open;
  }

  ShellSide sideOf(std::size_t x, const ClosedShell& shell) const {
    const ShellSurface& s = shell_[x];
    Bounds grown = shell.box;
    grown.lower = grown.lower - Vec3d{eps_, eps_, eps_};
    grown.upper = grown.upper + Vec3d{eps_, eps_, eps_};
    if (!grown.overlaps(s.box)) return ShellSide::kOutside;
    bool inClosed = true, facesOut = false;
    for (const Plane& q : shell.planes) {
      double lo = 1e300, hi = -1e300;
      for (const Vec3d& v : s.outer) {
        lo = std::min(lo, q.signedDistance(v));
        hi = std::max(hi, q.signedDistance(v));
      }
      if (lo < -eps_) inClosed = false;
      if (lo >= -eps_ && hi <= eps_ && dot(s.plane.normal, q.normal) < 0) facesOut = true;
    }
    if (inClosed && !facesOut) return ShellSide::kInside;
    // Outside when nothing of it is left in the interior less eps.
    std::vector<Plane> inner;
    for (const Plane& q : shell.planes)
      inner.push_back({q.normal, q.offset + eps_});
    const std::vector<Vec3d> left =
        clipToPlanes(std::vector<Vec3d>(s.outer.begin(), s.outer.end()), inner);
    return left.size() < 3 || polygonArea(left) <= eps_ * eps_ ? ShellSide::kOutside
                                                               : ShellSide::kAcross;
  }

  std::span<const RadiositySurface> surfaces_;
  std::vector<ShellSurface> shell_;
  Bounds scene_;
  double eps_;
};

}  // namespace

std::vector<ClosedShell> closedShells(std::span<const RadiositySurface> surfaces, double eps) {
  return ShellSearch(surfaces, eps).run();
}

}  // namespace isolux
