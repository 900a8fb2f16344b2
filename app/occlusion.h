// The occlusion rule shared by the commands that evaluate direct light.
#pragma once

#include "io/scene.h"

namespace isolux {

// Until visibility lands, a non-emitting surface would be silently ignored
// as a blocker; refusing is better than a wrong answer. Throws InputError
// naming the first non-emitting surface. Commands skip this check when the
// user passes --unoccluded. Emitters are light sources, never blockers.
void refuseOccluders(const Scene& scene);

// The rule of `isolux solve`, which reconstructs light over the non-emitting
// surfaces themselves: a scene is accepted when no surface can block light
// between two others, that is, every surface (emitters included) lies in
// front of every other's plane (solver/enclosure.h). Throws InputError
// naming the first surface that could block, and one that lies behind it.
void refuseBlockers(const Scene& scene);

}  // namespace isolux
