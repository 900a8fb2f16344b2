// The report.json of `isolux solve` (docs/outputs.md): the structured and
// uniform methods' report, the element baseline's, the interreflection
// figures, and the process's peak memory; the same for `isolux solve` and the
// library's Field (api/).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "io/receivers.h"
#include "io/scene.h"
#include "pipeline/element_solve.h"
#include "pipeline/scene_solve.h"
#include "pipeline/shadows.h"
#include "solver/direct.h"
#include "solver/radiosity.h"

namespace isolux {

using Json = nlohmann::ordered_json;  // keys in the documented order

// Wall time of the command's phases (report.json `phases`).
struct Phases {
  double read = 0, solve = 0, write = 0;  // s
};

// The largest resident set size of this process so far, in bytes.
long long peakMemoryBytes();

// The interreflection pass's figures; null `s`: turned off.
Json interreflectionJson(const IndirectSolution* s, double elementSize);

// The interreflection figures of a scene solve: its zones' passes as one
// (sums of elements, shots, points and fluxes; the worst unshot ratio;
// converged when every zone's is). `enabled` false: --no-interreflection.
Json interreflectionJson(const SceneSolution& solution, bool enabled);

// report.json `zones`: how the scene was split (docs/outputs.md).
Json zonesJson(const SceneSolution& solution);

// The documented report of the structured and uniform methods.
Json reportJson(const Scene& scene, const DirectOptions& options,
                const std::vector<Receiver>& receivers, const std::vector<SurfaceSolution>& solved,
                std::size_t emitters, const Phases& phases, const SolveShadows* shadows);

// The whole report.json of a scene solve (structured and uniform methods):
// reportJson's keys, the tolerance's split, the interreflection, the zones
// and the process's peak memory so far.
Json sceneReportJson(const Scene& scene, const SceneSolveOptions& options,
                     const SceneSolution& solution, const Phases& phases);

// The element baseline's report: the structured report's keys where they
// have a meaning, null where not.
Json elementReportJson(const Scene& scene, const ElementSolveOptions& options,
                       std::span<const Receiver> receivers, const ElementSolve& solved,
                       const Phases& phases, const char* visibility);

}  // namespace isolux
