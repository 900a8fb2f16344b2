// One validation of a solve's options (pipeline/solve_request.h).
#include "pipeline/solve_request.h"

#include <vector>

#include "core/error.h"
#include "io/option_values.h"
#include "pipeline/occlusion.h"
#include "pipeline/solve_report.h"

namespace isolux {

namespace {

constexpr long long kMaxBudget = 1000000;  // samples per face

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("solve: " + problem);
}

// The method and its parameters: the request, else the scene's settings.
// Each option is refused where it has no meaning rather than silently
// ignored; a setting that does not apply to the method asked for is left
// unused.
DirectOptions directOptions(const SolveRequest& request, const SceneSettings& settings) {
  DirectOptions options;
  std::optional<std::string> method = request.method;
  if (!method) method = settings.method;
  if (!method || *method == "structured") {
    options.method = DirectOptions::kStructured;
  } else if (*method == "uniform-linear") {
    options.method = DirectOptions::kUniformLinear;
  } else if (*method == "uniform-quadratic") {
    options.method = DirectOptions::kUniformQuadratic;
  } else if (*method == "elements") {
    usage(
        "--method elements (the element-meshing baseline) is solved by 'isolux solve' only; "
        "expected structured, uniform-linear or uniform-quadratic");
  } else {
    usage("--method: expected structured, uniform-linear, uniform-quadratic or elements, got '" +
          *method + "'");
  }
  const std::optional<std::string>& tolerance = request.tolerance;
  const std::optional<std::string>& budget = request.budget;
  if (options.method == DirectOptions::kStructured) {
    if (budget) {
      usage(
          "--budget applies only to the uniform methods: the structured method chooses its own "
          "samples (report.json counts them)");
    }
    if (tolerance) {
      options.tolerance = numberOption("solve", "tolerance", *tolerance);
      if (!(options.tolerance > 0 && options.tolerance < 1))
        usage("--tolerance: must be in (0, 1) (0.05 is 5%), got " + *tolerance);
    } else if (settings.tolerance) {
      options.tolerance = *settings.tolerance;
    }
    return options;
  }
  if (tolerance) {
    usage(
        "--tolerance applies only to the structured method: the uniform methods take a fixed "
        "--budget and claim no error bound");
  }
  const std::string name = methodName(options.method);
  if (!budget && !settings.budget)
    usage("--method " + name + " needs --budget N (or settings.budget), the samples per face");
  const long long n = budget ? integerOption("solve", "budget", *budget) : *settings.budget;
  const long long least = options.method == DirectOptions::kUniformLinear ? 4 : 9;
  if (n < least) {
    usage("--budget: " + name + " needs at least " + std::to_string(least) +
          " samples per face (one cell), got " + std::to_string(n));
  }
  if (n > kMaxBudget)
    usage("--budget: at most " + std::to_string(kMaxBudget) + " samples per face, got " +
          std::to_string(n));
  options.budget = static_cast<int>(n);
  return options;
}

}  // namespace

std::optional<int> solveThreads(const std::optional<std::string>& threads, const Scene& scene) {
  if (!threads) return scene.settings.threads;
  const long long n = integerOption("solve", "threads", *threads);
  if (n < 1 || n > 1024) usage("--threads: must be from 1 to 1024, got " + *threads);
  return static_cast<int>(n);
}

namespace {}  // namespace

std::vector<double> isoluxLevels(const std::string& text) {
  std::vector<double> levels;
  std::string previous;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string item =
        text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const double level = numberOption("solve", "isolux-levels", item);
    if (!(level > 0)) usage("--isolux-levels: levels must be positive, got " + item);
    if (!levels.empty() && !(level > levels.back()))
      usage("--isolux-levels: levels must increase, got " + item + " after " + previous);
    levels.push_back(level);
    previous = item;
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return levels;
}

SolvePlan solvePlan(const SolveRequest& request, const Scene& scene) {
  SolvePlan plan;
  plan.threads = solveThreads(request.threads, scene);
  if (request.isoluxLevels) plan.isoluxLevels = isoluxLevels(*request.isoluxLevels);
  SceneSolveOptions& options = plan.options;
  options.direct = directOptions(request, scene.settings);
  // Visibility when something may block light and the user did not say
  // otherwise.
  options.visibility = !request.unoccluded;
  if (options.visibility && options.direct.method != DirectOptions::kStructured &&
      !isConvexEnclosure(scene)) {
    usage("--method " + std::string(methodName(options.direct.method)) +
          ": the uniform baselines solve unshadowed scenes only (the scene is not a convex "
          "enclosure); pass --unoccluded to assert nothing blocks the light");
  }
  // Interreflection unless turned off; solveIndirect skips it when every
  // reflectance is zero.
  options.interreflection = request.interreflection;
  if (const auto& value = request.elementSize) {
    if (!options.interreflection) usage("--element-size does not apply with --no-interreflection");
    options.elementSize = numberOption("solve", "element-size", *value);
    if (!(*options.elementSize >= 1e-3 && *options.elementSize <= 1e3))
      usage("--element-size: must be from 0.001 to 1000 m, got " + *value);
  }
  if (const auto& value = request.unshot) {
    if (!options.interreflection) usage("--unshot does not apply with --no-interreflection");
    options.unshot = numberOption("solve", "unshot", *value);
    if (!(options.unshot > 0 && options.unshot < 1))
      usage("--unshot: must be in (0, 1), got " + *value);
  }
  if (const auto& value = request.clusters) {
    if (!options.interreflection) usage("--clusters does not apply with --no-interreflection");
    options.clusters.opening = numberOption("solve", "clusters", *value);
    if (!(options.clusters.opening >= 0 && options.clusters.opening <= 0.5))
      usage("--clusters: must be from 0 to 0.5, got " + *value);
  }
  if (const auto& value = request.events) {
    if (*value == "all") {
      options.events.interiorEvents = true;
    } else if (*value != "extremal") {
      usage("--events: expected all or extremal, got '" + *value + "'");
    }
  }
  if (const auto& value = request.zones) {
    if (*value != "auto" && *value != "one")
      usage("--zones: expected auto or one, got '" + *value + "'");
    options.zones = *value == "auto";
  }
  return plan;
}

}  // namespace isolux
