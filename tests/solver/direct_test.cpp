// Direct light over receiving surfaces: solveDirect agrees with the face
// reconstruction it forwards to, sums its emitters, keeps the receivers'
// order, and spends at most its budget; the uniform grid's cells follow the
// face's aspect ratio within the budget.
#include "solver/direct.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/polygon.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

std::vector<Vec3d> squareDown(double half, double z) {
  return {{-half, -half, z}, {-half, half, z}, {half, half, z}, {half, -half, z}};
}

const std::vector<Emitter> kLamp = {PolygonEmitter::fromVertices(squareDown(0.5, 2.5), 100)};

SurfaceInput floorOf(double x0, double y0, double x1, double y1, std::string name = "floor") {
  return {std::move(name), {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}}, 0.5};
}

TEST(SolveDirect, StructuredIsTheFaceReconstruction) {
  const std::vector<SurfaceInput> receivers = {floorOf(-2, -2, 2, 2)};
  DirectOptions options;
  options.tolerance = 0.02;
  const std::vector<SurfaceSolution> solved = solveDirect(kLamp, receivers, options);
  ASSERT_EQ(solved.size(), 1u);
  LineOptions line;
  line.tolerance = 0.02;
  // One emitter: dominant, on the lines through its maximum and
  // checked over the whole face as solveDirect does.
  FaceReconstruction direct =
      reconstructFace(kLamp, receivers[0].vertices, line, FaceLines::kThroughMaximum);
  direct.verifyCells(kLamp, line, options.verifyRounds);
  const FaceReconstruction& field = solved[0].field;
  EXPECT_EQ(field.knotsU(), direct.knotsU());
  EXPECT_EQ(field.knotsV(), direct.knotsV());
  EXPECT_EQ(field.evaluations().total(), direct.evaluations().total());
  for (double s : {0.0, 0.13, 0.5, 0.77, 1.0})
    for (double t : {0.0, 0.31, 0.5, 0.9})
      EXPECT_EQ(field(s, t), direct(s, t));
  EXPECT_GE(solved[0].seconds, 0);
}

TEST(SolveDirect, SumsEveryEmitterAndKeepsTheReceiversOrder) {
  const std::vector<Emitter> lamps = {
      PolygonEmitter::fromVertices(squareDown(0.5, 2.5), 100),
      DiscEmitter{{1.5, 0.5, 2}, {0, 0, -1}, 0.3, 400},
  };
  std::vector<SurfaceInput> receivers;
  for (int k = 0; k < 12; ++k)
    receivers.push_back(floorOf(-2 + 0.25 * k, -2, 1 + 0.25 * k, 2 + 0.1 * k, std::to_string(k)));
  for (DirectOptions::Method method : {DirectOptions::kStructured, DirectOptions::kUniformLinear,
                                       DirectOptions::kUniformQuadratic}) {
    DirectOptions options;
    options.method = method;
    options.budget = 200;
    const std::vector<SurfaceSolution> solved = solveDirect(lamps, receivers, options);
    ASSERT_EQ(solved.size(), receivers.size());
    for (std::size_t k = 0; k < receivers.size(); ++k) {
      const FaceReconstruction& f = solved[k].field;
      // The frame is the k-th receiver's, and every node holds the exact
      // sum (uniform methods) or the sum of the emitters' own
      // reconstructions, within the tolerance of it (structured: each
      // emitter is dominant, solver/emitter_split.h).
      EXPECT_EQ(f.frame().origin, faceFrame(receivers[k].vertices).origin);
      const double allowed = method == DirectOptions::kStructured ? options.tolerance : 1e-12;
      for (std::size_t b = 0; b < f.nodesV().size(); b += 3)
        for (std::size_t a = 0; a < f.nodesU().size(); a += 3) {
          const double e =
              irradiance(lamps, f.frame().point(f.nodesU()[a], f.nodesV()[b]), {0, 0, 1});
          EXPECT_NEAR(f.node(a, b), e, allowed * e);
        }
      if (method == DirectOptions::kStructured) {
        EXPECT_EQ(solved[k].split.dominant.size(), 2u);
      }
    }
  }
}

// Back-face and horizon culling: an emitter that cannot light a receiver
// is left out of its reconstruction, which is then bit for bit the one
// without it; the kernel of such a pair is zero everywhere on the receiver.
TEST(SolveDirect, EmittersThatCannotLightAReceiverAreLeftOut) {
  const std::vector<Vec3d> floor = floorOf(-2, -2, 2, 2).vertices;
  // Under the floor facing down; above it facing up; in the ceiling's plane
  // (a panel set in a ceiling, for the ceiling as receiver); the lamp.
  const Emitter below = PolygonEmitter::fromVertices(squareDown(0.5, -1), 50);
  const Emitter facingUp = PolygonEmitter::fromVertices(
      {{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}}, 50);
  const Emitter disc = DiscEmitter{{0, 0, -0.5}, {0, 0, 1}, 0.3, 20};
  EXPECT_TRUE(canLight(kLamp[0], floor));
  EXPECT_FALSE(canLight(below, floor));
  EXPECT_FALSE(canLight(facingUp, floor));
  EXPECT_FALSE(canLight(disc, floor));
  const std::vector<Vec3d> ceiling = {{-2, -2, 2.5}, {-2, 2, 2.5}, {2, 2, 2.5}, {2, -2, 2.5}};
  EXPECT_FALSE(canLight(kLamp[0], ceiling));
  // Their kernel is zero on the receiver, so leaving them out changes nothing.
  for (const Emitter& e : {below, facingUp, disc})
    for (const Vec3d& p : {Vec3d{0.3, -1.2, 0}, Vec3d{-1.9, 1.9, 0}})
      EXPECT_EQ(irradiance(e, p, {0, 0, 1}), 0.0);

  const std::vector<SurfaceInput> receivers = {floorOf(-2, -2, 2, 2)};
  const std::vector<Emitter> all = {kLamp[0], below, facingUp, disc};
  const std::vector<SurfaceSolution> alone = solveDirect(kLamp, receivers, {});
  const std::vector<SurfaceSolution> culled = solveDirect(all, receivers, {});
  EXPECT_EQ(culled[0].culledEmitters, 3u);
  EXPECT_EQ(alone[0].culledEmitters, 0u);
  for (const Vec3d& p : {Vec3d{0.3, -1.2, 0}, Vec3d{-1.9, 1.9, 0}, Vec3d{0, 0, 0}})
    EXPECT_EQ(culled[0].field.at(p), alone[0].field.at(p));
}

TEST(SolveDirect, UniformMethodsStayWithinTheBudget) {
  const std::vector<SurfaceInput> receivers = {floorOf(-2, -2, 2, 2), floorOf(-3, -1, 3, 1),
                                               floorOf(0, 0, 0.05, 4)};
  for (int budget : {9, 50, 99, 100, 1001}) {
    for (DirectOptions::Method method :
         {DirectOptions::kUniformLinear, DirectOptions::kUniformQuadratic}) {
      DirectOptions options;
      options.method = method;
      options.budget = budget;
      const int degree = method == DirectOptions::kUniformLinear ? 1 : 2;
      for (const SurfaceSolution& s : solveDirect(kLamp, receivers, options)) {
        const EvaluationCounts& e = s.field.evaluations();
        EXPECT_EQ(e.derivatives, 0u);
        EXPECT_EQ(e.values, s.field.nodesU().size() * s.field.nodesV().size());
        EXPECT_LE(e.values, static_cast<std::uint64_t>(budget));
        for (const FaceCell& c : s.field.cells()) {
          EXPECT_EQ(c.degreeU, degree);
          EXPECT_EQ(c.degreeV, degree);
        }
      }
    }
  }
}

TEST(UniformGrid, SquareCellsWithinTheSamples) {
  // A square face: the largest n x n grid that fits.
  UniformGrid g = uniformGrid(4, 4, 1, 100);
  EXPECT_EQ(g.cellsU, 9);
  EXPECT_EQ(g.cellsV, 9);
  g = uniformGrid(4, 4, 2, 100);  // (2n + 1)^2 <= 100: n = 4
  EXPECT_EQ(g.cellsU, 4);
  EXPECT_EQ(g.cellsV, 4);
  // 3 : 1, either way round.
  g = uniformGrid(6, 2, 1, 100);
  EXPECT_EQ(g.cellsU, 15);
  EXPECT_EQ(g.cellsV, 5);
  g = uniformGrid(2, 6, 1, 100);
  EXPECT_EQ(g.cellsU, 5);
  EXPECT_EQ(g.cellsV, 15);
  // The smallest budget: one cell.
  g = uniformGrid(1, 1, 2, 9);
  EXPECT_EQ(g.cellsU * g.cellsV, 1);
  // Too thin for square cells: one row, as many cells as fit.
  g = uniformGrid(1000, 1, 1, 100);
  EXPECT_EQ(g.cellsV, 1);
  EXPECT_EQ(g.cellsU, 49);
  g = uniformGrid(1, 1e300, 2, 21);
  EXPECT_EQ(g.cellsU, 1);
  EXPECT_EQ(g.cellsV, 3);
}

TEST(UniformGrid, NeverExceedsTheSamplesAndFollowsTheAspect) {
  for (double aspect : {1.0, 1.3, 2.0, 7.5, 40.0}) {
    for (int degree : {1, 2}) {
      for (long long samples : {9LL, 10LL, 64LL, 500LL, 4097LL, 1000000LL}) {
        const UniformGrid g = uniformGrid(aspect, 1, degree, samples);
        const long long nodes = (g.cellsU * degree + 1LL) * (g.cellsV * degree + 1LL);
        EXPECT_LE(nodes, samples) << aspect << " " << degree << " " << samples;
        if (g.cellsV > 1) {
          // Cells within rounding of square: cellsU = round(aspect cellsV).
          EXPECT_EQ(g.cellsU, std::max(1L, std::lround(aspect * g.cellsV)));
        }
      }
    }
  }
}

// Regression (found against the Cornell box's path-traced reference:
// `left_wall #1`, 1 cm under the light's plane, 49% off while the field
// claimed the tolerance): the red wall's lower triangle has its top edge in
// the light's plane, where the irradiance falls to zero, and its longest
// edge is the diagonal, so the tensor cells ran at 45 degrees to that kink.
// The frame now follows the emitter's plane where it meets the receiver.
TEST(SolveDirect, GridFollowsTheEmittersPlaneWhereItMeetsTheReceiver) {
  const std::vector<Emitter> light = {PolygonEmitter::fromVertices({{0.343, 0.5488, 0.227},
                                                                    {0.343, 0.5488, 0.332},
                                                                    {0.213, 0.5488, 0.332},
                                                                    {0.213, 0.5488, 0.227}},
                                                                   1)};
  const SurfaceInput wall{
      "left_wall #1", {{0.5528, 0, 0}, {0.556, 0.5488, 0.5592}, {0.556, 0.5488, 0}}, 0.5};
  const SurfaceSolution s = solveDirect(light, {&wall, 1}, {})[0];
  // u along the light's plane (y constant) on the wall.
  EXPECT_LT(std::abs(s.field.frame().u.y), 1e-9);
  const Vec3d n = normalize(newellNormal(wall.vertices));
  double worst = 0;
  for (double below : {0.0104, 0.02})
    for (double z : {0.2, 0.298, 0.4}) {
      const double y = 0.5488 - below;
      const Vec3d& a = wall.vertices[0];
      const double x = a.x - (n.y * (y - a.y) + n.z * (z - a.z)) / n.x;
      const Vec3d p{x, y, z};
      const double exact = irradiance(light, p, n);
      worst = std::max(worst, std::abs(s.field.at(p) - exact) / exact);
    }
  EXPECT_LT(worst, 0.05);
  // Aligned: 184 cells. At 45 degrees the whole-face check alone needed
  // 30,360 cells (4 rounds) and still had 207 cells beyond the tolerance.
  EXPECT_LT(s.field.cells().size(), 2000u);
}

}  // namespace
}  // namespace isolux
