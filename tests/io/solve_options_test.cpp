// The rules of a solve's direct-light options (io/solve_options.h), which
// the command line, the scene's settings and the manifest share: each rule
// on its own, and every reader's option names in the phrase.
#include "io/solve_options.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace isolux {
namespace {

using solve_options::MethodParameters;
using solve_options::methodProblem;

std::string dashed(std::string_view key) {
  std::string d = "--";
  d += key;
  return d;
}

MethodParameters withBudget(long long n) {
  MethodParameters p;
  p.budget = true;
  p.budgetValue = n;
  return p;
}

TEST(SolveOptions, MethodsRoundTripByName) {
  for (auto m : {DirectOptions::kStructured, DirectOptions::kUniformLinear,
                 DirectOptions::kUniformQuadratic})
    EXPECT_EQ(solve_options::method(solve_options::methodName(m)), m);
  EXPECT_FALSE(solve_options::method("elements"));
  EXPECT_FALSE(solve_options::method("Structured"));
  EXPECT_FALSE(solve_options::method(""));
}

TEST(SolveOptions, ToleranceIsOpenAtBothEnds) {
  EXPECT_FALSE(solve_options::validTolerance(0));
  EXPECT_FALSE(solve_options::validTolerance(1));
  EXPECT_FALSE(solve_options::validTolerance(-0.1));
  EXPECT_FALSE(solve_options::validTolerance(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(solve_options::validTolerance(1e-9));
  EXPECT_TRUE(solve_options::validTolerance(0.999));
}

TEST(SolveOptions, TheStructuredMethodTakesAToleranceAndNoBudget) {
  MethodParameters tolerance;
  tolerance.tolerance = true;
  EXPECT_FALSE(methodProblem(DirectOptions::kStructured, tolerance, dashed));
  EXPECT_FALSE(methodProblem(DirectOptions::kStructured, {}, dashed));
  const auto problem = methodProblem(DirectOptions::kStructured, withBudget(100), dashed);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->rfind("--budget applies only to the uniform methods", 0), 0u) << *problem;
}

TEST(SolveOptions, AUniformMethodTakesEnoughBudgetAndNoTolerance) {
  EXPECT_FALSE(methodProblem(DirectOptions::kUniformLinear, withBudget(4), dashed));
  EXPECT_FALSE(methodProblem(DirectOptions::kUniformQuadratic, withBudget(9), dashed));
  EXPECT_EQ(methodProblem(DirectOptions::kUniformLinear, withBudget(3), dashed),
            "--method uniform-linear needs a --budget of at least 4 samples per face (one "
            "cell), not 3");
  EXPECT_EQ(methodProblem(DirectOptions::kUniformQuadratic, withBudget(8), dashed),
            "--method uniform-quadratic needs a --budget of at least 9 samples per face (one "
            "cell), not 8");
  EXPECT_EQ(methodProblem(DirectOptions::kUniformLinear, {}, dashed),
            "--method uniform-linear needs --budget, the samples per face");
  MethodParameters both = withBudget(16);
  both.tolerance = true;
  const auto problem = methodProblem(DirectOptions::kUniformLinear, both, dashed);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->rfind("--tolerance applies only to the structured method", 0), 0u);
}

// A manifest does not see the scene's settings, which may give the budget.
TEST(SolveOptions, AMissingBudgetIsLeftToWhereItMayComeFrom) {
  MethodParameters open;
  open.budgetComplete = false;
  EXPECT_FALSE(methodProblem(DirectOptions::kUniformLinear, open, dashed));
  // A budget it does see is still checked.
  MethodParameters low = withBudget(5);
  low.budgetComplete = false;
  EXPECT_TRUE(methodProblem(DirectOptions::kUniformQuadratic, low, dashed));
}

TEST(SolveOptions, EachReaderNamesTheOptionsItsOwnWay) {
  const auto quoted = [](std::string_view key) {
    std::string q(1, '\'');
    q += key;
    return q + '\'';
  };
  EXPECT_EQ(methodProblem(DirectOptions::kUniformLinear, {}, quoted),
            "'method' uniform-linear needs 'budget', the samples per face");
}

}  // namespace
}  // namespace isolux
