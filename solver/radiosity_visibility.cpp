#include "solver/radiosity_visibility.h"

#include <array>
#include <vector>

#include "meshing/backprojection.h"
#include "sampling/irradiance.h"
#include "solver/enclosure.h"
#include "solver/ray_visibility.h"
#include "solver/shot_occluders.h"

namespace isolux {

namespace {

class UnoccludedShot final : public ShotVisibility {
 public:
  UnoccludedShot(const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh)
      : ShotVisibility(mesh), shooter_(shooter), surface_(shooterSurface) {}
  double factorAt(const ReceivingPoint& r) const override {
    if (r.surface == surface_) return 0;
    return polygonFactor(shooter_.vertices, shooter_.normal, r.point, r.normal);
  }

 private:
  const PolygonEmitter shooter_;  // a copy: the caller's may be a temporary
  int surface_;
};

class BackprojectedShot final : public ShotVisibility {
 public:
  BackprojectedShot(const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh,
                    const SceneCulling& culling, std::span<const char> receivers)
      : ShotVisibility(mesh),
        shooter_(shooter),
        surface_(shooterSurface),
        near_(shooter, shooterSurface, mesh, culling, receivers) {}

  double factorAt(const ReceivingPoint& r) const override {
    if (r.surface == surface_ || near_.hidden(static_cast<std::size_t>(r.surface))) return 0;
    const double unblocked = polygonFactor(shooter_.vertices, shooter_.normal, r.point, r.normal);
    if (unblocked == 0 || near_.ofSurface(static_cast<std::size_t>(r.surface)).empty())
      return unblocked;
    const std::vector<int> closer = near_.ofReceiver(r);
    if (closer.empty()) return unblocked;
    return occludedFactor(shooter_, r.point, r.normal, near_.occluders(), closer).factor;
  }
  bool hides(std::size_t surface) const override { return near_.hidden(surface); }

 private:
  const PolygonEmitter shooter_;  // a copy: the caller's may be a temporary
  int surface_;
  ShotOccluders near_;
};

}  // namespace

double ShotVisibility::factor(std::size_t element) const {
  const RadiosityElement& e = mesh_.elements[element];
  const std::array<Vec3d, 3> corners = mesh_.corners(e);
  return factorAt({e.centroid, e.normal, e.surface, corners});
}

std::unique_ptr<ShotVisibility> UnoccludedVisibility::shot(const PolygonEmitter& shooter,
                                                           int shooterSurface,
                                                           const ElementMesh& mesh,
                                                           std::span<const char>) const {
  return std::make_unique<UnoccludedShot>(shooter, shooterSurface, mesh);
}

BackprojectionVisibility::BackprojectionVisibility(std::span<const RadiositySurface> surfaces)
    : culling_(std::make_unique<const SceneCulling>(surfaces)) {}

BackprojectionVisibility::~BackprojectionVisibility() = default;

std::unique_ptr<ShotVisibility> BackprojectionVisibility::shot(
    const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh,
    std::span<const char> receivers) const {
  return std::make_unique<BackprojectedShot>(shooter, shooterSurface, mesh, *culling_, receivers);
}

std::shared_ptr<const ElementVisibility> chooseVisibility(
    std::span<const RadiositySurface> surfaces, int subdivisions) {
  // Surfaces that block nothing (RadiositySurface::blocks) are no blockers,
  // but must lie in front of every blocker.
  std::vector<PlanarSurface> blockers, nonBlocking;
  for (const RadiositySurface& s : surfaces)
    (s.blocks ? blockers : nonBlocking).push_back(PlanarSurface::polygon(s.outer));
  const bool unoccluded = mutuallyUnoccluded(blockers, nonBlocking);
  if (unoccluded) return std::make_shared<UnoccludedVisibility>();
  return std::make_shared<RayVisibility>(surfaces, subdivisions);
}

}  // namespace isolux
