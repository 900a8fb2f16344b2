// Occluders: the planar polygons of a scene that can block light, prepared
// once for the visibility queries of backprojection.h and
// discontinuities.h: split into convex pieces (triangles), each with its
// plane and box, and remembering the surface it came from.
#pragma once

#include <array>
#include <map>
#include <span>
#include <vector>

#include "core/geometry.h"
#include "core/vecmath.h"
#include "meshing/bounds_tree.h"
#include "meshing/shaft.h"

namespace isolux {

struct Occluder {
  std::vector<Vec3d> vertices;  // a valid simple planar polygon (core/polygon.h)
  int id = -1;                  // the caller's name for it (isolux: the scene's surface index)
};

// One convex piece of an occluder.
struct OccluderPiece {
  std::array<Vec3d, 3> vertices;
  Plane plane;  // the occluder's plane (unit normal to its front)
  Bounds bounds;
  int occluder = 0;  // index into OccluderSet::occluders()
};

// An edge of an occluder's boundary, with the occluders across it: a free
// edge (no neighbour) is a silhouette from every viewpoint; an edge shared by
// two polygons is one only where both lie on the same side of the plane
// through the viewpoint and the edge.
struct OccluderEdge {
  Vec3d a, b;
  int occluder = 0;
  Vec3d awayFromEdge;       // a vertex of this occluder off the edge's line
  std::vector<int> across;  // other occluders with the same edge (same endpoints)
  std::vector<Vec3d> acrossAway;
};

// Occluders that bound one convex solid: polygons joined by shared edges
// (each edge by two at most) with every vertex behind or on every one's
// plane, not all in one plane. It may be open: its free edges then form
// planar loops round holes (a box standing on the floor without its
// bottom, a table leg without its ends), each a face of the solid's hull
// that no polygon covers.
struct ConvexSolid {
  std::vector<int> occluders;
  std::vector<Plane> openings;  // the holes' planes, facing out
  Bounds bounds;
};

class OccluderSet {
 public:
  OccluderSet() = default;
  explicit OccluderSet(std::vector<Occluder> occluders);

  std::span<const Occluder> occluders() const { return occluders_; }
  std::span<const OccluderPiece> pieces() const { return pieces_; }
  const Plane& plane(int occluder) const { return planes_[static_cast<std::size_t>(occluder)]; }
  const Bounds& bounds(int occluder) const { return bounds_[static_cast<std::size_t>(occluder)]; }
  // The pieces of one occluder: [first, last).
  std::pair<int, int> piecesOf(int occluder) const {
    return {firstPiece_[static_cast<std::size_t>(occluder)],
            firstPiece_[static_cast<std::size_t>(occluder) + 1]};
  }

  // True if the occluder's polygon is convex (its pieces then tile it, and
  // it can be clipped whole).
  bool convex(int occluder) const { return convex_[static_cast<std::size_t>(occluder)]; }

  // Boundary edges, occluder by occluder, in vertex order.
  std::span<const OccluderEdge> edges() const { return edges_; }
  std::pair<int, int> edgesOf(int occluder) const {
    return {firstEdge_[static_cast<std::size_t>(occluder)],
            firstEdge_[static_cast<std::size_t>(occluder) + 1]};
  }
  // True if the vertex (of some occluder) ends a free edge: the surface ends
  // there, so its projection is on the outline from every viewpoint.
  bool onFreeEdge(const Vec3d& vertex) const;
  // The vertices joined to `vertex` by an occluder edge, over every
  // occluder that has it.
  std::vector<Vec3d> neighbours(const Vec3d& vertex) const;

  // The connected group an occluder belongs to (polygons joined by shared
  // edges), numbered from 0 in the order of their first occluders.
  int group(int occluder) const { return group_[static_cast<std::size_t>(occluder)]; }
  // The convex solid an occluder bounds, or -1.
  int solidOf(int occluder) const { return solidOf_[static_cast<std::size_t>(occluder)]; }
  std::span<const ConvexSolid> solids() const { return solids_; }

  // The occluders that may meet the shaft, except those whose id is in
  // `excluded` (an emitter and a receiver never block themselves).
  std::vector<int> candidates(const Shaft& shaft, std::span<const int> excludedIds = {}) const;
  // Those of `among` (indices, e.g. an earlier, larger shaft's candidates)
  // that may meet the shaft.
  std::vector<int> candidatesAmong(const Shaft& shaft, std::span<const int> among) const;
  // The same into `out` (cleared first), for loops that reuse one buffer.
  void candidatesAmong(const Shaft& shaft, std::span<const int> among, std::vector<int>& out) const;

 private:
  void buildEdges();
  void findGroupsAndSolids();

  std::vector<Occluder> occluders_;
  std::vector<OccluderPiece> pieces_;
  std::vector<Plane> planes_;
  std::vector<Bounds> bounds_;
  BoundsTree tree_;  // over bounds_: candidates() tests only the occluders near a shaft
  std::vector<bool> convex_;
  std::vector<int> firstPiece_{0};
  std::vector<OccluderEdge> edges_;
  struct VertexInfo {
    bool free = false;
    std::vector<Vec3d> neighbours;
  };
  std::map<std::array<double, 3>, VertexInfo> vertices_;
  std::vector<int> firstEdge_{0};
  std::vector<int> group_;
  std::vector<int> solidOf_;
  std::vector<ConvexSolid> solids_;
};

}  // namespace isolux
