// Many emitters on a receiver (solver/emitter_split.h): the upper bound
// holds, the split is a partition whose budget adds up to the tolerance,
// the weakest are merged or skipped with their light in the bounds, and
// dominant-plus-merged meets the tolerance against the exact kernel where
// one reconstruction of the summed emitters does not.
#include "solver/emitter_split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sampling/face_error.h"
#include "sampling/irradiance.h"
#include "solver/direct.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

TEST(EmitterSplit, UpperBoundHoldsAtRandomPoints) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3, 3), h(0.05, 3);
  for (int trial = 0; trial < 50; ++trial) {
    const Emitter e = trial % 2
                          ? testing::squareLampDown(u(rng), u(rng), h(rng), 0.3, 500)
                          : Emitter{DiscEmitter{{u(rng), u(rng), h(rng)}, {0, 0, -1}, 0.2, 700}};
    const std::vector<Vec3d> floor = testing::rectangleUp(-2, 1.5, -1, 2, 0);
    const double bound = irradianceUpperBound(e, floor);
    std::uniform_real_distribution<double> x(-2, 1.5), y(-1, 2);
    for (int k = 0; k < 200; ++k)
      EXPECT_LE(irradiance(e, {x(rng), y(rng), 0}, {0, 0, 1}), bound * (1 + 1e-12));
  }
}

// A row of 20 lamps over a 40 m corridor floor, and one far, weak lamp.
struct Corridor {
  std::vector<Emitter> lamps;
  std::vector<Vec3d> floor = testing::rectangleUp(0, 40, 0, 2.5, 0);
  Corridor() {
    for (int k = 0; k < 20; ++k)
      lamps.push_back(testing::squareLampDown(1 + 2 * k, 1.25, 2.6, 0.3, 1000));
    lamps.push_back(testing::squareLampDown(120, 1.25, 2.6, 0.05, 10));  // 80 m beyond the end
  }
};

TEST(EmitterSplit, APartitionWhoseBudgetAddsUpToTheTolerance) {
  const Corridor c;
  const double tau = 0.05;
  // A short stretch of the floor: two lamps above it dominate, the far
  // ones are minor.
  const std::vector<Vec3d> patch = testing::rectangleUp(10, 12, 0, 2.5, 0);
  const EmitterSplit s = splitEmitters(c.lamps, patch, tau, {});
  std::vector<std::size_t> all;
  for (const auto* list : {&s.dominant, &s.merged, &s.skipped})
    all.insert(all.end(), list->begin(), list->end());
  std::sort(all.begin(), all.end());
  std::vector<std::size_t> expected(c.lamps.size());
  std::iota(expected.begin(), expected.end(), std::size_t{0});
  EXPECT_EQ(all, expected);
  EXPECT_FALSE(s.merged.empty());
  EXPECT_GE(s.dominant.size(), 2u);
  // The lamps at x = 11 and 9 or 13 are the strongest.
  EXPECT_EQ(s.dominant[0], 5u);
  // The far weak lamp is skipped, its bound within a tenth of the budget.
  EXPECT_NE(std::find(s.skipped.begin(), s.skipped.end(), 20u), s.skipped.end());
  EXPECT_LE(s.skippedBound, 0.1 * tau * s.lowLevel);
  double mergedBound = 0;
  for (std::size_t e : s.merged)
    mergedBound += irradianceUpperBound(c.lamps[e], patch);
  EXPECT_LE(mergedBound, 0.1 * s.lowLevel);
  EXPECT_NEAR(s.dominantTolerance + (s.mergedAbsolute + s.skippedBound) / s.lowLevel, tau, 1e-12);
  EXPECT_GT(s.dominantTolerance, 0.4 * tau);
  // The lowest level is no more than the exact total at the patch's corners.
  for (const Vec3d& p : patch)
    EXPECT_LE(s.lowLevel,
              irradiance(std::span<const Emitter>(c.lamps), p, {0, 0, 1}) * (1 + 1e-12));
}

TEST(EmitterSplit, GroupingsSeparateAndMerged) {
  const Corridor c;
  EmitterSplitOptions options;
  options.grouping = EmitterSplitOptions::kSeparate;
  const EmitterSplit separate = splitEmitters(c.lamps, c.floor, 0.05, options);
  EXPECT_EQ(separate.dominant.size(), c.lamps.size());
  EXPECT_TRUE(separate.merged.empty() && separate.skipped.empty());
  options.grouping = EmitterSplitOptions::kMerged;
  const EmitterSplit merged = splitEmitters(c.lamps, c.floor, 0.05, options);
  EXPECT_EQ(merged.merged.size(), c.lamps.size());
  EXPECT_EQ(merged.dominantTolerance, 0.05);
  EXPECT_EQ(merged.mergedAbsolute, 0.0);
  // At most maxDominant dominant: the rest merged.
  options.grouping = EmitterSplitOptions::kDominantPlusMerged;
  options.maxDominant = 4;
  const EmitterSplit capped = splitEmitters(c.lamps, c.floor, 0.05, options);
  EXPECT_EQ(capped.dominant.size(), 4u);
  EXPECT_EQ(capped.dominant.size() + capped.merged.size() + capped.skipped.size(), c.lamps.size());
}

// The whole corridor floor against the exact kernel: dominant-plus-merged
// within the tolerance on almost every pixel; the summed emitters on one
// reconstruction (the generic scheme along the midlines) do not see the
// lamps' structure and pay for it in cells.
TEST(EmitterSplit, DominantPlusMergedMeetsTheToleranceOnACorridorFloor) {
  const Corridor c;
  const SurfaceInput floor{"floor", c.floor, 0};
  const FaceRaster raster = exactRaster(c.lamps, c.floor, 200);
  DirectOptions options;
  options.tolerance = 0.05;
  const SurfaceSolution split = solveDirect(c.lamps, {&floor, 1}, options)[0];
  options.split.grouping = EmitterSplitOptions::kMerged;
  const SurfaceSolution merged = solveDirect(c.lamps, {&floor, 1}, options)[0];
  const FaceError splitError = measureFaceError(split.field, raster);
  const FaceError mergedError = measureFaceError(merged.field, raster);
  EXPECT_LT(splitError.maxRelative, options.tolerance);
  EXPECT_LT(splitError.rmsRelative, options.tolerance / 5);
  // The summed emitters' grid honours the tolerance too (its cells are
  // halved to their certified bounds), at a higher cost.
  EXPECT_LT(mergedError.maxRelative, options.tolerance);
  EXPECT_LT(split.field.evaluations().total() + split.split.evaluations.total(),
            merged.field.evaluations().total());
  // The skipped lamp's light is within every cell's bound.
  ASSERT_FALSE(split.split.skipped.empty());
  for (const FaceCell& cell : split.field.cells())
    EXPECT_GE(cell.bound, split.split.skippedBound);
  double skippedLight = 0;
  for (const Vec3d& p : c.floor)
    for (std::size_t e : split.split.skipped)
      skippedLight = std::max(skippedLight, irradiance(c.lamps[e], p, {0, 0, 1}));
  EXPECT_LE(skippedLight, split.split.skippedBound);
}

// The split's indices are the caller's, with culled emitters counted.
TEST(EmitterSplit, IndicesAreTheCallersWithCulledEmitters) {
  std::vector<Emitter> lamps = {testing::squareLampDown(0, 0, -1, 0.3, 100)};  // under the floor
  lamps.push_back(testing::squareLampDown(0, 0, 2, 0.3, 100));
  lamps.push_back(testing::squareLampDown(1, 0, 2, 0.3, 100));
  const SurfaceInput floor{"floor", testing::rectangleUp(-1, 2, -1, 1, 0), 0};
  const SurfaceSolution s = solveDirect(lamps, {&floor, 1}, {})[0];
  EXPECT_EQ(s.culledEmitters, 1u);
  std::vector<std::size_t> used = s.split.dominant;
  used.insert(used.end(), s.split.merged.begin(), s.split.merged.end());
  std::sort(used.begin(), used.end());
  EXPECT_EQ(used, (std::vector<std::size_t>{1, 2}));
}

}  // namespace
}  // namespace isolux
