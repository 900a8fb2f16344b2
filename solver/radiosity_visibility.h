// Visibility between a shooting polygon and the receiving elements of a
// radiosity solution, behind one small interface so that the strategy can
// be swapped (the bare kernel, exact backprojection, shadow rays in
// solver/ray_visibility.h) without touching the solver.
//
// A strategy answers, for one shot, the geometric factor G = pi F of the
// visible part of the shooter at each receiving element's centroid
// (sampling/irradiance.h: G is E / L, pi times the differential-area to
// polygon form factor; exact for the differential area at the centroid).
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>

#include "sampling/emitter.h"
#include "solver/radiosity_elements.h"

namespace isolux {

struct SceneCulling;

// Where a shot's light is received: an element's centroid (the solve), or
// a point of the final gather (solver/indirect_gather.h), on surface
// `surface` with its unit front normal. `extent` is the receiver's outline
// for culling occluders (the element's corners; a gather point alone).
struct ReceivingPoint {
  Vec3d point, normal;
  int surface = 0;
  std::span<const Vec3d> extent;
};

// One shot's visibility: factor(i) for every receiving element i, and
// factorAt any receiving point, safe to call concurrently (the solver calls
// them from TBB tasks).
class ShotVisibility {
 public:
  explicit ShotVisibility(const ElementMesh& mesh) : mesh_(mesh) {}
  virtual ~ShotVisibility() = default;
  // G (dimensionless) of the shooter's visible part at element i's centroid
  // and normal; 0 for elements behind the shooter or on its plane.
  double factor(std::size_t element) const;
  // The same at any point of a receiving surface; 0 on the shooter's own
  // surface.
  virtual double factorAt(const ReceivingPoint& receiver) const = 0;
  // True when the strategy knows that no point of `surface` receives
  // anything from this shot (one wall separates them: solver/
  // shot_occluders.h); false says nothing.
  virtual bool hides(std::size_t surface) const {
    (void)surface;
    return false;
  }
  // The shot of `piece`, a polygon inside this shot's shooter (on its plane,
  // e.g. a sub-triangle of an element), reusing this shot's culling where
  // the strategy can (the shooter's candidates are a superset of the
  // piece's); null when it cannot (then ask ElementVisibility::shot). The
  // result may keep references into this shot: it must not outlive it.
  virtual std::unique_ptr<ShotVisibility> part(const PolygonEmitter& piece) const {
    (void)piece;
    return nullptr;
  }

 protected:
  const ElementMesh& mesh_;
};

class ElementVisibility {
 public:
  virtual ~ElementVisibility() = default;
  // Prepares the shot of `shooter` (a uniform polygon, radiance ignored) lying
  // on surface `shooterSurface` of the mesh: nothing on that surface receives
  // from it. `receivers`, when not empty, says (one flag per surface) which
  // surfaces will be asked for factors: the others are not prepared (the
  // final gather's later rounds touch a few). The result keeps a copy of
  // the shooter; the mesh must outlive it.
  virtual std::unique_ptr<ShotVisibility> shot(const PolygonEmitter& shooter, int shooterSurface,
                                               const ElementMesh& mesh,
                                               std::span<const char> receivers = {}) const = 0;
  // How reports name the strategy: "enclosure", "backprojection" or "rays".
  virtual std::string_view name() const = 0;
};

// Nothing blocks: G is the exact kernel itself. Right when the surfaces form
// a convex enclosure (solver/enclosure.h), where no surface can block light
// between two others.
class UnoccludedVisibility final : public ElementVisibility {
 public:
  std::unique_ptr<ShotVisibility> shot(const PolygonEmitter& shooter, int shooterSurface,
                                       const ElementMesh& mesh,
                                       std::span<const char> receivers = {}) const override;
  std::string_view name() const override { return "enclosure"; }
};

// Exact visibility by backprojection (meshing/backprojection.h): every
// surface blocks (occluder id = surface index). Per shot, the occluders in
// the shaft (meshing/shaft.h) of the shooter and each receiving surface are
// found once (a surface one of them separates from the shooter gets 0); a
// receiving surface with none gets the plain kernel, the others are
// filtered again with the shaft of the shooter and the element before
// backprojection at its centroid.
class BackprojectionVisibility final : public ElementVisibility {
 public:
  explicit BackprojectionVisibility(std::span<const RadiositySurface> surfaces);
  ~BackprojectionVisibility() override;
  std::unique_ptr<ShotVisibility> shot(const PolygonEmitter& shooter, int shooterSurface,
                                       const ElementMesh& mesh,
                                       std::span<const char> receivers = {}) const override;
  std::string_view name() const override { return "backprojection"; }

 private:
  std::unique_ptr<const SceneCulling> culling_;  // solver/shot_occluders.h
};

// UnoccludedVisibility when the surfaces pass the convex-enclosure test
// (solver/enclosure.h mutuallyUnoccluded), RayVisibility
// (solver/ray_visibility.h, `subdivisions` x `subdivisions` sub-patches per
// shooter triangle) otherwise.
std::shared_ptr<const ElementVisibility> chooseVisibility(
    std::span<const RadiositySurface> surfaces, int subdivisions = 4);

}  // namespace isolux
