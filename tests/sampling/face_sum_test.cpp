// Sums of reconstructions on one face (sumOf), the lines through the
// maximum (FaceLines::kThroughMaximum) and the whole-face check
// (verifyCells): the pieces the many-emitter split of
// solver/emitter_split.h is built on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sampling/face_error.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"
#include "sampling/line_function.h"
#include "sampling/line_sampling.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

TEST(SumOf, IsTheSumOfThePartsInterpolantsEverywhere) {
  const std::vector<Vec3d> floor = testing::rectangleUp(0, 6, 0, 4, 0);
  const std::vector<Emitter> a = {testing::squareLampDown(1.2, 1.0, 2.5, 0.3, 100)};
  const std::vector<Emitter> b = {testing::squareLampDown(4.5, 3.1, 1.5, 0.2, 300)};
  const std::vector<Emitter> c = {DiscEmitter{{3, 2, 2}, {0, 0, -1}, 0.25, 50}};
  LineOptions line;
  line.tolerance = 0.01;  // many quadratic and linear segments
  const std::vector<FaceReconstruction> parts = {
      reconstructFace(a, floor, line, FaceLines::kThroughMaximum),
      reconstructFace(b, floor, line, FaceLines::kThroughMaximum), uniformFace(c, floor, 3, 5, 2)};
  const double extra = 0.25;
  const FaceReconstruction sum = sumOf(parts, extra);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  double largest = 0, worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const double s = u(rng), t = u(rng);
    const double expected = parts[0](s, t) + parts[1](s, t) + parts[2](s, t);
    largest = std::max(largest, expected);
    worst = std::max(worst, std::abs(sum(s, t) - expected));
  }
  EXPECT_LT(worst, 1e-12 * largest);
  // Knots: the union.
  for (const FaceReconstruction& p : parts)
    for (double k : p.knotsU())
      EXPECT_TRUE(std::any_of(sum.knotsU().begin(), sum.knotsU().end(),
                              [k](double x) { return std::abs(x - k) <= 1e-12; }));
  // Bounds: the parts' on the cells containing each union cell, plus extra
  // (the uniform part carries no bound: 0).
  for (const FaceCell& cell : sum.cells()) {
    const double s = 0.5 * (sum.knotsU()[cell.i] + sum.knotsU()[cell.i + 1]);
    const double t = 0.5 * (sum.knotsV()[cell.j] + sum.knotsV()[cell.j + 1]);
    double expected = extra;
    for (const FaceReconstruction& p : parts)
      for (const FaceCell& pc : p.cells())
        if (p.knotsU()[pc.i] <= s && s < p.knotsU()[pc.i + 1] && p.knotsV()[pc.j] <= t &&
            t < p.knotsV()[pc.j + 1])
          expected += pc.bound;
    EXPECT_NEAR(cell.bound, expected, 1e-12 * std::max(1.0, expected));
  }
  EXPECT_EQ(sum.evaluations().total(), parts[0].evaluations().total() +
                                           parts[1].evaluations().total() +
                                           parts[2].evaluations().total());
}

TEST(SumOf, OnePartWithoutExtraIsThatPart) {
  const std::vector<Vec3d> floor = testing::rectangleUp(0, 3, 0, 2, 0);
  const std::vector<Emitter> a = {testing::squareLampDown(1, 1, 2, 0.3, 100)};
  const FaceReconstruction p = reconstructFace(a, floor, {});
  const FaceReconstruction parts[] = {p};
  const FaceReconstruction s = sumOf(parts);
  EXPECT_EQ(s.knotsU(), p.knotsU());
  EXPECT_EQ(s(0.3, 0.7), p(0.3, 0.7));
}

// A small lamp near a corner of a large floor: the midlines pass 4.5 m from
// its peak and place the grid for the far side of its lobe; the lines
// through the maximum place it for the peak. Measured against the exact kernel
// on a raster.
TEST(FaceLines, ThroughTheMaximumResolvesAnOffCentrePeak) {
  const std::vector<Vec3d> floor = testing::rectangleUp(0, 12, 0, 12, 0);
  const std::vector<Emitter> lamp = {testing::squareLampDown(1.5, 1.5, 3, 0.15, 1000)};
  LineOptions line;
  line.tolerance = 0.05;
  const FaceRaster raster = exactRaster(lamp, floor, 96);
  const FaceReconstruction mid = reconstructFace(lamp, floor, line, FaceLines::kMidlines);
  const FaceReconstruction peak = reconstructFace(lamp, floor, line, FaceLines::kThroughMaximum);
  const FaceError midError = measureFaceError(mid, raster);
  const FaceError peakError = measureFaceError(peak, raster);
  // The midlines' maxima locate the peak: the lines through it are unimodal
  // and the reconstructed peak sits on the exact one's pixel or next to it.
  EXPECT_TRUE(peak.lineU().unimodal);
  EXPECT_TRUE(peak.lineV().unimodal);
  EXPECT_LE(peakError.peakPositionError, 1.5 * 12.0 / 96);
  // Both honour the tolerance (their cells are halved until their
  // certified bounds do); the lines through the peak sample it exactly.
  EXPECT_LT(peakError.maxRelative, line.tolerance);
  EXPECT_LT(midError.maxRelative, line.tolerance);
  EXPECT_LT(peakError.peakValueError, 0.01);
}

// A wall whose top edge lies in the plane of a downlight 0.75 m in front
// of it (the outer lamps of a grid of downlights): the lamp's lobe on the
// wall narrows towards the top, so the tensor product of the two lines
// through its maximum misses the tolerance near the top edge. The check
// finds those cells and refines them until the raster is within it.
// Lamps hung 5 cm under a ceiling light a wall down to the line where
// their plane meets it, where the light falls to zero (the office's walls,
// a row of panels 1 m from the wall): with the grid along that line and
// the check, the band 1-10 cm under it is within the tolerance (measured
// 2.0%). The office's own miss there (7.2% at (8, 2.27, 2.935), with its
// twelve panels summed as dominant parts) is not reproduced by this scene:
// the two checks per cell that fixed it (5.4% max, no point beyond) are
// measured on the office only (BENCHMARKS.md).
TEST(VerifyCells, ChecksNextToTheLineWhereTheLampsPlaneMeetsTheWall) {
  const std::vector<Vec3d> wall = {{0, 0, 0}, {0, 0, 3}, {6, 0, 3}, {6, 0, 0}};  // faces +y
  std::vector<Emitter> lamps;
  for (double x : {1.0, 3.0, 5.0})
    lamps.push_back(testing::squareLampDown(x, 1.0, 2.95, 0.3, 1000));
  LineOptions line;
  line.tolerance = 0.05;
  const Vec3d along{1, 0, 0};
  FaceReconstruction field = reconstructFace(lamps, wall, line, FaceLines::kThroughMaximum, &along);
  field.verifyCells(lamps, line, 4);
  // The band 1-10 cm under the lamps' plane, against the exact kernel.
  auto exactAt = [&](double x, double z) {
    double e = 0;
    for (const Emitter& lamp : lamps)
      e += irradiance(lamp, {x, 0, z}, {0, 1, 0});
    return e;
  };
  double worst = 0, peak = 0;
  for (double x = 0.05; x < 6; x += 0.1)
    for (double z = 2.0; z < 2.95; z += 0.05)
      peak = std::max(peak, exactAt(x, z));
  for (double x = 0.05; x < 6; x += 0.1)
    for (double z = 2.85; z < 2.945; z += 0.01) {
      const double e = exactAt(x, z);
      double u = 0, v = 0;
      field.frame().local({x, 0, z}, u, v);
      worst = std::max(worst, std::abs(field(u, v) - e) / std::max(e, line.floor * peak));
    }
  EXPECT_LT(worst, line.tolerance);
}

// A wall whose lamp's lobe narrows towards its top: the tensor product of
// the two lines through the maximum alone missed the tolerance near the
// top edge; with the cells halved until their certified bounds meet it,
// the reconstruction is within it, and the check has nothing left to do.
// A grid without certified bounds (the uniform one) is checked and
// refined, after which its cells carry certified bounds.
TEST(VerifyCells, RefinesWhereTheTensorProductMissesTheTolerance) {
  const std::vector<Vec3d> wall = {{0, 0, 0}, {0, 0, 3}, {12, 0, 3}, {12, 0, 0}};  // faces +y
  const std::vector<Emitter> lamp = {testing::squareLampDown(3.75, 0.75, 3, 0.15, 1000)};
  LineOptions line;
  line.tolerance = 0.05;
  const FaceRaster raster = exactRaster(lamp, wall, 96);
  const FaceReconstruction plain = reconstructFace(lamp, wall, line, FaceLines::kThroughMaximum);
  EXPECT_LT(measureFaceError(plain, raster).maxRelative, line.tolerance);
  FaceReconstruction same = plain;
  EXPECT_EQ(same.verifyCells(lamp, line, 6), 0u);
  EXPECT_EQ(same.cells().size(), plain.cells().size());
  EXPECT_EQ(same.evaluations().total(), plain.evaluations().total());

  const FaceReconstruction coarse = uniformFace(lamp, wall, 8, 2, 1);
  FaceReconstruction checked = coarse;
  const std::size_t missing = checked.verifyCells(lamp, line, 8);
  const FaceError before = measureFaceError(coarse, raster);
  const FaceError after = measureFaceError(checked, raster);
  EXPECT_GT(before.maxRelative, line.tolerance);
  EXPECT_LT(after.maxRelative, before.maxRelative);
  EXPECT_EQ(missing, 0u);
  EXPECT_GT(checked.cells().size(), coarse.cells().size());
  EXPECT_GT(checked.evaluations().total(), coarse.evaluations().total());
  for (const FaceCell& c : checked.cells())
    EXPECT_TRUE(c.certified);
  // Refinement only adds knots; old nodes keep their (exact) values.
  for (double k : coarse.knotsU())
    EXPECT_TRUE(std::binary_search(checked.knotsU().begin(), checked.knotsU().end(), k));
  for (std::size_t b = 0; b < checked.nodesV().size(); b += 5)
    for (std::size_t a = 0; a < checked.nodesU().size(); a += 5) {
      const Vec3d p = checked.frame().point(checked.nodesU()[a], checked.nodesV()[b]);
      const double e = irradiance(lamp[0], p, checked.frame().normal);
      EXPECT_NEAR(checked.node(a, b), e, 1e-12 * std::max(e, 1.0));
    }
}

// LineOptions::absolute, the merged interpolant's allowance: segments
// within it are accepted whatever the relative rule, and the line still
// reports convergence.
TEST(LineOptions, AnAbsoluteAllowanceAcceptsSegmentsWithinIt) {
  const std::vector<Emitter> lamps = {testing::squareLampDown(1, 0, 2, 0.3, 100),
                                      testing::squareLampDown(3, 0, 2, 0.3, 100)};
  LineFunction line(lamps, {0, 0, 0}, {4, 0, 0}, {0, 0, 1});
  LineOptions strict;
  strict.tolerance = 1e-4;
  const LineReconstruction fine = reconstructLine(line, strict);
  const double peak = irradiance(std::span<const Emitter>(lamps), {1, 0, 0}, {0, 0, 1});
  LineOptions loose = strict;
  loose.absolute = 0.01 * peak;
  const LineReconstruction coarse = reconstructLine(line, loose);
  EXPECT_TRUE(coarse.converged);
  EXPECT_LT(coarse.poly.segments().size(), fine.poly.segments().size());
  for (const Segment& s : coarse.poly.segments())
    EXPECT_LE(s.bound, std::max(loose.absolute, 1e-4 * peak) * (1 + 1e-12));
  // And the allowance holds against the exact function.
  for (int k = 0; k <= 400; ++k) {
    const double t = k / 400.0;
    const double exact = irradiance(std::span<const Emitter>(lamps), {4 * t, 0, 0}, {0, 0, 1});
    EXPECT_LE(std::abs(coarse.poly(t) - exact), loose.absolute + 1e-4 * exact);
  }
}

}  // namespace
}  // namespace isolux
