#include "solver/zones.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/disjoint_sets.h"
#include "core/geometry.h"
#include "core/polygon.h"
#include "meshing/bounds_tree.h"
#include "meshing/separator.h"
#include "meshing/shaft.h"
#include "solver/closed_shells.h"

namespace isolux {

namespace {

// One surface as the zone search sees it.
struct ZoneSurface {
  std::span<const Vec3d> outer;
  Bounds box;
  bool blocks = true;   // RadiositySurface::blocks: false never separates nor blocks
  Separator separator;  // also its plane
  const Plane& plane() const { return separator.plane(); }
};

ZoneSurface zoneSurface(const RadiositySurface& s) {
  ZoneSurface z;
  z.outer = s.outer;
  z.box = Bounds::of(s.outer);
  z.blocks = s.blocks;
  z.separator = Separator(s.outer, s.holes);
  return z;
}

class ZoneSearch {
 public:
  explicit ZoneSearch(std::span<const RadiositySurface> surfaces) {
    Bounds scene;
    std::vector<Bounds> boxes;
    for (const RadiositySurface& s : surfaces) {
      surfaces_.push_back(zoneSurface(s));
      boxes.push_back(surfaces_.back().box);
      for (const Vec3d& p : s.outer)
        scene.extend(p);
    }
    // As solver/enclosure.h: rounding, and surfaces sharing an edge, are
    // not taken for a point in front.
    eps_ = separatorTolerance(scene);
    tree_ = BoundsTree(boxes);
    shells_ = closedShells(surfaces, eps_);
    insideOf_.resize(surfaces_.size());
    for (std::size_t e = 0; e < shells_.size(); ++e)
      for (std::size_t i = 0; i < surfaces_.size(); ++i)
        if (shells_[e].side[i] == ShellSide::kInside) insideOf_[i].push_back(e);
  }

  std::size_t shells() const { return shells_.size(); }

  // (a): each has a point strictly in front of the other's plane.
  bool facing(std::size_t i, std::size_t j) const {
    const ZoneSurface& a = surfaces_[i];
    const ZoneSurface& b = surfaces_[j];
    return highest(b.outer, a.plane()) > eps_ && highest(a.outer, b.plane()) > eps_;
  }

  // A closed shell has one inside and the other outside, or some surface
  // other than i and j covers the shaft between them.
  bool separated(std::size_t i, std::size_t j, std::vector<int>& candidates) const {
    for (std::size_t e : insideOf_[i])
      if (shells_[e].side[j] == ShellSide::kOutside) return true;
    for (std::size_t e : insideOf_[j])
      if (shells_[e].side[i] == ShellSide::kOutside) return true;
    Bounds shaft = surfaces_[i].box;
    shaft.extend(surfaces_[j].box.lower);
    shaft.extend(surfaces_[j].box.upper);
    candidates.clear();
    tree_.overlapping(shaft, candidates);
    for (int c : candidates) {
      const std::size_t s = static_cast<std::size_t>(c);
      if (s != i && s != j && surfaces_[s].blocks && separates(s, i, j)) return true;
    }
    return false;
  }

  // The surfaces not in `members` that could block light between two of
  // them that face each other: those that meet the interior of the
  // members' bounding box, then of those the ones that meet the inside of
  // some facing pair's shaft (the convex hull of the two; touching its
  // boundary is not meeting it).
  void blockersInside(std::span<const std::size_t> members, const std::vector<char>& isMember,
                      std::vector<std::size_t>& out, std::vector<int>& candidates) const {
    Bounds box;
    for (std::size_t m : members) {
      box.extend(surfaces_[m].box.lower);
      box.extend(surfaces_[m].box.upper);
    }
    // The interior, less a margin: a surface on the box's faces (a wall
    // shared by two rooms, the floor of the room above) blocks no segment
    // between members.
    Bounds inner;
    inner.lower = box.lower + Vec3d{eps_, eps_, eps_};
    inner.upper = box.upper - Vec3d{eps_, eps_, eps_};
    if (!(inner.lower.x < inner.upper.x && inner.lower.y < inner.upper.y &&
          inner.lower.z < inner.upper.z))
      return;  // flat: nothing can stand between its members
    candidates.clear();
    tree_.overlapping(inner, candidates);
    std::vector<std::size_t> inside;
    for (int c : candidates)
      if (!isMember[static_cast<std::size_t>(c)] && surfaces_[static_cast<std::size_t>(c)].blocks)
        inside.push_back(static_cast<std::size_t>(c));
    if (inside.empty()) return;
    // Only now the pairs (a room's zone rarely has anything inside its box;
    // the faces of a building's outside, which see each other round its
    // corners, have the whole building inside theirs).
    std::vector<char> taken(inside.size(), 0);
    for (std::size_t a = 0; a < members.size(); ++a)
      for (std::size_t b = a + 1; b < members.size(); ++b) {
        const std::size_t i = members[a], j = members[b];
        if (!facing(i, j)) continue;
        const Shaft shaft(surfaces_[i].outer, surfaces_[j].outer);
        for (std::size_t c = 0; c < inside.size(); ++c) {
          if (taken[c]) continue;
          const ZoneSurface& blocker = surfaces_[inside[c]];
          if (shaft.mayIntersect(blocker.outer, blocker.box, -eps_)) {
            taken[c] = 1;
            out.push_back(inside[c]);
          }
        }
      }
  }

 private:
  // Whether surface s separates i from j (meshing/separator.h).
  bool separates(std::size_t s, std::size_t i, std::size_t j) const {
    return surfaces_[s].separator.separates(surfaces_[i].outer, surfaces_[j].outer, eps_);
  }

  std::vector<ZoneSurface> surfaces_;
  BoundsTree tree_;
  double eps_ = 0;
  std::vector<ClosedShell> shells_;
  std::vector<std::vector<std::size_t>> insideOf_;  // per surface, the shells it is inside
};

}  // namespace

SceneZones findZones(std::span<const RadiositySurface> surfaces) {
  const std::size_t n = surfaces.size();
  SceneZones out;
  if (n == 0) return out;
  const ZoneSearch search(surfaces);
  out.counts.shells = search.shells();
  DisjointSets sets(n);
  std::vector<int> candidates;

  // Join every facing pair that no separator keeps apart. Pairs already in
  // one zone need no separator search.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!search.facing(i, j)) continue;
      ++out.counts.facingPairs;
      if (sets.find(i) == sets.find(j)) continue;
      if (search.separated(i, j, candidates)) {
        ++out.counts.separatedPairs;
        continue;
      }
      sets.join(i, j);
    }
  }

  // The blocking closure: a zone takes in whatever enters its box, until
  // nothing does.
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<std::vector<std::size_t>> zones(n);
    for (std::size_t i = 0; i < n; ++i)
      zones[sets.find(i)].push_back(i);
    std::vector<char> isMember(n, 0);
    std::vector<std::size_t> blockers;
    for (const std::vector<std::size_t>& members : zones) {
      if (members.size() < 2) continue;
      for (std::size_t m : members)
        isMember[m] = 1;
      blockers.clear();
      search.blockersInside(members, isMember, blockers, candidates);
      for (std::size_t m : members)
        isMember[m] = 0;
      for (std::size_t b : blockers) {
        if (sets.join(members.front(), b)) {
          ++out.counts.joinedForBlocking;
          changed = true;
        }
      }
      if (changed) break;  // boxes have grown: start the round again
    }
  }

  out.zoneOf.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = sets.find(i);
    if (out.zoneOf[root] < 0) {
      out.zoneOf[root] = static_cast<int>(out.members.size());
      out.members.emplace_back();
    }
    out.zoneOf[i] = out.zoneOf[root];
    out.members[static_cast<std::size_t>(out.zoneOf[i])].push_back(i);
  }
  return out;
}

}  // namespace isolux
