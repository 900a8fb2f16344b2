// Until luminaires are solved everywhere, the commands that
// would leave them out refuse a scene that has them, rather than give a
// field without their light.
#pragma once

#include <string>

#include "core/error.h"
#include "io/scene.h"

namespace isolux {

inline void refuseLuminaires(const Scene& scene, const std::string& command) {
  if (scene.luminaires.empty()) return;
  throw InputError(scene.path, scene.luminaires.front().place,
                   "'isolux " + command +
                       "' does not yet include luminaires' light; 'isolux irradiance' evaluates "
                       "it at points, 'isolux reference' path-traces it");
}

}  // namespace isolux
