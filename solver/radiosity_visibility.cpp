#include "solver/radiosity_visibility.h"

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
      : shooter_(shooter), surface_(shooterSurface), mesh_(mesh) {}
  double factor(std::size_t i) const override {
    const RadiosityElement& e = mesh_.elements[i];
    if (e.surface == surface_) return 0;
    return polygonFactor(shooter_.vertices, shooter_.normal, e.centroid, e.normal);
  }

 private:
  const PolygonEmitter shooter_;  // a copy: the caller's may be a temporary
  int surface_;
  const ElementMesh& mesh_;
};

class BackprojectedShot final : public ShotVisibility {
 public:
  BackprojectedShot(const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh,
                    const OccluderSet& occluders, std::span<const std::vector<Vec3d>> outlines)
      : shooter_(shooter),
        surface_(shooterSurface),
        mesh_(mesh),
        near_(shooter, shooterSurface, mesh, occluders, outlines) {}

  double factor(std::size_t i) const override {
    const RadiosityElement& e = mesh_.elements[i];
    if (e.surface == surface_) return 0;
    const double unblocked =
        polygonFactor(shooter_.vertices, shooter_.normal, e.centroid, e.normal);
    if (unblocked == 0 || near_.ofSurface(static_cast<std::size_t>(e.surface)).empty())
      return unblocked;
    const std::vector<int> closer = near_.ofElement(e);
    if (closer.empty()) return unblocked;
    return occludedFactor(shooter_, e.centroid, e.normal, near_.occluders(), closer).factor;
  }

 private:
  const PolygonEmitter shooter_;  // a copy: the caller's may be a temporary
  int surface_;
  const ElementMesh& mesh_;
  ShotOccluders near_;
};

}  // namespace

std::unique_ptr<ShotVisibility> UnoccludedVisibility::shot(const PolygonEmitter& shooter,
                                                           int shooterSurface,
                                                           const ElementMesh& mesh) const {
  return std::make_unique<UnoccludedShot>(shooter, shooterSurface, mesh);
}

BackprojectionVisibility::BackprojectionVisibility(std::span<const RadiositySurface> surfaces)
    : occluders_(radiosityOccluders(surfaces)) {
  for (const RadiositySurface& s : surfaces)
    outlines_.push_back(s.outer);
}

std::unique_ptr<ShotVisibility> BackprojectionVisibility::shot(const PolygonEmitter& shooter,
                                                               int shooterSurface,
                                                               const ElementMesh& mesh) const {
  return std::make_unique<BackprojectedShot>(shooter, shooterSurface, mesh, occluders_, outlines_);
}

std::shared_ptr<const ElementVisibility> chooseVisibility(
    std::span<const RadiositySurface> surfaces) {
  std::vector<PlanarSurface> planar;
  for (const RadiositySurface& s : surfaces)
    planar.push_back(PlanarSurface::polygon(s.outer));
  if (mutuallyUnoccluded(planar)) return std::make_shared<UnoccludedVisibility>();
  return std::make_shared<RayVisibility>(surfaces);
}

}  // namespace isolux
