// The occlusion rule (app/occlusion.h).
#include "app/occlusion.h"

#include "core/error.h"
#include "solver/enclosure.h"

namespace isolux {

void refuseOccluders(const Scene& scene) {
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    if (scene.surfaces[i].isEmitter()) continue;
    throw InputError(scene.path, surfacePlace(scene.surfaces[i], i),
                     "does not emit, so it could block light, and occlusion is not implemented "
                     "yet; pass --unoccluded if nothing blocks the light");
  }
}

void refuseBlockers(const Scene& scene) {
  std::vector<PlanarSurface> surfaces;
  surfaces.reserve(scene.surfaces.size());
  for (const Surface& s : scene.surfaces) {
    surfaces.push_back(s.disc ? PlanarSurface::disc(s.disc->center, s.disc->normal, s.disc->radius)
                              : PlanarSurface::polygon(s.vertices));
  }
  const std::optional<PossibleBlocker> b = possibleBlocker(surfaces);
  if (!b) return;
  throw InputError(scene.path, "",
                   surfacePlace(scene.surfaces[b->blocker], b->blocker) +
                       " can block light between others (" +
                       surfacePlace(scene.surfaces[b->behind], b->behind) +
                       " lies partly behind its plane): occlusion needs discontinuity meshing, "
                       "not implemented yet; pass --unoccluded to assert nothing blocks the light");
}

}  // namespace isolux
