// The occlusion rule shared by the commands that evaluate direct light.
#pragma once

#include "io/scene.h"

namespace isolux {

// Until visibility lands, a non-emitting surface would be silently ignored
// as a blocker; refusing is better than a wrong answer. Throws InputError
// naming the first non-emitting surface. Commands skip this check when the
// user passes --unoccluded. Emitters are light sources, never blockers.
void refuseOccluders(const Scene& scene);

}  // namespace isolux
