// Visibility for interreflection by shadow rays (Embree, solver/ray_scene.h)
// behind the ElementVisibility interface (solver/radiosity_visibility.h):
// the fast strategy for scenes that are not convex enclosures. Error and
// cost measured against exact backprojection in docs/radiosity.md and
// BENCHMARKS.md.
//
// Per shot, the occluders in the shaft of the shooter and each receiving
// surface are found once, and culled again by box and plane for each
// element (solver/shot_occluders.h); an element with none gets the exact
// kernel.
// For the others the shooter is cut into sub-patches (its triangles, each
// cut into k x k equal triangles, the same for every receiver: the result is
// deterministic and independent of the thread count), and one shadow ray
// goes from the element's centroid to each sub-patch's centroid (cut at
// both ends, solver/shadow_segment.h). When no ray is blocked, G is the
// exact kernel; otherwise, by `partial`:
//  - kSubPatches (the default): the exact kernel of the sub-patches whose
//    ray is free (computed as the whole shooter's minus the blocked ones'
//    when fewer are blocked). Exact when each sub-patch is wholly visible
//    or wholly hidden; the error is at most the kernel of the sub-patches
//    that are partly hidden, and an occluder that passes between all the
//    rays is missed.
//  - kVisibleFraction: the exact kernel times the fraction of free rays
//    (the sub-patches' kernels not weighed).
//  - kBackprojection: exact backprojection (meshing/backprojection.h) past
//    the element's candidates: exact wherever a ray is blocked.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "solver/radiosity_visibility.h"
#include "solver/ray_scene.h"

namespace isolux {

struct SceneCulling;

// A shooter's sub-patches for shadow rays: the polygon's triangles
// (core/triangulate.h), each cut into k x k equal triangles (k >= 1; the
// order of radiosity_elements.h: rows of upright triangles, the inverted
// ones between them), counter-clockwise like the polygon. Also used by the
// element baseline's direct light (solver/element_direct.h).
using SubPatch = std::array<Vec3d, 3>;
std::vector<SubPatch> subPatches(std::span<const Vec3d> polygon, int k);

class RayVisibility final : public ElementVisibility {
 public:
  enum class Partial { kSubPatches, kVisibleFraction, kBackprojection };

  // Every surface blocks (holes are openings). `subdivisions` is k >= 1:
  // k^2 sub-patches (rays) per triangle of the shooter (an element is one
  // triangle). Builds the Embree scene once.
  explicit RayVisibility(std::span<const RadiositySurface> surfaces, int subdivisions = 4,
                         Partial partial = Partial::kSubPatches);
  ~RayVisibility() override;

  std::unique_ptr<ShotVisibility> shot(const PolygonEmitter& shooter, int shooterSurface,
                                       const ElementMesh& mesh,
                                       std::span<const char> receivers = {}) const override;
  std::string_view name() const override { return "rays"; }

 private:
  std::unique_ptr<const SceneCulling> culling_;  // solver/shot_occluders.h
  RayScene rays_;
  double tolerance_ = 0;  // m, how far off an end's plane a ray must be (shadowPlaneTolerance)
  int subdivisions_;
  Partial partial_;
};

}  // namespace isolux
