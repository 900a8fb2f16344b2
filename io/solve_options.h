// The rules of a solve's direct-light options, in one place for every
// source: `isolux solve` and `isolux line` options, a scene's "settings",
// a batch manifest's "solve", the library's SolveOptions and the Python
// module's keywords (which arrive as `isolux solve` options).
//
// Each source reads values its own way and says where they came from; the
// rules they must meet, and the words that say so, are these. A rule is
// phrased as what follows the option's name in a message: "must be in
// (0, 1) (0.05 is 5%)". The readers name the option in their own dialect
// (`--tolerance` on a command line, `settings: tolerance` in a scene,
// `items[0].solve.tolerance` in a manifest) through an OptionNamer.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "solver/direct.h"

namespace isolux::solve_options {

// How a source names an option in its messages: the key as it spells it
// ("tolerance" -> "--tolerance", "\"tolerance\"").
using OptionNamer = std::function<std::string(std::string_view key)>;

// The direct method by its name; none for any other name.
std::optional<DirectOptions::Method> method(std::string_view name);
const char* methodName(DirectOptions::Method method);
// "structured, uniform-linear or uniform-quadratic", for "expected ...".
inline constexpr std::string_view kMethods = "structured, uniform-linear or uniform-quadratic";

// The structured method's relative tolerance.
inline constexpr std::string_view kToleranceRule = "in (0, 1) (0.05 is 5%)";
inline bool validTolerance(double t) {
  return t > 0 && t < 1;
}

// The uniform methods' samples per face: enough for one cell (2 x 2 nodes
// for bilinear cells, 3 x 3 for biquadratic ones), at most kMaxBudget.
inline constexpr long long kMaxBudget = 1000000;
long long leastBudget(DirectOptions::Method method);

// Worker threads.
inline constexpr long long kMaxThreads = 1024;

// Which of the method's parameters are given. A budget's value is checked
// against the method's least only when it is known here.
struct MethodParameters {
  bool tolerance = false;
  bool budget = false;
  std::optional<long long> budgetValue;
  // False where the budget may still come from elsewhere (a manifest's item
  // is solved with its scene's settings, which the manifest does not see).
  bool budgetComplete = true;
};

// The rule that ties a method to its parameters: the structured method
// takes a tolerance and no budget (it chooses its own samples); the uniform
// methods a budget of at least leastBudget() samples and no tolerance
// (they claim no error bound). The first problem, as a whole phrase naming
// the options through `name` ("--budget applies only to the uniform
// methods: ..."), or none.
std::optional<std::string> methodProblem(DirectOptions::Method method,
                                         const MethodParameters& parameters,
                                         const OptionNamer& name);

}  // namespace isolux::solve_options
