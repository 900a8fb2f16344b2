// The occlusion rule (app/occlusion.h).
#include "pipeline/occlusion.h"

#include "sampling/irradiance.h"

#include <cmath>

#include "core/error.h"
#include "solver/enclosure.h"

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
  return PathTracer(std::move(emitters), surfaces);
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

}  // namespace isolux
