// The certified cell bounds of face reconstructions (sampling/face_bounds.h):
// the derivative bounds against the kernel's exact derivatives at random
// points of random cells, the interpolation bounds against the true error
// of interpolants of exact node values, and whole reconstructions of random
// lamp-over-receiver faces against the exact kernel, cell by cell.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <variant>

#include "helpers.h"
#include "sampling/face_bounds.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

// A random lamp (rectangle, convex polygon or disc, tilted up to 70
// degrees, sometimes low enough that its plane crosses the receiver or it
// dips below the receiver's plane) over the z = 0 plane.
Emitter randomLamp(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double size = 0.1 + 1.4 * u(rng);
  const double height = 0.3 + 2.7 * u(rng);
  const Vec3d centre{4 * u(rng) - 2, 3 * u(rng) - 1.5, height};
  // Tilt: rotate the downward-facing lamp about a random horizontal axis.
  const double tilt = 1.2 * u(rng) * u(rng), phi = 2 * std::numbers::pi * u(rng);
  const Vec3d axis{std::cos(phi), std::sin(phi), 0};
  auto rotate = [&](const Vec3d& p) {
    // Rodrigues about `axis` by `tilt`.
    return p * std::cos(tilt) + cross(axis, p) * std::sin(tilt) +
           axis * (dot(axis, p) * (1 - std::cos(tilt)));
  };
  const int kind = static_cast<int>(3 * u(rng));
  if (kind == 2) {
    DiscEmitter d;
    d.center = centre;
    d.normal = normalize(rotate({0, 0, -1}));
    d.radius = 0.5 * size;
    d.radiance = 1 + 9 * u(rng);
    return d;
  }
  std::vector<Vec3d> v =
      kind == 0 ? testing::rectangleDown(-0.5 * size, 0.5 * size, -0.35 * size, 0.35 * size, 0)
                : testing::randomConvexDown(rng, 3 + static_cast<int>(4 * u(rng)), 0.5 * size);
  for (Vec3d& p : v)
    p = centre + rotate(p);
  return PolygonEmitter::fromVertices(v, 1 + 9 * u(rng));
}

// A random receiver rectangle in the z = 0 plane, facing up, turned about z.
std::vector<Vec3d> randomReceiver(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const double w = 0.5 + 3.5 * u(rng), h = 0.3 + 2.7 * u(rng), a = std::numbers::pi * u(rng);
  const Vec3d eu{std::cos(a), std::sin(a), 0}, ev{-std::sin(a), std::cos(a), 0};
  const Vec3d o = eu * (-0.5 * w) + ev * (-0.5 * h);
  return {o, o + eu * w, o + eu * w + ev * h, o + ev * h};
}

TEST(CellDerivativeBounds, HoldAtRandomPointsOfRandomCells) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(0, 1);
  int smooth = 0, checks = 0;
  double worstUu = 0, worstVv = 0, worstUpper = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::vector<Emitter> lamp = {randomLamp(rng)};
    const FaceFrame frame = faceFrame(randomReceiver(rng));
    const double ws = std::pow(10.0, -2 * u(rng)), wt = std::pow(10.0, -2 * u(rng));
    const double s0 = (1 - ws) * u(rng), t0 = (1 - wt) * u(rng);
    const CellDerivativeBounds b = cellDerivativeBounds(lamp, frame, s0, s0 + ws, t0, t0 + wt);
    smooth += b.smooth;
    for (int q = 0; q < 8; ++q) {
      const Vec3d p = frame.point(s0 + ws * u(rng), t0 + wt * u(rng));
      const LineDerivatives du = irradianceAlongLine(lamp[0], p, frame.u, frame.normal, 0);
      const LineDerivatives dv = irradianceAlongLine(lamp[0], p, frame.v, frame.normal, 0);
      ++checks;
      ASSERT_LE(du.value, b.upper * (1 + 1e-12) + 1e-300) << k;
      worstUpper = std::max(worstUpper, du.value / b.upper);
      if (!b.smooth) continue;
      ASSERT_LE(std::abs(du.second), b.uu * (1 + 1e-9) + 1e-300) << k;
      ASSERT_LE(std::abs(dv.second), b.vv * (1 + 1e-9) + 1e-300) << k;
      if (b.uu > 0) worstUu = std::max(worstUu, std::abs(du.second) / b.uu);
      if (b.vv > 0) worstVv = std::max(worstVv, std::abs(dv.second) / b.vv);
    }
  }
  std::printf(
      "[bounds] %d cells (%d smooth), %d points: largest |E_uu| / bound %.3f, |E_vv| / bound "
      "%.3f, E / upper %.3f\n",
      3000, smooth, checks, worstUu, worstVv, worstUpper);
  EXPECT_GT(smooth, 1500);
  // The bounds are not vacuous: somewhere they are within 3x of the truth.
  EXPECT_GT(worstUu, 0.3);
  EXPECT_GT(worstVv, 0.3);
}

// The tensor Lagrange interpolant of degrees (du, dv) of exact node values
// on a cell, and its largest error at 9 x 9 points, against the bound.
TEST(CellErrorBound, HoldsForBilinearBiquadraticAndMixedInterpolants) {
  std::mt19937_64 rng(2019);
  std::uniform_real_distribution<double> u(0, 1);
  int cells = 0;
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::vector<Emitter> lamp = {randomLamp(rng)};
    const FaceFrame frame = faceFrame(randomReceiver(rng));
    const double ws = std::pow(10.0, -1.5 * u(rng) - 0.3), wt = std::pow(10.0, -1.5 * u(rng) - 0.3);
    const double s0 = (1 - ws) * u(rng), t0 = (1 - wt) * u(rng);
    const CellDerivativeBounds b = cellDerivativeBounds(lamp, frame, s0, s0 + ws, t0, t0 + wt);
    for (int du = 1; du <= 2; ++du)
      for (int dv = 1; dv <= 2; ++dv) {
        double node[3][3];
        double lo = INFINITY, hi = -INFINITY;
        for (int b2 = 0; b2 <= dv; ++b2)
          for (int a = 0; a <= du; ++a) {
            node[a][b2] =
                irradiance(lamp, frame.point(s0 + ws * a / du, t0 + wt * b2 / dv), frame.normal);
            lo = std::min(lo, node[a][b2]);
            hi = std::max(hi, node[a][b2]);
          }
        auto weights = [](int degree, double x, double(&w)[3]) {
          if (degree == 1) {
            w[0] = 1 - x;
            w[1] = x;
          } else {
            w[0] = 2 * (x - 0.5) * (x - 1);
            w[1] = -4 * x * (x - 1);
            w[2] = 2 * x * (x - 0.5);
          }
        };
        double err = 0;
        for (int j = 0; j <= 8; ++j)
          for (int i = 0; i <= 8; ++i) {
            double wu[3], wv[3];
            weights(du, i / 8.0, wu);
            weights(dv, j / 8.0, wv);
            double p = 0;
            for (int b2 = 0; b2 <= dv; ++b2)
              for (int a = 0; a <= du; ++a)
                p += wu[a] * wv[b2] * node[a][b2];
            const double e =
                irradiance(lamp, frame.point(s0 + ws * i / 8, t0 + wt * j / 8), frame.normal);
            err = std::max(err, std::abs(p - e));
          }
        const double bound = cellErrorBound(b, du, dv, ws * frame.width, wt * frame.height, lo, hi);
        ++cells;
        ASSERT_LE(err, bound * (1 + 1e-9) + 1e-12 * hi) << k << " degrees " << du << dv;
        if (bound > 0) worst = std::max(worst, err / bound);
      }
  }
  std::printf("[bounds] %d interpolants: largest true error / bound %.3f\n", cells, worst);
  EXPECT_GT(worst, 0.1);
}

// Whole reconstructions: every cell's true error (at 5 x 5 points of the
// cell) within its bound, and every point within the tolerance rule.
TEST(FaceReconstruction, CertifiedBoundsHoldOnRandomFaces) {
  std::mt19937_64 rng(1919);
  int cells = 0, faces = 0, overTolerance = 0, points = 0, unmet = 0, unconverged = 0;
  double worstRatio = 0, worstRelative = 0;
  for (const double tolerance : {0.2, 0.05, 0.01}) {
    for (int k = 0; k < 30; ++k) {
      const std::vector<Emitter> lamp = {randomLamp(rng)};
      const std::vector<Vec3d> face = randomReceiver(rng);
      LineOptions options;
      options.tolerance = tolerance;
      // The frame along the line where the lamp's plane meets the
      // receiver's, as the solver aligns it (solver/direct.cpp).
      const Vec3d m = std::visit([](const auto& x) { return x.normal; }, lamp[0]);
      const Vec3d along = cross(Vec3d{0, 0, 1}, m);
      const FaceReconstruction r = reconstructFace(lamp, face, options, FaceLines::kMidlines,
                                                   length(along) > 1e-6 ? &along : nullptr);
      ++faces;
      const int unmetBefore = unmet;
      double peak = 0;
      for (std::size_t b = 0; b < r.nodesV().size(); ++b)
        for (std::size_t a = 0; a < r.nodesU().size(); ++a)
          peak = std::max(peak, r.node(a, b));
      for (const FaceCell& c : r.cells()) {
        ASSERT_TRUE(c.certified);
        // The cell's rule (face_reconstruction.h): its bound within the
        // tolerance of a lower bound on E over it, or the floor. Cells
        // that the refinement left beyond it (at its limits) are counted
        // apart.
        double lo = INFINITY, hi = -INFINITY;
        for (int b = 0; b <= c.degreeV; ++b)
          for (int a = 0; a <= c.degreeU; ++a) {
            const double x =
                r(r.knotsU()[c.i] + (r.knotsU()[c.i + 1] - r.knotsU()[c.i]) * a / c.degreeU,
                  r.knotsV()[c.j] + (r.knotsV()[c.j + 1] - r.knotsV()[c.j]) * b / c.degreeV);
            lo = std::min(lo, x);
            hi = std::max(hi, x);
          }
        const double lower =
            std::max(0.0, interpolantLowerBound(c.degreeU, c.degreeV, lo, hi) - c.bound);
        const bool meetsRule = c.bound <= tolerance * std::max(lower, options.floor * peak);
        unmet += !meetsRule;
        double err = 0;
        for (int b = 0; b <= 4; ++b)
          for (int a = 0; a <= 4; ++a) {
            const double s = r.knotsU()[c.i] + (r.knotsU()[c.i + 1] - r.knotsU()[c.i]) * a / 4;
            const double t = r.knotsV()[c.j] + (r.knotsV()[c.j + 1] - r.knotsV()[c.j]) * b / 4;
            const double e = irradiance(lamp, r.frame().point(s, t), r.frame().normal);
            const double d = std::abs(r(s, t) - e);
            err = std::max(err, d);
            ++points;
            const double rel = d / std::max(e, options.floor * peak);
            if (!meetsRule) continue;
            worstRelative = std::max(worstRelative, rel / tolerance);
            overTolerance += rel > tolerance * (1 + 1e-9);
          }
        ++cells;
        ASSERT_LE(err, c.bound * (1 + 1e-9) + 1e-12 * peak)
            << "face " << k << " cell " << c.i << "," << c.j;
        if (c.bound > 0) worstRatio = std::max(worstRatio, err / c.bound);
      }
      unconverged += unmet > unmetBefore;
    }
  }
  std::printf(
      "[bounds] %d faces (%d stopped at the cell limit), %d cells (%d left beyond the rule): "
      "largest true error / bound %.3f; "
      "in the others %d of %d points beyond the tolerance, largest relative error / tolerance "
      "%.3f\n",
      faces, unconverged, cells, unmet, worstRatio, overTolerance, points, worstRelative);
  EXPECT_GT(cells, 5000);
  // Lamps low over a receiver (0.4 m over 3 m) need finer tensor grids
  // than the cell limit allows; their cells keep bounds that hold.
  EXPECT_LE(unconverged, faces / 20);
  EXPECT_EQ(overTolerance, 0);
}

}  // namespace
}  // namespace isolux
