// One validation of a solve's options (pipeline/solve_request.h).
#include "pipeline/solve_request.h"

#include <vector>

#include "core/error.h"
#include "io/option_values.h"
#include "io/solve_options.h"
#include "pipeline/occlusion.h"
#include "pipeline/solve_report.h"
#include "solver/radiosity_visibility.h"

namespace isolux {

namespace {

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("solve: " + problem);
}

// --element-size and --unshot, for the structured solve's interreflection
// and the element baseline alike.
double elementSizeOption(const std::string& text) {
  const double h = numberOption("solve", "element-size", text);
  if (!(h >= 1e-3 && h <= 1e3)) usage("--element-size: must be from 0.001 to 1000 m, got " + text);
  return h;
}

double unshotOption(const std::string& text) {
  const double r = numberOption("solve", "unshot", text);
  if (!(r > 0 && r < 1)) usage("--unshot: must be in (0, 1), got " + text);
  return r;
}

std::string optionName(std::string_view key) {
  std::string name = "--";
  name += key;
  return name;
}

// The method and its parameters: the request, else the scene's settings
// (io/solve_options.h has the rules). Each option is refused where it has
// no meaning rather than silently ignored; a setting that does not apply
// to the method asked for is left unused.
DirectOptions directOptions(const SolveRequest& request, const SceneSettings& settings) {
  DirectOptions options;
  const std::optional<std::string>& method = request.method ? request.method : settings.method;
  if (method && *method == "elements") {
    usage(
        "--method elements (the element-meshing baseline) is solved by 'isolux solve' only; "
        "expected " +
        std::string(solve_options::kMethods));
  }
  if (method) {
    const auto known = solve_options::method(*method);
    if (!known) {
      usage("--method: expected " + std::string(solve_options::kMethods) + " or elements, got '" +
            *method + "'");
    }
    options.method = *known;
  }
  const std::optional<std::string>& tolerance = request.tolerance;
  const std::optional<std::string>& budget = request.budget;
  const bool structured = options.method == DirectOptions::kStructured;
  solve_options::MethodParameters given;
  given.tolerance = tolerance.has_value();
  given.budget = budget.has_value() || (!structured && settings.budget);
  if (budget) {
    given.budgetValue = integerOption("solve", "budget", *budget);
  } else if (!structured) {
    given.budgetValue = settings.budget;
  }
  if (auto problem = solve_options::methodProblem(options.method, given, optionName))
    usage(*problem);
  if (structured) {
    if (tolerance) {
      options.tolerance = numberOption("solve", "tolerance", *tolerance);
      if (!solve_options::validTolerance(options.tolerance))
        usage("--tolerance: must be " + std::string(solve_options::kToleranceRule) + ", got " +
              *tolerance);
    } else if (settings.tolerance) {
      options.tolerance = *settings.tolerance;
    }
    return options;
  }
  if (*given.budgetValue > solve_options::kMaxBudget)
    usage("--budget: at most " + std::to_string(solve_options::kMaxBudget) +
          " samples per face, got " + std::to_string(*given.budgetValue));
  options.budget = static_cast<int>(*given.budgetValue);
  return options;
}

}  // namespace

std::optional<int> solveThreads(const std::optional<std::string>& threads, const Scene& scene) {
  if (!threads) return scene.settings.threads;
  const long long n = integerOption("solve", "threads", *threads);
  if (n < 1 || n > solve_options::kMaxThreads)
    usage("--threads: must be from 1 to " + std::to_string(solve_options::kMaxThreads) + ", got " +
          *threads);
  return static_cast<int>(n);
}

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
  if (request.elementVisibility) usage("--element-visibility applies only to --method elements");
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
    usage("--method " + std::string(solve_options::methodName(options.direct.method)) +
          ": the uniform baselines solve unshadowed scenes only (the scene is not a convex "
          "enclosure); pass --unoccluded to assert nothing blocks the light");
  }
  // Interreflection unless turned off; solveIndirect skips it when every
  // reflectance is zero.
  options.interreflection = request.interreflection;
  if (const auto& value = request.elementSize) {
    if (!options.interreflection) usage("--element-size does not apply with --no-interreflection");
    options.elementSize = elementSizeOption(*value);
  }
  if (const auto& value = request.unshot) {
    if (!options.interreflection) usage("--unshot does not apply with --no-interreflection");
    options.unshot = unshotOption(*value);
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

bool isElementSolve(const SolveRequest& request) {
  return request.method == "elements";
}

ElementSolvePlan elementSolvePlan(const SolveRequest& request, const Scene& scene) {
  if (!scene.calculationSurfaces.empty())
    throw InputError(scene.path, scene.calculationSurfaces[0].place,
                     "calculation surfaces are not solved by --method elements (yet); solve "
                     "with the structured method");
  const std::pair<const char*, const std::optional<std::string>*> structuredOnly[] = {
      {"tolerance", &request.tolerance},
      {"budget", &request.budget},
      {"events", &request.events},
      {"zones", &request.zones},
      {"clusters", &request.clusters}};
  for (const auto& [name, value] : structuredOnly)
    if (*value)
      usage("--" + std::string(name) +
            " does not apply to --method elements (a uniform mesh of --element-size H; no "
            "error bound)");
  ElementSolvePlan plan;
  plan.threads = solveThreads(request.threads, scene);
  if (request.isoluxLevels) plan.isoluxLevels = isoluxLevels(*request.isoluxLevels);
  ElementSolveOptions& options = plan.options;
  const std::optional<std::string>& size = request.elementSize;
  if (!size) usage("--method elements needs --element-size H, the elements' longest edge in m");
  options.elementSize = elementSizeOption(*size);
  const std::optional<std::string>& rule = request.elementVisibility;
  if (rule && *rule != "rays" && *rule != "exact")
    usage("--element-visibility: expected rays or exact, got '" + *rule + "'");
  if (rule && request.unoccluded) usage("--element-visibility does not apply with --unoccluded");
  using Rule = ElementDirectOptions::Visibility;
  const bool blocking = !request.unoccluded && !isConvexEnclosure(scene);
  options.direct.visibility = !blocking                  ? Rule::kNone
                              : rule && *rule == "exact" ? Rule::kBackprojection
                                                         : Rule::kRays;
  plan.visibilityName = options.direct.visibility == Rule::kRays             ? "rays"
                        : options.direct.visibility == Rule::kBackprojection ? "exact"
                                                                             : "none needed";
  options.interreflection = request.interreflection;
  if (const auto& value = request.unshot) {
    if (!options.interreflection) usage("--unshot does not apply with --no-interreflection");
    options.radiosity.tolerance = unshotOption(*value);
  }
  if (request.unoccluded) options.radiosity.visibility = std::make_shared<UnoccludedVisibility>();
  return plan;
}

}  // namespace isolux
