// The final gather of solveIndirect (solver/radiosity.h), its last stage:
// the fields of reflected light gathered from the converged radiosities at
// points of every surface, refined where they are not linear
// (solver/indirect_refinement.h), with the finer shooters near the points
// (GatherChildren), far elements as clusters (GatherClusters) and the near
// field's second pass (NearField), all in solver/indirect_gather.h.
// Internal to solver/.
#pragma once

#include <memory>
#include <span>

#include "solver/progressive_shooting.h"
#include "solver/radiosity.h"

namespace isolux {

// Fills out.fields and out.gather from out.mesh, out.direct and
// out.indirect after shootUntilConverged. `shooters` are the solve's
// (their emitters shoot E_dir at the pieces when `direct` is null);
// `visibility` is the shooting's.
void finalGather(std::span<const RadiositySurface> surfaces, const Shooters& shooters,
                 const std::shared_ptr<const ElementVisibility>& visibility,
                 const DirectIrradiance* direct, const RadiosityOptions& options,
                 IndirectSolution& out);

}  // namespace isolux
