// The final gather: the reflected-light irradiance at any points of the
// receiving surfaces, gathered from the converged radiosities of all
// elements (Lischinski, Tampieri and Greenberg's "rendering pass", 1993;
// Cohen and Wallace, Radiosity and Realistic Image Synthesis, Sec. 9.2):
//   E_ind(x) = sum_j B_j G_j(x) / pi,
// B_j = rho_j (E_dir,j + E_ind,j) the reflected radiosity of element j
// (W/m^2; emission is the direct field's), G_j the kernel of element j's
// visible part at x (the solve's visibility strategy,
// solver/radiosity_visibility.h: the exact kernel, and shadow rays or
// backprojection past occluders).
//
// Why: the progressive solve (solver/radiosity.h) knows E_ind only at the
// elements' centroids, and averaging those at the vertices (the classic
// Gouraud reconstruction) flattens the field: a surface of one or two
// elements (a desk's leg, a partition's end) becomes uniform, a vertex on
// a surface's boundary takes a one-sided average, and a shadow narrower
// than an element is lost. The gather evaluates the field itself, where
// solver/indirect_refinement.h asks for it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "core/colour.h"
#include "solver/radiosity_elements.h"
#include "solver/radiosity_visibility.h"

namespace isolux {

// Finer shooters near the points (item "near field" in docs/radiosity.md):
// each element cut into steps x steps equal triangles (subPatches of
// solver/ray_visibility.h, in its order), each with its own reflected
// radiosity, e.g. rho (E_dir + E_ind) with E_dir at the sub-triangle's
// centroid, so that a shadow edge across a 1 m element is not spread over
// it. A point within `near` x the element's longest edge of its centroid
// gathers from the sub-triangles; farther points from the element as one
// polygon of their mean radiosity (the kernel varies little across it
// there, and the mean is the better estimate of its flux).
struct GatherChildren {
  int steps = 0;               // 0: no children
  std::vector<Rgb> reflected;  // per element, steps^2 values, W/m^2 per channel
  double near = 1.5;
};

// The near field's second pass (IndirectGather::nearCorrection, item "near
// field, second pass" in docs/radiosity.md). A point a few centimetres from
// another surface (a wall under the ceiling) takes about half its light
// from that surface's strip a few times its distance wide: 86% of the
// ceiling's share, 2.5 cm under it, from the first 18 cm (one piece). A
// piece's one radiosity, from its centroid, misses how the strip changes
// across it: by a room's concave edge both sides darken towards the edge
// (the wall's band above the panels' plane has no direct light, and the
// ceiling by the wall sees mostly that band), and the piece is too bright
// for the points closest to it (the office's window wall 2.5 cm under the
// ceiling +6.7%). Close to a point, a piece is integrated instead over
// sub-triangles halved until each is smaller than `ratio` x its distance
// from the point (at most `depth` halvings), each of the radiosity at its
// centroid from the first pass's fields.
struct NearField {
  double closeness = 1.0;  // pieces closer than this x their longest edge
  double ratio = 2.0;
  int depth = 3;
  // Pieces of a smaller form factor from the point are left as they are.
  double smallest = 0.005;
};

// Far shooters as clusters (the clustering of hierarchical radiosity:
// Smits, Arvo and Greenberg 1994; Sillion 1995; here in the final gather,
// as Barnes and Hut group far bodies). Each surface's elements with light
// form a binary tree (split at the median centroid along the longest
// side). A point takes a node of at least 4 elements whole when its
// bounding sphere (radius r) lies wholly in front of the point's plane,
// r < opening x d at distance d from the node's power-weighted centroid
// c, and no element of it is near enough for its pieces: its power P =
// sum_j B_j A_j times the kernel K(p) = cos cos / (pi |p - x|^2) expanded
// to second order about c (the first order cancels there), P (K(c) +
// tr(H M) / 2), H the Hessian of K in p and M the power-weighted second
// moment of the area about c; times the visible fraction at the point of
// its two halves' representatives (the element nearest each half's
// centroid), weighted by the halves' power. Where those two differ by
// more than 0.1 a shadow's edge crosses the node, and its halves are
// taken apart. The kernel's error is fourth order in r / d (a disc under
// the point: (r/d)^4); the visibility's is not bounded (an occluder seen
// by neither representative is missed), which the opening keeps narrow.
// opening 0: every element, as they are (bitwise the unclustered gather).
struct GatherClusters {
  double opening = 0;
};

// The radiosity (W/m^2 per channel) at points of the surfaces, e.g. rho
// (E_dir + E_ind) with E_ind from the first pass's fields.
using FineRadiosity =
    std::function<std::vector<Rgb>(std::span<const Vec3d> points, std::span<const int> surfaces)>;

class IndirectGather {
 public:
  // `reflected`: per element of `mesh`, its reflected radiosity B_j (W/m^2
  // per channel); with `children`, the pieces' means are used instead
  // (and the pieces near each point). Keeps references to the mesh,
  // `reflected` and the visibility.
  // With `clusters`, far nodes of elements are taken whole (GatherClusters).
  IndirectGather(const ElementMesh& mesh, std::span<const Rgb> reflected,
                 const ElementVisibility& visibility, GatherChildren children = {},
                 GatherClusters clusters = {});

  // E_ind (W/m^2 per channel) at each point, which lies on surface
  // `surfaces[k]` of the mesh and faces along its normal. One shot per
  // element with light (set up in parallel at the first call, kept for the
  // later ones), received by the points in parallel (TBB) in batches of
  // shooters; each point adds the elements in index order (an element near
  // it as its pieces, in their order), so the result does not depend on
  // the thread count. Counts the points (gathered()). Not to be called
  // from two threads at once.
  std::vector<Rgb> at(std::span<const Vec3d> points, std::span<const int> surfaces) const;

  // What E_ind at each point gains when the pieces of other surfaces
  // close to it (NearField) are integrated finely, each sub-triangle of
  // the radiosity `fine` gives at its centroid, instead of as one of its
  // piece's radiosity: per close piece q of shooter j, V_q (sum over its
  // sub-triangles t of B_t G_t - B_q G_q) / pi, with G the exact kernel
  // unoccluded (it adds up over the sub-triangles: B_t = B_q gives 0) and
  // V_q = the piece's visible factor over its unoccluded one at the point
  // (the piece's shadow rays). Zero without children. `fine` is called once,
  // with each sub-triangle once. Deterministic; not counted in gathered().
  std::vector<Rgb> nearCorrection(std::span<const Vec3d> points, std::span<const int> surfaces,
                                  const FineRadiosity& fine, const NearField& near = {}) const;

  std::size_t gathered() const { return gathered_; }
  // Called by at() after each batch of shooters with the points gathered
  // so far, counting the call's own in proportion to its shooters done
  // (for progress reports of the final gather); empty for none.
  void setProgress(std::function<void(double points)> progress) { progress_ = std::move(progress); }
  // The elements with light: the factors each point costs.
  std::size_t shooters() const { return shooters_.size(); }
  // Factors evaluated by at() (elements, pieces and clusters' representatives),
  // and of those, the clusters taken whole.
  std::size_t factors() const { return factors_; }
  std::size_t clustersTaken() const { return clustersTaken_; }
  bool clustered() const { return clusters_.opening > 0; }

 private:
  const ElementMesh& mesh_;
  std::span<const Rgb> reflected_;
  const ElementVisibility& visibility_;
  std::vector<std::size_t> shooters_;  // the elements with light
  GatherChildren children_;
  std::vector<Rgb> means_;     // with children: per element, their mean
  std::vector<double> reach_;  // with children: per element, the near distance squared, m^2
  mutable std::size_t gathered_ = 0;
  mutable std::size_t factors_ = 0, clustersTaken_ = 0;
  // The clusters (GatherClusters): the nodes of every surface's tree, each
  // surface's root (-1: no shooter), and the shooters (indices into
  // shooters_) in tree order, each node a range of them.
  struct Cluster {
    Vec3d centre;       // power-weighted centroid, m
    double radius = 0;  // of a sphere about centre holding every corner, m
    double reach = 0;   // the largest near distance of its elements (children), m
    Rgb power;          // sum of B_j A_j, W per channel
    // The power-weighted second moment of the area about the centre, per
    // watt (m^2, symmetric: xx, yy, zz, xy, xz, yz), for the kernel's
    // second-order term.
    std::array<double, 6> moment{};
    std::size_t representative = 0;  // a shooter (index into shooters_)
    std::uint32_t begin = 0, end = 0;
    std::int32_t left = -1, right = -1;
  };
  GatherClusters clusters_;
  std::vector<Cluster> nodes_;
  std::vector<std::int32_t> roots_;
  std::vector<std::uint32_t> treeOrder_;
  std::int32_t buildCluster(std::uint32_t begin, std::uint32_t end);
  static double clusterKernel(const Cluster& node, const Vec3d& r, const Vec3d& nx, double a,
                              double b);
  // For each point, the shooters to evaluate one by one (sorted), its
  // clusters' light added to out.
  void clusterCut(std::span<const Vec3d> points, std::span<const int> surfaces, std::span<Rgb> out,
                  std::vector<std::vector<std::uint32_t>>& leaves) const;
  void gatherBlock(std::span<const Vec3d> points, std::span<const int> surfaces, std::span<Rgb> out,
                   const std::vector<std::vector<std::uint32_t>>* leaves, double before,
                   double total) const;
  std::function<void(double)> progress_;
  // Per shooter, its shot (prepared for every surface at the first call).
  mutable std::vector<std::unique_ptr<ShotVisibility>> shots_;
  // Per pair of surfaces (s, p), at s * surfaceCount + p: 1 when every
  // shooter on s hides p (ShotVisibility::hides), so p's points skip s.
  mutable std::vector<char> hiddenFrom_;
  void prepare() const;
  mutable std::once_flag prepared_;
};

}  // namespace isolux
