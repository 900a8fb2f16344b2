// The rules of a solve's direct-light options (io/solve_options.h).
#include "io/solve_options.h"

namespace isolux::solve_options {

std::optional<DirectOptions::Method> method(std::string_view name) {
  if (name == "structured") return DirectOptions::kStructured;
  if (name == "uniform-linear") return DirectOptions::kUniformLinear;
  if (name == "uniform-quadratic") return DirectOptions::kUniformQuadratic;
  return std::nullopt;
}

const char* methodName(DirectOptions::Method method) {
  switch (method) {
    case DirectOptions::kStructured:
      return "structured";
    case DirectOptions::kUniformLinear:
      return "uniform-linear";
    case DirectOptions::kUniformQuadratic:
      return "uniform-quadratic";
  }
  return "?";
}

long long leastBudget(DirectOptions::Method method) {
  return method == DirectOptions::kUniformQuadratic ? 9 : 4;
}

std::optional<std::string> methodProblem(DirectOptions::Method method,
                                         const MethodParameters& parameters,
                                         const OptionNamer& name) {
  if (method == DirectOptions::kStructured) {
    if (parameters.budget) {
      return name("budget") +
             " applies only to the uniform methods: the structured method chooses its own "
             "samples (report.json counts them)";
    }
    return std::nullopt;
  }
  if (parameters.tolerance) {
    return name("tolerance") + " applies only to the structured method: the uniform methods take " +
           "a fixed " + name("budget") + " and claim no error bound";
  }
  const std::string methodText = name("method") + " " + methodName(method);
  if (!parameters.budget) {
    if (!parameters.budgetComplete) return std::nullopt;
    return methodText + " needs " + name("budget") + ", the samples per face";
  }
  if (parameters.budgetValue && *parameters.budgetValue < leastBudget(method)) {
    return methodText + " needs a " + name("budget") + " of at least " +
           std::to_string(leastBudget(method)) + " samples per face (one cell), not " +
           std::to_string(*parameters.budgetValue);
  }
  return std::nullopt;
}

}  // namespace isolux::solve_options
