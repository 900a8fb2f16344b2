// The occlusion rule and the scene-level direct light (pipeline/occlusion.h).
#include "pipeline/occlusion.h"

#include <array>

#include <cmath>
#include <numbers>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "core/quadrature.h"
#include "core/vecmath.h"
#include "sampling/irradiance.h"
#include "solver/enclosure.h"
#include "solver/luminaire_light.h"

namespace isolux {

DirectLight directLightOf(const Scene& scene, std::vector<int>* emitterSurfaces) {
  std::vector<Occluder> occluders;
  std::vector<int> emitterIds;
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const Surface& s = scene.surfaces[i];
    if (s.isEmitter()) emitterIds.push_back(static_cast<int>(i));
    if (!s.disc) {
      occluders.push_back({s.vertices, static_cast<int>(i)});
    } else if (!s.isEmitter()) {
      throw InputError(scene.path, surfacePlace(s, i),
                       "is a disc that does not emit: it could block light, and exact visibility "
                       "needs polygons; give it as a polygon, or pass --unoccluded if it blocks "
                       "nothing");
    }
  }
  if (emitterSurfaces) *emitterSurfaces = emitterIds;
  return DirectLight(scene.emitters(), std::move(emitterIds), OccluderSet(std::move(occluders)));
}

MonteCarloDirect monteCarloOf(const Scene& scene) {
  std::vector<std::vector<Vec3d>> blockers;
  blockers.reserve(scene.surfaces.size());
  for (const Surface& s : scene.surfaces)
    blockers.push_back(s.disc ? discPolygon(s.disc->center, s.disc->normal, s.disc->radius)
                              : s.vertices);
  return MonteCarloDirect(scene.emitters(), blockers);
}

PathTracer pathTracerOf(const Scene& scene) {
  std::vector<PathSurface> surfaces;
  surfaces.reserve(scene.surfaces.size());
  for (const Surface& s : scene.surfaces)
    surfaces.push_back(
        {s.disc ? discPolygon(s.disc->center, s.disc->normal, s.disc->radius) : s.vertices,
         s.reflectance});
  const std::vector<Emitter> shapes = scene.emitters();
  const std::vector<Rgb> radiances = scene.emitterRadiances();
  std::vector<PathEmitter> emitters;
  for (std::size_t e = 0; e < shapes.size(); ++e)
    emitters.push_back({shapes[e], radiances[e]});
  std::vector<LuminaireEmitter> luminaires;
  for (const SceneLuminaire& l : scene.luminaires)
    luminaires.push_back(l.emitter());
  return PathTracer(std::move(emitters), surfaces, std::move(luminaires));
}

void refuseShadowedSegment(const Scene& scene, const Vec3d& from, const Vec3d& to) {
  std::vector<int> emitterSurfaces;
  const DirectLight light = directLightOf(scene, &emitterSurfaces);
  const Vec3d ends[] = {from, to};
  const double scale = length(to - from);
  for (std::size_t e = 0; e < light.emitters().size(); ++e) {
    for (int k : light.candidates(static_cast<int>(e), ends)) {
      const Plane& plane = light.occluders().plane(k);
      if (std::abs(plane.signedDistance(from)) <= 1e-10 * scale &&
          std::abs(plane.signedDistance(to)) <= 1e-10 * scale)
        continue;  // holds the segment: edge-on
      const std::size_t blocker =
          static_cast<std::size_t>(light.occluders().occluders()[static_cast<std::size_t>(k)].id);
      const std::size_t lamp = static_cast<std::size_t>(emitterSurfaces[e]);
      throw InputError(scene.path, surfacePlace(scene.surfaces[blocker], blocker),
                       "may block light from " + surfacePlace(scene.surfaces[lamp], lamp) +
                           " to the segment: structured line sampling needs full light (use "
                           "'isolux irradiance' for exact shadowed values, or pass --unoccluded "
                           "if nothing blocks the light)");
    }
  }
}

bool isConvexEnclosure(const Scene& scene) {
  return isConvexEnclosure(scene, {});
}

bool isConvexEnclosure(const Scene& scene, std::span<const Receiver> receivers) {
  std::vector<PlanarSurface> surfaces, nonBlocking;
  surfaces.reserve(scene.surfaces.size());
  for (const Surface& s : scene.surfaces) {
    surfaces.push_back(s.disc ? PlanarSurface::disc(s.disc->center, s.disc->normal, s.disc->radius)
                              : PlanarSurface::polygon(s.vertices));
  }
  for (const Receiver& r : receivers)
    if (!r.blocks) nonBlocking.push_back(PlanarSurface::polygon(r.outer));
  return mutuallyUnoccluded(surfaces, nonBlocking);
}

std::vector<double> sceneIrradiance(const Scene& scene, std::span<const Vec3d> positions,
                                    std::span<const Vec3d> normals, bool unoccluded) {
  ISOLUX_CHECK_EQ(positions.size(), normals.size());
  if (!unoccluded) {
    std::vector<int> emitterSurfaces;
    const DirectLight light = directLightOf(scene, &emitterSurfaces);
    return withSceneErrors(scene, emitterSurfaces,
                           [&] { return light.irradiance(positions, normals); });
  }
  std::vector<double> total(positions.size(), 0.0), one(positions.size());
  EvaluationCounter counter;
  for (const Emitter& emitter : scene.emitters()) {
    irradianceBatch(emitter, positions, normals, one, counter);
    for (std::size_t i = 0; i < total.size(); ++i)
      total[i] += one[i];
  }
  return total;
}

std::vector<std::vector<LuminaireIrradiance>> luminaireIrradiances(
    const Scene& scene, std::span<const Vec3d> positions, std::span<const Vec3d> normals,
    const LuminaireSettings& settings, bool unoccluded) {
  ISOLUX_CHECK_EQ(positions.size(), normals.size());
  std::vector<std::vector<LuminaireIrradiance>> out(scene.luminaires.size());
  if (scene.luminaires.empty()) return out;
  std::optional<DirectLight> light;
  if (!unoccluded) light.emplace(directLightOf(scene));
  for (std::size_t l = 0; l < scene.luminaires.size(); ++l) {
    const LuminaireEmitter luminaire = scene.luminaires[l].emitter();
    out[l].resize(positions.size());
    if (unoccluded) {
      luminaireIrradianceBatch(luminaire, positions, normals, settings, out[l]);
      continue;
    }
    try {
      parallelFor(std::size_t(0), positions.size(), [&](std::size_t i) {
        out[l][i] = occludedLuminaireIrradiance(luminaire, positions[i], normals[i],
                                                light->occluders(), settings, static_cast<int>(l))
                        .light;
      });
    } catch (const UnsupportedOcclusion& e) {
      throw InputError(scene.path, scene.luminaires[l].place, e.what());
    }
  }
  return out;
}

PointIrradiance pointIrradiance(const Scene& scene, std::span<const Vec3d> positions,
                                std::span<const Vec3d> normals, bool unoccluded, double tolerance,
                                double floor) {
  PointIrradiance out;
  out.values = sceneIrradiance(scene, positions, normals, unoccluded);
  LuminaireSettings settings;
  settings.tolerance = tolerance;
  settings.floor = floor;
  settings.maxCells = kPointLuminaireCells;
  const std::vector<std::vector<LuminaireIrradiance>> light =
      luminaireIrradiances(scene, positions, normals, settings, unoccluded);
  for (std::size_t l = 0; l < light.size(); ++l) {
    for (std::size_t i = 0; i < out.values.size(); ++i) {
      const LuminaireIrradiance& one = light[l][i];
      if (!one.converged && !out.unbounded) out.unbounded = {{l, i, one.cells}};
      out.values[i] += one.value;
    }
  }
  return out;
}

namespace {

// The nodes in [0, 2 pi) of `panels` equal panels of the 8-point
// Gauss-Legendre rule, panel by panel.
// The nodes of a composite 8-point Gauss-Legendre rule over [from, from +
// span) in `panels` equal panels.
std::vector<double> panelAngles(int panels, double from, double span) {
  const GaussLegendreRule rule = gaussLegendre(8);
  const double width = span / panels;
  std::vector<double> out;
  for (int p = 0; p < panels; ++p)
    for (std::size_t k = 0; k < rule.nodes.size(); ++k)
      out.push_back(from + width * (p + 0.5 * (rule.nodes[k] + 1)));
  return out;
}

// The mean of the direct irradiance on the planes through each point whose
// normals are cos(phi) u + sin(phi) v (bases[i] = {u, v}, orthonormal) for
// phi over [from, from + span): the composite rule with `fine` panels, its
// difference from half as many the estimated error.
std::vector<CylindricalIrradiance> meanOverNormals(const Scene& scene,
                                                   std::span<const Vec3d> positions,
                                                   std::span<const std::array<Vec3d, 2>> bases,
                                                   double from, double span, int fine,
                                                   bool unoccluded) {
  ISOLUX_CHECK_EQ(positions.size(), bases.size());
  const int coarsePanels = fine / 2;
  const GaussLegendreRule rule = gaussLegendre(8);
  std::vector<double> angles = panelAngles(coarsePanels, from, span);
  const std::vector<double> fineAngles = panelAngles(fine, from, span);
  angles.insert(angles.end(), fineAngles.begin(), fineAngles.end());
  // Every point's planes in one batch: point-major, angle-minor.
  std::vector<Vec3d> points, normals;
  points.reserve(positions.size() * angles.size());
  normals.reserve(points.capacity());
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (double phi : angles) {
      points.push_back(positions[i]);
      normals.push_back(std::cos(phi) * bases[i][0] + std::sin(phi) * bases[i][1]);
    }
  const std::vector<double> e = sceneIrradiance(scene, points, normals, unoccluded);
  std::vector<CylindricalIrradiance> out(positions.size());
  const std::size_t coarseNodes = static_cast<std::size_t>(coarsePanels) * rule.nodes.size();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double* at = e.data() + i * angles.size();
    double coarse = 0, refined = 0;
    for (std::size_t k = 0; k < angles.size(); ++k) {
      const double w = rule.weights[k % rule.weights.size()];
      (k < coarseNodes ? coarse : refined) += w * at[k];
    }
    // Each panel's weights sum to 2: the mean is the sum over 2 x panels.
    coarse /= 2.0 * coarsePanels;
    refined /= 2.0 * fine;
    out[i] = {refined, std::abs(refined - coarse)};
  }
  return out;
}

}  // namespace

std::vector<CylindricalIrradiance> cylindricalIrradiance(const Scene& scene,
                                                         std::span<const Vec3d> positions,
                                                         std::span<const Vec3d> axes,
                                                         bool unoccluded) {
  ISOLUX_CHECK_EQ(positions.size(), axes.size());
  std::vector<std::array<Vec3d, 2>> bases(axes.size());
  for (std::size_t i = 0; i < axes.size(); ++i)
    orthonormalBasis(axes[i], bases[i][0], bases[i][1]);
  return meanOverNormals(scene, positions, bases, 0, 2 * std::numbers::pi, 48, unoccluded);
}

std::optional<Vec3d> semiCylinderFacing(const Vec3d& axis, const Vec3d& facing) {
  const Vec3d across = facing - dot(facing, axis) * axis;
  const double size = length(across), scale = length(facing);
  if (!(size > 1e-6 * scale)) return std::nullopt;
  return across / size;
}

std::vector<CylindricalIrradiance> semiCylindricalIrradiance(const Scene& scene,
                                                             std::span<const Vec3d> positions,
                                                             std::span<const Vec3d> axes,
                                                             const Vec3d& facing, bool unoccluded) {
  ISOLUX_CHECK_EQ(positions.size(), axes.size());
  std::vector<std::array<Vec3d, 2>> bases(axes.size());
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::optional<Vec3d> u = semiCylinderFacing(axes[i], facing);
    ISOLUX_CHECK(u.has_value());
    bases[i] = {*u, cross(axes[i], *u)};
  }
  // The same panel width as the cylinder's: 24 over the half turn.
  return meanOverNormals(scene, positions, bases, -std::numbers::pi / 2, std::numbers::pi, 24,
                         unoccluded);
}

}  // namespace isolux
