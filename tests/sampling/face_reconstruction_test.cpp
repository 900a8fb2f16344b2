// Tensor-product reconstruction on receiver faces (seed Sec. 4.2): frames,
// exact reproduction of the nodes, accuracy against the exact kernel on a
// dense raster, the equal-cost uniform baseline, and how often the cell
// bound estimates fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "helpers.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

std::vector<Vec3d> floorRectangle(double w, double h) {
  return {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};  // facing up
}

double exactAt(std::span<const Emitter> emitters, const Vec3d& p, const Vec3d& n) {
  double e = 0;
  for (const Emitter& em : emitters)
    e += irradiance(em, p, n);
  return e;
}

struct RasterError {
  double maxRelative = 0, rms = 0;
};

// |P - E| / max(E, floor E_max) over an n x n raster of the frame's
// rectangle (the face is the rectangle in these tests).
RasterError rasterError(const FaceReconstruction& r, std::span<const Emitter> emitters, int n,
                        double floor) {
  std::vector<double> exact(n * n), approx(n * n);
  double peak = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double s = (i + 0.5) / n, t = (j + 0.5) / n;
      exact[j * n + i] = exactAt(emitters, r.frame().point(s, t), r.frame().normal);
      approx[j * n + i] = r(s, t);
      peak = std::max(peak, exact[j * n + i]);
    }
  RasterError e;
  double sum = 0;
  for (int k = 0; k < n * n; ++k) {
    const double rel = std::abs(approx[k] - exact[k]) / std::max(exact[k], floor * peak);
    e.maxRelative = std::max(e.maxRelative, rel);
    sum += rel * rel;
  }
  e.rms = std::sqrt(sum / (n * n));
  return e;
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
  for (std::size_t b = 0; b < r.nodesV().size(); ++b)
    for (std::size_t a = 0; a < r.nodesU().size(); ++a)
      EXPECT_NEAR(r(r.nodesU()[a], r.nodesV()[b]), r.node(a, b), 1e-12 * r.node(a, b) + 1e-15);
  // Nodes hold the exact irradiance.
  EXPECT_NEAR(r.node(0, 0), exactAt(lamp, r.frame().point(r.nodesU()[0], r.nodesV()[0]), {0, 0, 1}),
              1e-12);
  EXPECT_GT(r.evaluations().total(), r.nodesU().size() * r.nodesV().size());
}

TEST(FaceReconstruction, AccurateAndBetterThanUniformAtEqualCost) {
  // A lamp over a floor, as in the seed's first test suite.
  const std::vector<Emitter> lamp = {
      PolygonEmitter::fromVertices(testing::rectangleDown(1.0, 2.0, 0.6, 1.4, 1.2), 10)};
  const std::vector<Vec3d> floor = floorRectangle(4, 3);
  for (double tol : {0.05, 0.01}) {
    LineOptions options;
    options.tolerance = tol;
    const FaceReconstruction s = reconstructFace(lamp, floor, options);
    const RasterError es = rasterError(s, lamp, 512, options.floor);
    // Uniform bilinear with at least as many evaluations (seed Sec. 6).
    const auto n = static_cast<double>(s.evaluations().total());
    const int cells = static_cast<int>(std::ceil(std::sqrt(n * 4.0 / 3.0) - 1));
    const int cellsV = static_cast<int>(std::ceil(cells * 0.75));
    const FaceReconstruction u = uniformFace(lamp, floor, cells, cellsV, 1);
    const RasterError eu = rasterError(u, lamp, 512, options.floor);
    std::printf(
        "[face] tolerance %g: structured %llu evaluations, %zu cells, max rel %.3g, rms "
        "%.3g; uniform bilinear %llu evaluations, max rel %.3g, rms %.3g\n",
        tol, static_cast<unsigned long long>(s.evaluations().total()), s.cells().size(),
        es.maxRelative, es.rms, static_cast<unsigned long long>(u.evaluations().total()),
        eu.maxRelative, eu.rms);
    EXPECT_GE(u.evaluations().total(), s.evaluations().total());
    EXPECT_LE(es.maxRelative, 2 * tol);
    EXPECT_LT(es.maxRelative, eu.maxRelative);
  }
}

TEST(FaceReconstruction, HowOftenTheCellBoundEstimatesFail) {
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
          err = std::max(err, std::abs(r(s, t) - exactAt(lamp, r.frame().point(s, t), {0, 0, 1})));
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
      "[face] cell bound estimates: %d of %d cells violated (%.1f%%), worst true error / "
      "estimate %.2f\n",
      violated, cells, 100 * rate, worst);
  EXPECT_GT(cells, 1000);
  EXPECT_LT(rate, 0.05);  // measured 1.7% (BENCHMARKS.md); a regression guard
}

}  // namespace
}  // namespace isolux
