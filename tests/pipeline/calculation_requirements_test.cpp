// The requirements a scene sets on a calculation surface, checked against
// a result: each on the grid's statistics, and the minimum also against
// the certified interval over the whole polygon (met, not met, undecided).
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/calculation.h"

namespace isolux {
namespace {

using Everywhere = RequirementsCheck::Everywhere;

CalculationResult result(double average, double minimum, std::optional<double> lower = {},
                         std::optional<double> upper = {}) {
  CalculationResult r;
  r.average = average;
  r.minimum = minimum;
  r.maximum = 2 * average;
  if (lower) {
    r.certified = CertifiedMinimum{};
    r.certified->lower = *lower;
    r.certified->upper = *upper;
  }
  return r;
}

TEST(CalculationRequirements, NoneWithoutRequirements) {
  EXPECT_FALSE(checkRequirements(result(500, 300)));
}

TEST(CalculationRequirements, EachIsCheckedOnTheGridsStatistics) {
  CalculationResult r = result(500, 300);
  r.requirements = CalculationRequirements{500, 301, 0.6};
  const std::optional<RequirementsCheck> c = checkRequirements(r);
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->average->met);  // achieved == required is met
  EXPECT_EQ(c->average->achieved, 500);
  EXPECT_FALSE(c->minimum->met);
  EXPECT_EQ(c->minimum->required, 301);
  EXPECT_TRUE(c->uniformity->met);  // 300 / 500 = 0.6
  EXPECT_DOUBLE_EQ(c->uniformity->achieved, 0.6);
  EXPECT_FALSE(c->minimumEverywhere);  // no certified interval (a uniform method)
  EXPECT_FALSE(c->met());
  r.requirements->minimumAtLeast = 300;
  EXPECT_TRUE(checkRequirements(r)->met());
  // Only what is required is checked.
  r.requirements = CalculationRequirements{{}, {}, 0.61};
  const std::optional<RequirementsCheck> u = checkRequirements(r);
  EXPECT_FALSE(u->average);
  EXPECT_FALSE(u->minimum);
  EXPECT_FALSE(u->met());
}

TEST(CalculationRequirements, TheMinimumOverTheWholeAreaFromTheCertifiedInterval) {
  CalculationRequirements want;
  want.minimumAtLeast = 450;
  // The grid's least point at 499, the true minimum in [435, 463].
  CalculationResult r = result(600, 499, 435, 463);
  r.requirements = want;
  EXPECT_TRUE(checkRequirements(r)->minimum->met);
  EXPECT_EQ(checkRequirements(r)->minimumEverywhere, Everywhere::kUndecided);
  r.requirements->minimumAtLeast = 435;
  EXPECT_EQ(checkRequirements(r)->minimumEverywhere, Everywhere::kMet);
  r.requirements->minimumAtLeast = 470;  // above the interval: somewhere below
  EXPECT_EQ(checkRequirements(r)->minimumEverywhere, Everywhere::kNotMet);
  EXPECT_TRUE(checkRequirements(r)->met());  // the grid's reading still passes
}

TEST(CalculationRequirements, ADarkSurfaceMeetsNothing) {
  CalculationResult r = result(0, 0);
  r.requirements = CalculationRequirements{1, 1, 0.1};
  const std::optional<RequirementsCheck> c = checkRequirements(r);
  EXPECT_FALSE(c->average->met);
  EXPECT_FALSE(c->uniformity->met);  // 0 / 0
  EXPECT_TRUE(std::isnan(c->uniformity->achieved));
}

}  // namespace
}  // namespace isolux
