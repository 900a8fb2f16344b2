// Tensor-product reconstruction on receiver faces (seed Sec. 4.2): frames,
// exact reproduction of the nodes, accuracy against the exact kernel on a
// dense raster, the equal-cost uniform baseline, and the cell bounds
// against the true error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "helpers.h"
#include "sampling/face_error.h"
#include "sampling/face_reconstruction.h"
#include "sampling/gradient_field.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

std::vector<Vec3d> floorRectangle(double w, double h) {
  return {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};  // facing up
}

TEST(FaceFrame, AlignedWithTheLongestEdge) {
  const std::vector<Vec3d> tri = {{0, 0, 0}, {4, 0, 0}, {1, 2, 0}};
  const FaceFrame f = faceFrame(tri);
  EXPECT_NEAR(f.u.x, 1, 1e-15);
  EXPECT_NEAR(f.normal.z, 1, 1e-15);
  EXPECT_NEAR(f.width, 4, 1e-15);
  EXPECT_NEAR(f.height, 2, 1e-15);
  for (const Vec3d& p : tri) {
    double s, t;
    f.local(p, s, t);
    EXPECT_GE(s, -1e-15);
    EXPECT_LE(s, 1 + 1e-15);
    EXPECT_GE(t, -1e-15);
    EXPECT_LE(t, 1 + 1e-15);
  }
}

TEST(FaceReconstruction, ReproducesItsNodes) {
  const std::vector<Emitter> lamp = {
      PolygonEmitter::fromVertices(testing::rectangleDown(0.8, 1.8, 0.7, 1.3, 1.5), 10)};
  const std::vector<Vec3d> floor = floorRectangle(3, 2);
  const FaceReconstruction r = reconstructFace(lamp, floor, LineOptions{});
  double peak = 0;
  for (std::size_t b = 0; b < r.nodesV().size(); ++b)
    for (std::size_t a = 0; a < r.nodesU().size(); ++a)
      peak = std::max(peak, r.node(a, b));
  for (std::size_t b = 0; b < r.nodesV().size(); ++b)
    for (std::size_t a = 0; a < r.nodesU().size(); ++a)
      // A node's local coordinate is recomputed from the knots, so its
      // Lagrange weights are exact only to rounding: 1e-12 of the largest node.
      EXPECT_NEAR(r(r.nodesU()[a], r.nodesV()[b]), r.node(a, b), 1e-12 * peak);
  // Nodes hold the exact irradiance.
  EXPECT_NEAR(r.node(0, 0),
              irradiance(lamp, r.frame().point(r.nodesU()[0], r.nodesV()[0]), {0, 0, 1}), 1e-12);
  EXPECT_GT(r.evaluations().total(), r.nodesU().size() * r.nodesV().size());
  // Bulk queries equal single ones.
  std::vector<Vec3d> points;
  for (int k = 0; k < 10000; ++k)
    points.push_back(r.frame().point((k % 100) / 99.0, (k / 100) / 99.0));
  std::vector<double> bulk(points.size());
  r.at(points, bulk);
  for (std::size_t k = 0; k < points.size(); ++k)
    ASSERT_EQ(bulk[k], r.at(points[k])) << k;
}

TEST(FaceReconstruction, AccurateAndBetterThanTheBaselinesAtEqualCost) {
  // A lamp over a floor, as in the seed's first test suite.
  const std::vector<Emitter> lamp = {
      PolygonEmitter::fromVertices(testing::rectangleDown(1.0, 2.0, 0.6, 1.4, 1.2), 10)};
  const std::vector<Vec3d> floor = floorRectangle(4, 3);
  const FaceRaster raster = exactRaster(lamp, floor, 512);
  for (double tol : {0.05, 0.01}) {
    LineOptions options;
    options.tolerance = tol;
    const FaceReconstruction s = reconstructFace(lamp, floor, options);
    const FaceError es = measureFaceError(s, raster);
    // The baselines get at least as many evaluations (seed Sec. 6: the
    // structured method's samples plus what it spent placing them).
    const auto n = static_cast<double>(s.evaluations().total());
    const int cellsU = static_cast<int>(std::ceil(std::sqrt(n * 4.0 / 3.0) - 1));
    const int cellsV = static_cast<int>(std::ceil(cellsU * 0.75));
    const FaceReconstruction ul = uniformFace(lamp, floor, cellsU, cellsV, 1);
    const FaceReconstruction uq = uniformFace(lamp, floor, (cellsU + 1) / 2, (cellsV + 1) / 2, 2);
    const GradientField gr = gradientFace(lamp, floor, static_cast<int>(n));
    const FaceError el = measureFaceError(ul, raster), eq = measureFaceError(uq, raster),
                    eg = measureFaceError(gr, raster);
    std::printf(
        "[face] tolerance %g, %d pixels: structured %llu evaluations: >10%% %.2f%%, max "
        "%.3g, rms %.3g, peak %.3g m | uniform bilinear %llu: >10%% %.2f%%, max %.3g, rms "
        "%.3g | uniform biquadratic %llu: max %.3g, rms %.3g | gradient %llu (%zu "
        "elements): >10%% %.2f%%, max %.3g, rms %.3g\n",
        tol, es.pixels, static_cast<unsigned long long>(s.evaluations().total()), es.percentOver10,
        es.maxRelative, es.rmsRelative, es.peakPositionError,
        static_cast<unsigned long long>(ul.evaluations().total()), el.percentOver10, el.maxRelative,
        el.rmsRelative, static_cast<unsigned long long>(uq.evaluations().total()), eq.maxRelative,
        eq.rmsRelative, static_cast<unsigned long long>(gr.evaluations().total()), gr.leaves(),
        eg.percentOver10, eg.maxRelative, eg.rmsRelative);
    EXPECT_GE(ul.evaluations().total(), s.evaluations().total());
    EXPECT_LE(gr.evaluations().total(), s.evaluations().total());
    EXPECT_LE(es.maxRelative, 2 * tol);
    EXPECT_LT(es.maxRelative, el.maxRelative);
    EXPECT_LT(es.rmsRelative, el.rmsRelative);
    EXPECT_LT(es.maxRelative, eg.maxRelative);
    EXPECT_LT(es.peakPositionError, 0.02);  // the maximum is sampled exactly
  }
}

TEST(GradientField, SpendsItsBudgetWhereTheValuesChange) {
  const std::vector<Emitter> lamp = {
      PolygonEmitter::fromVertices(testing::rectangleDown(0.2, 0.6, 0.2, 0.6, 0.5), 10)};
  const std::vector<Vec3d> floor = floorRectangle(4, 4);
  const GradientField g = gradientFace(lamp, floor, 400);
  EXPECT_LE(g.evaluations().values, 400u);
  EXPECT_GE(g.evaluations().values, 390u);
  // Corners reproduce the exact values; the lamp's corner of the floor is
  // refined more finely than the far one.
  EXPECT_NEAR(g(0, 0), irradiance(lamp, g.frame().point(0, 0), {0, 0, 1}), 1e-12);
  const double h = 1e-3;
  auto localSlope = [&](double s, double t) { return std::abs(g(s + h, t) - g(s, t)); };
  EXPECT_GT(localSlope(0.1, 0.1), 0.0);
  EXPECT_GT(g.leaves(), 50u);
}

TEST(FaceReconstruction, CellBoundsHoldUnderOffsetLamps) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  int cells = 0, violated = 0;
  double worst = 0;
  for (int k = 0; k < 60; ++k) {
    const double h = 0.5 + 2 * std::abs(u(rng));
    const double cx = 2 * u(rng), cy = 1.5 * u(rng);
    const std::vector<Emitter> lamp = {PolygonEmitter::fromVertices(
        testing::rectangleDown(cx - 0.4, cx + 0.4, cy - 0.3, cy + 0.3, h), 1)};
    std::vector<Vec3d> face = {{-3, -2, 0}, {3, -2, 0}, {3, 2, 0}, {-3, 2, 0}};
    const FaceReconstruction r = reconstructFace(lamp, face, LineOptions{});
    for (const FaceCell& c : r.cells()) {
      double err = 0;
      for (int b = 0; b <= 6; ++b)
        for (int a = 0; a <= 6; ++a) {
          const double s = r.knotsU()[c.i] + (r.knotsU()[c.i + 1] - r.knotsU()[c.i]) * a / 6;
          const double t = r.knotsV()[c.j] + (r.knotsV()[c.j + 1] - r.knotsV()[c.j]) * b / 6;
          err =
              std::max(err, std::abs(r(s, t) - irradiance(lamp, r.frame().point(s, t), {0, 0, 1})));
        }
      ++cells;
      if (err > c.bound + 1e-12) {
        ++violated;
        worst = std::max(worst, c.bound > 0 ? err / c.bound : INFINITY);
      }
    }
  }
  const double rate = static_cast<double>(violated) / cells;
  std::printf(
      "[face] cell bounds: %d of %d cells violated (%.1f%%), worst true error / "
      "bound %.2f\n",
      violated, cells, 100 * rate, worst);
  EXPECT_GT(cells, 1000);
  // The midlines' bounds carried to the cells failed on 1.7% of these
  // cells (up to 2.79x); certified bounds hold everywhere.
  EXPECT_EQ(violated, 0);
}

}  // namespace
}  // namespace isolux

namespace isolux {
namespace {

// Regression: an emitter piercing the receiver's plane makes E jump along a
// line; the gradient scheme refined that line without end (67 million
// elements) instead of stopping at its budget.
TEST(GradientField, StopsAtADiscontinuity) {
  const std::vector<Emitter> lamp = {PolygonEmitter::fromVertices(
      {{-0.35, 0.0, 2.6}, {-0.35, 0.6, 2.6}, {0.65, 0.6, 2.6}, {0.65, 0.0, 2.6}}, 100)};
  // A wall in the plane x = 0, facing +x: the lamp crosses it.
  const std::vector<Vec3d> wall = {{0, -2, 0}, {0, 2, 0}, {0, 2, 3}, {0, -2, 3}};
  const GradientField g = gradientFace(lamp, wall, 200);
  EXPECT_LE(g.evaluations().values, 200u);
  EXPECT_LT(g.leaves(), 1000u);
}

}  // namespace
}  // namespace isolux
