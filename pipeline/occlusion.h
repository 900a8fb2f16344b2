// The occlusion rule shared by the commands that evaluate direct light.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/error.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "solver/direct_light.h"
#include "solver/monte_carlo.h"
#include "solver/path_tracer.h"

namespace isolux {

// Direct light with exact visibility over the scene: every polygon surface
// (emitters included: a lamp's back blocks the light of another) is an
// occluder with the surface's index as its id. A non-emitting disc is
// refused (InputError naming it): backprojection needs polygons. Disc
// emitters do not block other emitters' light (docs/cli.md).
// `emitterSurfaces` receives the scene index of each emitter.
DirectLight directLightOf(const Scene& scene, std::vector<int>* emitterSurfaces = nullptr);

// The direct irradiance at each point (unit front normals), summed over the
// scene's emitters in their order, as `isolux irradiance` computes it:
// each emitter's exact closed form with `unoccluded` (the user's word that
// nothing blocks light), else each point seeing exactly the visible part
// of each emitter (directLightOf; InputErrors as withSceneErrors below).
// The scene's luminaires are not included (luminaireIrradiances below).
std::vector<double> sceneIrradiance(const Scene& scene, std::span<const Vec3d> positions,
                                    std::span<const Vec3d> normals, bool unoccluded);

// The direct light of each of the scene's luminaires (tabulated
// photometry) at each point, out[luminaire][point], each within `settings`'
// bound (sampling/luminaire.h; a point whose bound did not converge has
// `converged` false): with `unoccluded` the kernel alone, else past every
// polygon surface as sceneIrradiance's emitters are (solver/
// luminaire_light.h: the visible part of the opening by backprojection, a
// point opening's hard shadow), InputErrors as directLightOf's, and one
// naming the luminaire for a point it lights edge-on past an occluder.
std::vector<std::vector<LuminaireIrradiance>> luminaireIrradiances(
    const Scene& scene, std::span<const Vec3d> positions, std::span<const Vec3d> normals,
    const LuminaireSettings& settings, bool unoccluded);

// What `isolux irradiance` (and the library's irradiance) reports at
// points: sceneIrradiance plus the light of every luminaire
// (luminaireIrradiances with `tolerance` and `floor`, at most
// kPointLuminaireCells cells of an opening per point), added luminaire by
// luminaire. `unbounded` is the first point, luminaire by luminaire, whose
// bound did not converge (the caller refuses it, naming the point its way).
inline constexpr std::size_t kPointLuminaireCells = 1000000;
struct PointIrradiance {
  std::vector<double> values;  // W/m^2 (lx)
  struct Unbounded {
    std::size_t luminaire = 0, point = 0, cells = 0;
  };
  std::optional<Unbounded> unbounded;
};
PointIrradiance pointIrradiance(const Scene& scene, std::span<const Vec3d> positions,
                                std::span<const Vec3d> normals, bool unoccluded, double tolerance,
                                double floor);

// The cylindrical irradiance at each point (EN 12464-1's cylindrical
// illuminance for a photometric scene): the mean of the direct irradiance
// on the planes through the point that contain its axis (`axes`, unit; the
// vertical (0, 0, 1) for the standard's vertical cylinder), i.e. over the
// surface of a vanishingly small cylinder about that axis. Each plane's
// irradiance is sceneIrradiance's (exact, with visibility unless
// `unoccluded`); the mean over the planes' directions is a composite
// Gauss-Legendre rule, computed with 24 and 48 panels of 8 nodes:
// `estimatedError` is the difference of the two (the function is
// continuously differentiable, with kinks in its second derivative where
// a plane's horizon crosses an emitter's vertex).
struct CylindricalIrradiance {
  double value = 0;           // the 48-panel mean
  double estimatedError = 0;  // |48-panel - 24-panel|
};
std::vector<CylindricalIrradiance> cylindricalIrradiance(const Scene& scene,
                                                         std::span<const Vec3d> positions,
                                                         std::span<const Vec3d> axes,
                                                         bool unoccluded);

// The semi-cylindrical irradiance at each point (EN 12464-1 and EN 13201's
// semi-cylindrical illuminance, E_sc, for a vertical axis): the mean of the
// direct irradiance over the curved half of a vanishingly small cylinder
// about the point's axis whose flat face is turned away from `facing`,
// i.e. over the planes containing the axis whose normals lie within 90
// degrees of the facing direction (`facing` taken perpendicular to each
// axis; any length). Computed as cylindricalIrradiance is, over the half
// turn with the same panel width (24 and 12 panels of 8 nodes). For a
// point source of intensity I at distance d seen at elevation e from the
// axis's normal plane and azimuth a from the facing direction it is
// I cos e (1 + cos a) / (pi d^2).
std::vector<CylindricalIrradiance> semiCylindricalIrradiance(const Scene& scene,
                                                             std::span<const Vec3d> positions,
                                                             std::span<const Vec3d> axes,
                                                             const Vec3d& facing, bool unoccluded);
// The unit facing direction perpendicular to `axis` (unit) that `facing`
// gives; none when facing is (within 1e-6) parallel to the axis.
std::optional<Vec3d> semiCylinderFacing(const Vec3d& axis, const Vec3d& facing);

// The Monte Carlo reference over the scene (solver/monte_carlo.h): every
// emitter sampled (discs exactly), every surface a blocker, emitters
// included. A disc, which shadow rays cannot hit as such, blocks light as a
// regular 256-gon of the disc's area (an approximation for blocking only).
MonteCarloDirect monteCarloOf(const Scene& scene);

// The path tracer over the scene (solver/path_tracer.h): every surface a
// polygon that paths hit and shadow rays are blocked by (a disc as the
// 256-gon above), with its reflectance per channel; every emitter sampled
// (discs exactly) with its emission per channel, and every luminaire's
// opening (its light grey, lx in every channel).
PathTracer pathTracerOf(const Scene& scene);

// Structured sampling along a segment assumes the segment is in full light
// of every emitter (seed Sec. 3). Throws InputError naming the first
// surface that may block light between an emitter and the segment (an
// occluder in their shaft; surfaces whose plane holds the segment are seen
// edge-on and block nothing).
void refuseShadowedSegment(const Scene& scene, const Vec3d& from, const Vec3d& to);

// Runs `body`; an UnsupportedOcclusion it throws becomes an InputError
// naming the scene and the disc emitter.
template <class Body>
auto withSceneErrors(const Scene& scene, const std::vector<int>& emitterSurfaces, Body&& body) {
  try {
    return body();
  } catch (const UnsupportedOcclusion& e) {
    const std::size_t i =
        static_cast<std::size_t>(emitterSurfaces[static_cast<std::size_t>(e.emitter)]);
    throw InputError(scene.path, surfacePlace(scene.surfaces[i], i), e.what());
  }
}

// True when no surface can block light between two others: every surface
// (emitters included) lies in front of every other's plane
// (solver/enclosure.h). Then `isolux solve` needs no visibility at all.
bool isConvexEnclosure(const Scene& scene);
// The same with the receivers that will be solved: those that block
// nothing (calculation surfaces, not in the scene's surfaces) must also lie
// in front of every surface's plane, or something could stand between them
// and an emitter (solver/enclosure.h).
bool isConvexEnclosure(const Scene& scene, std::span<const Receiver> receivers);

}  // namespace isolux
