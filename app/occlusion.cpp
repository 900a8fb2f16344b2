// The occlusion rule (app/occlusion.h).
#include "app/occlusion.h"

#include "core/error.h"

namespace isolux {

void refuseOccluders(const Scene& scene) {
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    if (scene.surfaces[i].isEmitter()) continue;
    throw InputError(scene.path, surfacePlace(scene.surfaces[i], i),
                     "does not emit, so it could block light, and occlusion is not implemented "
                     "yet; pass --unoccluded if nothing blocks the light");
  }
}

}  // namespace isolux
