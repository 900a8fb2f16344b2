#include "meshing/occluders.h"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <span>

#include "core/polygon.h"
#include "core/triangulate.h"

namespace isolux {

OccluderSet::OccluderSet(std::vector<Occluder> occluders) : occluders_(std::move(occluders)) {
  for (std::size_t k = 0; k < occluders_.size(); ++k) {
    const std::vector<Vec3d>& v = occluders_[k].vertices;
    const Plane plane = Plane::throughPoint(normalize(newellNormal(v)), polygonCentroid(v));
    planes_.push_back(plane);
    bounds_.push_back(Bounds::of(v));
    convex_.push_back(isConvex(v));
    for (const std::array<int, 3>& t : triangulatePolygon(v)) {
      OccluderPiece piece;
      piece.vertices = {v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                        v[static_cast<std::size_t>(t[2])]};
      piece.plane = plane;
      piece.bounds = Bounds::of(piece.vertices);
      piece.occluder = static_cast<int>(k);
      pieces_.push_back(piece);
    }
    firstPiece_.push_back(static_cast<int>(pieces_.size()));
  }
  tree_ = BoundsTree(bounds_);
  buildEdges();
  findGroupsAndSolids();
}

namespace {

// A vertex of the polygon as far as possible from the line through a, b.
Vec3d farFromLine(std::span<const Vec3d> v, const Vec3d& a, const Vec3d& b) {
  Vec3d best = v[0];
  double largest = -1;
  for (const Vec3d& p : v) {
    const double d = lengthSquared(cross(b - a, p - a));
    if (d > largest) {
      largest = d;
      best = p;
    }
  }
  return best;
}

}  // namespace

void OccluderSet::buildEdges() {
  // Edges keyed by their endpoints (sorted), to find the polygons that share
  // them; exact coordinate equality, as modelling tools write shared
  // vertices.
  using Key = std::array<double, 6>;
  auto key = [](const Vec3d& a, const Vec3d& b) {
    Key k1{a.x, a.y, a.z, b.x, b.y, b.z}, k2{b.x, b.y, b.z, a.x, a.y, a.z};
    return std::min(k1, k2);
  };
  std::map<Key, std::vector<int>> byKey;
  for (std::size_t k = 0; k < occluders_.size(); ++k) {
    const std::vector<Vec3d>& v = occluders_[k].vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec3d& a = v[i];
      const Vec3d& b = v[(i + 1) % v.size()];
      OccluderEdge e{a, b, static_cast<int>(k), farFromLine(v, a, b), {}, {}};
      byKey[key(a, b)].push_back(static_cast<int>(edges_.size()));
      edges_.push_back(std::move(e));
    }
    firstEdge_.push_back(static_cast<int>(edges_.size()));
  }
  for (const auto& [k, list] : byKey) {
    for (int i : list)
      for (int j : list)
        if (i != j) {
          OccluderEdge& e = edges_[static_cast<std::size_t>(i)];
          const OccluderEdge& o = edges_[static_cast<std::size_t>(j)];
          e.across.push_back(o.occluder);
          e.acrossAway.push_back(o.awayFromEdge);
        }
  }
  for (const OccluderEdge& e : edges_) {
    VertexInfo& a = vertices_[{e.a.x, e.a.y, e.a.z}];
    VertexInfo& b = vertices_[{e.b.x, e.b.y, e.b.z}];
    a.neighbours.push_back(e.b);
    b.neighbours.push_back(e.a);
    a.free = a.free || e.across.empty();
    b.free = b.free || e.across.empty();
  }
}

namespace {

// Union-find over occluder indices.
int root(std::vector<int>& parent, int k) {
  while (parent[static_cast<std::size_t>(k)] != k) {
    int& p = parent[static_cast<std::size_t>(k)];
    p = parent[static_cast<std::size_t>(p)];
    k = p;
  }
  return k;
}

// The plane of a hole's loop facing out of the solid whose vertices are
// given: every loop vertex on it, every vertex behind or on it, some
// strictly behind (within `tol`); none if the loop is not such a face.
std::optional<Plane> holePlane(std::span<const Vec3d> loop, std::span<const Vec3d> vertices,
                               double tol) {
  const Vec3d normal = newellNormal(loop);
  if (!(length(normal) > 0)) return std::nullopt;
  Plane plane = Plane::throughPoint(normalize(normal), polygonCentroid(loop));
  // Facing away from the vertices' mean, which lies inside the solid.
  Vec3d mean{0, 0, 0};
  for (const Vec3d& v : vertices)
    mean += v;
  if (plane.signedDistance(mean / static_cast<double>(vertices.size())) > 0)
    plane = {-plane.normal, -plane.offset};
  double lowest = 0;
  for (const Vec3d& v : vertices) {
    const double d = plane.signedDistance(v);
    if (d > tol) return std::nullopt;
    lowest = std::min(lowest, d);
  }
  for (const Vec3d& v : loop)
    if (std::abs(plane.signedDistance(v)) > tol) return std::nullopt;
  if (lowest >= -tol) return std::nullopt;
  return plane;
}

}  // namespace

void OccluderSet::findGroupsAndSolids() {
  const int n = static_cast<int>(occluders_.size());
  solidOf_.assign(occluders_.size(), -1);
  std::vector<int> parent(occluders_.size());
  for (int k = 0; k < n; ++k)
    parent[static_cast<std::size_t>(k)] = k;
  for (const OccluderEdge& e : edges_)
    for (int o : e.across)
      parent[static_cast<std::size_t>(root(parent, e.occluder))] = root(parent, o);
  std::map<int, std::vector<int>> components;
  std::map<int, int> numberOf;  // root -> group number
  group_.assign(occluders_.size(), -1);
  for (int k = 0; k < n; ++k) {
    const int r = root(parent, k);
    components[r].push_back(k);
    group_[static_cast<std::size_t>(k)] =
        numberOf.emplace(r, static_cast<int>(numberOf.size())).first->second;
  }

  using Key = std::array<double, 3>;
  auto keyOf = [](const Vec3d& v) { return Key{v.x, v.y, v.z}; };
  for (const auto& [r, members] : components) {
    if (members.size() < 2) continue;
    ConvexSolid solid;
    solid.occluders = members;
    std::vector<Vec3d> vertices;
    bool manifold = true;
    std::map<Key, std::pair<Vec3d, Vec3d>> freeEdges;  // by start: (start, end)
    for (int k : members) {
      const std::vector<Vec3d>& v = occluders_[static_cast<std::size_t>(k)].vertices;
      vertices.insert(vertices.end(), v.begin(), v.end());
      const auto [first, last] = edgesOf(k);
      for (int i = first; i < last; ++i) {
        const OccluderEdge& e = edges_[static_cast<std::size_t>(i)];
        if (e.across.size() > 1) manifold = false;
        if (e.across.empty() && !freeEdges.emplace(keyOf(e.a), std::pair{e.a, e.b}).second)
          manifold = false;  // two free edges from one vertex: not a simple hole
      }
    }
    if (!manifold) continue;
    solid.bounds = Bounds::of(vertices);
    const double tol = 1e-9 * solid.bounds.diagonal();
    // Convex: every vertex behind or on every polygon's plane (so each
    // plane supports the solid and faces out); solid: some strictly behind.
    bool convex = true, flat = true;
    for (int k : members)
      for (const Vec3d& v : vertices) {
        const double d = planes_[static_cast<std::size_t>(k)].signedDistance(v);
        convex = convex && d <= tol;
        flat = flat && d >= -tol;
      }
    if (!convex || flat) continue;
    // The holes: loops of free edges, each planar and supporting.
    while (convex && !freeEdges.empty()) {
      std::vector<Vec3d> loop;
      Key at = freeEdges.begin()->first;
      while (true) {
        const auto it = freeEdges.find(at);
        if (it == freeEdges.end()) break;
        loop.push_back(it->second.first);
        at = keyOf(it->second.second);
        freeEdges.erase(it);
      }
      if (loop.size() < 3 || at != keyOf(loop.front())) {
        convex = false;  // not closed
        break;
      }
      const std::optional<Plane> plane = holePlane(loop, vertices, tol);
      if (!plane) {
        convex = false;
        break;
      }
      solid.openings.push_back(*plane);
    }
    if (!convex) continue;
    for (int k : members)
      solidOf_[static_cast<std::size_t>(k)] = static_cast<int>(solids_.size());
    solids_.push_back(std::move(solid));
  }
}

bool OccluderSet::onFreeEdge(const Vec3d& vertex) const {
  const auto it = vertices_.find({vertex.x, vertex.y, vertex.z});
  return it != vertices_.end() && it->second.free;
}

std::vector<Vec3d> OccluderSet::neighbours(const Vec3d& vertex) const {
  const auto it = vertices_.find({vertex.x, vertex.y, vertex.z});
  return it == vertices_.end() ? std::vector<Vec3d>{} : it->second.neighbours;
}

std::vector<int> OccluderSet::candidates(const Shaft& shaft,
                                         std::span<const int> excludedIds) const {
  std::vector<int> out;
  const double margin = 1e-9 * shaft.bounds().diagonal();
  // Only occluders whose boxes meet the shaft's box can pass its test (the
  // shrunk box lies inside), so those are found in the tree and tested in
  // index order: the same list as testing every occluder.
  std::vector<int> near;
  tree_.overlapping(shaft.bounds(), near);
  std::sort(near.begin(), near.end());
  for (int index : near) {
    const std::size_t k = static_cast<std::size_t>(index);
    if (std::find(excludedIds.begin(), excludedIds.end(), occluders_[k].id) != excludedIds.end())
      continue;
    // The shaft shrunk by 1e-9 of its size: an occluder that only touches
    // its boundary (a wall meeting the floor along the floor's edge) cannot
    // block light between interior points of the emitter and the receiver.
    if (shaft.mayIntersect(occluders_[k].vertices, bounds_[k], -margin))
      out.push_back(static_cast<int>(k));
  }
  return out;
}

std::vector<int> OccluderSet::candidatesAmong(const Shaft& shaft,
                                              std::span<const int> among) const {
  std::vector<int> out;
  candidatesAmong(shaft, among, out);
  return out;
}

void OccluderSet::candidatesAmong(const Shaft& shaft, std::span<const int> among,
                                  std::vector<int>& out) const {
  out.clear();
  const double margin = 1e-9 * shaft.bounds().diagonal();
  for (int k : among) {
    const std::size_t i = static_cast<std::size_t>(k);
    if (shaft.mayIntersect(occluders_[i].vertices, bounds_[i], -margin)) out.push_back(k);
  }
}

}  // namespace isolux
