// A solve's options as given, before any check: each value as its text,
// wherever it came from (an `isolux solve` option, a keyword of the Python
// module, a field of the library's SolveOptions), validated in one place
// into the SceneSolveOptions the solve takes. Messages are UsageErrors
// "solve: --OPTION: ...", the same whoever asked.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/scene.h"
#include "pipeline/element_solve.h"
#include "pipeline/scene_solve.h"

namespace isolux {

struct SolveRequest {
  // nullopt: not given (the scene's "settings", else the default).
  std::optional<std::string> method;  // structured, uniform-linear, uniform-quadratic
  std::optional<std::string> tolerance, budget, threads;
  std::optional<std::string> elementSize, unshot, clusters;
  std::optional<std::string> events;  // all, extremal
  // The element baseline's visibility (rays, exact): --method elements only.
  std::optional<std::string> elementVisibility;
  std::optional<std::string> zones;  // auto, one
  // The isolux lines' levels (DIR/isolux.vtp), "V1,V2,...": finite, positive,
  // increasing, in the scene's irradiance unit.
  std::optional<std::string> isoluxLevels;
  bool unoccluded = false;  // the user's word that nothing blocks light
  bool interreflection = true;
};

struct SolvePlan {
  SceneSolveOptions options;
  std::optional<int> threads;        // none: every core
  std::vector<double> isoluxLevels;  // empty: round levels from the field's range
};

// Throws UsageError for a value that is not one, out of its range, or an
// option that has no meaning with the others (--budget with the structured
// method, --element-size without interreflection, a uniform method on a
// scene where something may block light, ...). The element baseline
// (--method elements) is not a SceneSolveOptions method: refused here.
SolvePlan solvePlan(const SolveRequest& request, const Scene& scene);

// The element-meshing baseline's options (--method elements, which the
// request must name): the element size required; the structured method's
// options (tolerance, budget, events, zones, clusters) refused, as is
// --element-visibility with --unoccluded. The same UsageErrors as
// solvePlan's.
struct ElementSolvePlan {
  ElementSolveOptions options;
  std::optional<int> threads;
  std::vector<double> isoluxLevels;
  // The visibility as report.json names it: rays, exact or "none needed".
  const char* visibilityName = "none needed";
};
bool isElementSolve(const SolveRequest& request);
ElementSolvePlan elementSolvePlan(const SolveRequest& request, const Scene& scene);

// --threads (1 to 1024), else the scene's settings.threads; none: every
// core. For the element baseline too.
std::optional<int> solveThreads(const std::optional<std::string>& threads, const Scene& scene);

// --isolux-levels "V1,V2,...": each a number, positive, each above the
// last; a UsageError otherwise. For the element baseline too.
std::vector<double> isoluxLevels(const std::string& text);

}  // namespace isolux
