#include "solver/ray_visibility.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>

#include "core/error.h"
#include "core/triangulate.h"
#include "meshing/backprojection.h"
#include "sampling/irradiance.h"
#include "solver/shadow_segment.h"
#include "solver/shot_occluders.h"

namespace isolux {

namespace {

// The rays RayScene::occluded traces in the calling thread (its block).
constexpr std::size_t kOneBlock = 256;

struct Scratch {
  std::vector<ShadowRay> segments;
  std::vector<std::size_t> patchOf;  // the sub-patch of each segment
  std::vector<std::uint8_t> blocked;
};

class RayShot final : public ShotVisibility {
 public:
  RayShot(const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh,
          const SceneCulling& culling, const RayScene& rays, double tolerance, int subdivisions,
          RayVisibility::Partial partial, std::span<const char> receivers)
      : ShotVisibility(mesh),
        shooter_(shooter),
        surface_(shooterSurface),
        near_(std::make_shared<const ShotOccluders>(shooter, shooterSurface, mesh, culling,
                                                    receivers)),
        rays_(rays),
        tolerance_(tolerance),
        partial_(partial),
        subdivisions_(subdivisions),
        patches_(subPatches(shooter.vertices, subdivisions)) {
    for (const SubPatch& p : patches_)
      centroids_.push_back((p[0] + p[1] + p[2]) / 3.0);
  }
  // A piece of `parent`'s shooter, sharing its culling.
  RayShot(const RayShot& parent, const PolygonEmitter& piece, int subdivisions)
      : ShotVisibility(parent.mesh_),
        shooter_(piece),
        surface_(parent.surface_),
        near_(parent.near_),
        rays_(parent.rays_),
        tolerance_(parent.tolerance_),
        partial_(parent.partial_),
        subdivisions_(subdivisions),
        patches_(subPatches(piece.vertices, subdivisions)) {
    for (const SubPatch& p : patches_)
      centroids_.push_back((p[0] + p[1] + p[2]) / 3.0);
  }

  std::unique_ptr<ShotVisibility> part(const PolygonEmitter& piece) const override {
    return std::make_unique<RayShot>(*this, piece, subdivisions_);
  }

  bool hides(std::size_t surface) const override { return near_->hidden(surface); }

  double factorAt(const ReceivingPoint& e) const override {
    if (e.surface == surface_ || near_->hidden(static_cast<std::size_t>(e.surface))) return 0;
    const double unblocked = polygonFactor(shooter_.vertices, shooter_.normal, e.point, e.normal);
    if (unblocked == 0 || near_->ofSurface(static_cast<std::size_t>(e.surface)).empty())
      return unblocked;
    // The box cull, not the receiver's shaft: 28% less time in the Cornell
    // box, and the rays settle what the box lets through.
    if (!near_->mayBlock(e)) return unblocked;

    // One ray per sub-patch whose centroid is in front of both planes; the
    // others send (nearly) no light and count as free. Per-thread scratch,
    // no allocation per element: safe while the rays fit in one of
    // RayScene's blocks, which it traces in this thread, without a TBB
    // task (a nested parallel region could run another element's factor
    // on this thread meanwhile); a larger shooter gets its own buffers.
    thread_local Scratch shared;
    Scratch own;
    Scratch& scratch = centroids_.size() <= kOneBlock ? shared : own;
    std::vector<ShadowRay>& segments = scratch.segments;
    std::vector<std::size_t>& patchOf = scratch.patchOf;
    std::vector<std::uint8_t>& blocked = scratch.blocked;
    segments.clear();
    patchOf.clear();
    for (std::size_t k = 0; k < centroids_.size(); ++k) {
      const Vec3d d = centroids_[k] - e.point;
      const double r = length(d);
      const double cosX = dot(e.normal, d) / r, cosY = -dot(shooter_.normal, d) / r;
      if (!(cosX > 0 && cosY > 0)) continue;
      segments.push_back(cutShadowSegment(e.point, centroids_[k], cosX, cosY, tolerance_));
      patchOf.push_back(k);
    }
    blocked.assign(segments.size(), 0);
    rays_.occluded(segments, blocked, {}, 0.0, true);  // one origin: coherent
    const auto hidden = static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), 1));
    if (hidden == 0) return unblocked;

    switch (partial_) {
      case RayVisibility::Partial::kVisibleFraction:
        return unblocked * static_cast<double>(centroids_.size() - hidden) /
               static_cast<double>(centroids_.size());
      case RayVisibility::Partial::kBackprojection:
        return occludedFactor(shooter_, e.point, e.normal, near_->occluders(), near_->ofReceiver(e))
            .factor;
      case RayVisibility::Partial::kSubPatches:
        break;
    }
    // Integrate the smaller set: the free sub-patches, or the whole minus
    // the hidden ones.
    const bool fewHidden = 2 * hidden < centroids_.size();
    double sum = 0;
    std::size_t ray = 0;
    for (std::size_t k = 0; k < patches_.size(); ++k) {
      const bool isHidden = ray < patchOf.size() && patchOf[ray] == k && blocked[ray++] != 0;
      if (isHidden == fewHidden)
        sum += polygonFactor(patches_[k], shooter_.normal, e.point, e.normal);
    }
    return fewHidden ? std::max(0.0, unblocked - sum) : sum;
  }

 private:
  const PolygonEmitter shooter_;  // a copy: the caller's may be a temporary
  int surface_;
  // Shared with the shot's pieces (part()).
  std::shared_ptr<const ShotOccluders> near_;
  const RayScene& rays_;
  double tolerance_;
  RayVisibility::Partial partial_;
  int subdivisions_;
  std::vector<SubPatch> patches_;
  std::vector<Vec3d> centroids_;
};

RayScene rayScene(std::span<const RadiositySurface> surfaces) {
  std::vector<RayPolygon> polygons;
  for (const RadiositySurface& s : surfaces)
    if (s.blocks) polygons.push_back({s.outer, s.holes});
  return RayScene(polygons);
}

}  // namespace

std::vector<SubPatch> subPatches(std::span<const Vec3d> polygon, int k) {
  std::vector<SubPatch> out;
  for (const Triangle& t : triangulatePolygon(polygon)) {
    const Vec3d a = polygon[static_cast<std::size_t>(t[0])];
    const Vec3d u = (polygon[static_cast<std::size_t>(t[1])] - a) / static_cast<double>(k);
    const Vec3d v = (polygon[static_cast<std::size_t>(t[2])] - a) / static_cast<double>(k);
    auto at = [&](int i, int j) {
      return a + static_cast<double>(i) * u + static_cast<double>(j) * v;
    };
    for (int i = 0; i < k; ++i)
      for (int j = 0; i + j < k; ++j) {
        out.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < k) out.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  return out;
}

RayVisibility::RayVisibility(std::span<const RadiositySurface> surfaces, int subdivisions,
                             Partial partial)
    : culling_(std::make_unique<const SceneCulling>(surfaces)),
      rays_(rayScene(surfaces)),
      subdivisions_(subdivisions),
      partial_(partial) {
  ISOLUX_CHECK_GE(subdivisions, 1);
  double scale = 0;
  for (const RadiositySurface& s : surfaces)
    for (const Vec3d& p : s.outer)
      scale = std::max(scale, maxAbsComponent(p));
  tolerance_ = shadowPlaneTolerance(scale);
}

std::unique_ptr<ShotVisibility> RayVisibility::shot(const PolygonEmitter& shooter,
                                                    int shooterSurface, const ElementMesh& mesh,
                                                    std::span<const char> receivers) const {
  return std::make_unique<RayShot>(shooter, shooterSurface, mesh, *culling_, rays_, tolerance_,
                                   subdivisions_, partial_, receivers);
}

RayVisibility::~RayVisibility() = default;

}  // namespace isolux
