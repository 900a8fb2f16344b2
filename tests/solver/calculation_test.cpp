// Calculation surfaces at the solver level: the EN 12464-1 grid rule
// (spacings, counts, centres, polygons), and the certified minimum against
// closed forms and dense exact evaluation (a square source parallel over a
// plane; a non-convex receiver; two sources with a minimum between them; a
// quadratic triangle with its minimum inside).
#include <gtest/gtest.h>

#include <cmath>

#include "sampling/irradiance.h"
#include "solver/calculation_grid.h"
#include "solver/certified_minimum.h"
#include "solver/direct.h"
#include "solver/face_mesh.h"

namespace isolux {
namespace {

// G = E / L at a point under a corner of an a x b rectangle parallel to
// the receiver at height h (the differential-area form factor times pi).
double cornerFactor(double a, double b, double h) {
  const double A = a / h, B = b / h;
  return 0.5 * (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B)));
}

// G at (x, y) under the square [0, a]^2 at height h, the point's foot inside
// it: the four corner rectangles the foot cuts it into.
double squareFactor(double a, double h, double x, double y) {
  return cornerFactor(x, y, h) + cornerFactor(a - x, y, h) + cornerFactor(x, a - y, h) +
         cornerFactor(a - x, a - y, h);
}

std::vector<Vec3d> rectangle(double x0, double y0, double x1, double y1, double z) {
  return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
}

std::vector<Vec3d> facingDown(std::vector<Vec3d> up) {
  return {up.rbegin(), up.rend()};
}

// --- the grid rule ---------------------------------------------------------

TEST(CalculationGrid, SpacingFollowsEn12464) {
  EXPECT_NEAR(en12464GridSpacing(1), 0.2, 1e-15);
  EXPECT_NEAR(en12464GridSpacing(10), 1.0, 1e-14);
  EXPECT_NEAR(en12464GridSpacing(100), 5.0, 1e-13);
  // 0.2 x 5^log10(50) = 0.2 x 50^log10(5)
  EXPECT_NEAR(en12464GridSpacing(50), 0.2 * std::pow(50.0, std::log10(5.0)), 1e-13);
  EXPECT_DOUBLE_EQ(en12464GridSpacing(1000), 10.0);  // 25 m by the formula, capped
  EXPECT_DOUBLE_EQ(en12464GridSpacing(1e6), 10.0);
}

TEST(CalculationGrid, RoomOfSixByFour) {
  // d = 6 m (6 / 4 < 2): p = 0.2 x 5^log10(6) = 0.6998 m, ceil(6 / p) = 9
  // cells of 2/3 m; across, ceil(4 / (2/3)) = 6.
  const std::optional<CalculationGrid> g = calculationGrid(rectangle(0, 0, 6, 4, 0.8));
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->spacing, 0.2 * std::pow(5.0, std::log10(6.0)), 1e-14);
  EXPECT_EQ(g->cellsU, 9);
  EXPECT_EQ(g->cellsV, 6);
  EXPECT_NEAR(g->cellU, 6.0 / 9, 1e-14);
  EXPECT_NEAR(g->cellV, 4.0 / 6, 1e-14);
  ASSERT_EQ(g->points.size(), 54u);
  // Cell centres, starting half a cell in from the corner, on the plane.
  EXPECT_NEAR(g->points[0].x, 1.0 / 3, 1e-12);
  EXPECT_NEAR(g->points[0].y, 1.0 / 3, 1e-12);
  EXPECT_NEAR(g->points[0].z, 0.8, 1e-15);
  EXPECT_NEAR(g->points.back().x, 6 - 1.0 / 3, 1e-12);
  EXPECT_NEAR(g->points.back().y, 4 - 1.0 / 3, 1e-12);
}

TEST(CalculationGrid, LongAreaMeasuresItsShorterSide) {
  // 10 x 5 m: the longer side is twice the shorter, so d = 5 m: p = 0.6170,
  // ceil(5 / p) = 9 cells of 5/9 m; along 10 m exactly 18 of them (the exact
  // quotient adds no cell).
  const std::optional<CalculationGrid> g = calculationGrid(rectangle(0, 0, 10, 5, 0));
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->spacing, 0.2 * std::pow(5.0, std::log10(5.0)), 1e-14);
  EXPECT_EQ(g->cellsU * g->cellsV, 9 * 18);
  EXPECT_NEAR(std::min(g->cellU, g->cellV), 5.0 / 9, 1e-12);
  EXPECT_NEAR(std::max(g->cellU, g->cellV), 10.0 / 18, 1e-12);
  EXPECT_EQ(g->points.size(), 162u);
}

TEST(CalculationGrid, GivenSpacingAndNonConvexPolygon) {
  // An L of 4 x 4 m less its 2 x 2 m north-east quarter, 1 m cells: 12 of
  // the 16 centres lie inside.
  const std::vector<Vec3d> l = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {2, 2, 0}, {2, 4, 0}, {0, 4, 0}};
  const std::optional<CalculationGrid> g = calculationGrid(l, 1.0);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->spacing, 1.0);
  EXPECT_EQ(g->cellsU * g->cellsV, 16);
  ASSERT_EQ(g->points.size(), 12u);
  for (const Vec3d& p : g->points) {
    EXPECT_FALSE(p.x > 2 && p.y > 2) << p.x << ", " << p.y;
    EXPECT_NEAR(p.x - std::floor(p.x), 0.5, 1e-12);
    EXPECT_NEAR(p.y - std::floor(p.y), 0.5, 1e-12);
  }
}

TEST(CalculationGrid, ScaledRoomsKeepTheRule) {
  // A 6 x 4 mm sample and a 600 x 400 m hall: the rule's p for each d, and
  // cells as near square as before.
  for (double scale : {1e-3, 100.0}) {
    SCOPED_TRACE(scale);
    const std::optional<CalculationGrid> g =
        calculationGrid(rectangle(0, 0, 6 * scale, 4 * scale, 0));
    ASSERT_TRUE(g);
    EXPECT_NEAR(g->spacing, en12464GridSpacing(6 * scale), 1e-12 * g->spacing);
    const long long n = static_cast<long long>(std::ceil(6 * scale / g->spacing - 1e-9));
    EXPECT_EQ(g->cellsU, n);
    EXPECT_EQ(g->points.size(), static_cast<std::size_t>(g->cellsU) * g->cellsV);
    EXPECT_LT(std::max(g->cellU, g->cellV) / std::min(g->cellU, g->cellV), 2.0);
  }
}

TEST(CalculationGrid, RefusesTooManyCells) {
  EXPECT_FALSE(calculationGrid(rectangle(0, 0, 100, 100, 0), 0.01));
  EXPECT_TRUE(calculationGrid(rectangle(0, 0, 100, 100, 0), 0.1));
}

// --- the certified minimum -------------------------------------------------

struct Solved {
  std::vector<Emitter> emitters;
  std::vector<Vec3d> polygon;
  SurfaceSolution solution;
};

Solved solve(std::vector<Emitter> emitters, std::vector<Vec3d> polygon, double tolerance) {
  DirectOptions options;
  options.tolerance = tolerance;
  const std::vector<SurfaceInput> receivers = {{"plane", polygon, 0}};
  std::vector<SurfaceSolution> solved = solveDirect(emitters, receivers, options);
  return {std::move(emitters), std::move(polygon), std::move(solved[0])};
}

// The certified minimum of the solve, refined, the kernel its exact value.
std::optional<CertifiedMinimum> certifiedExactly(const Solved& s, double tolerance) {
  const Vec3d n = s.solution.field.frame().normal;
  const ExactDirect exact = [&s, n](const Vec3d& p) { return irradiance(s.emitters, p, n); };
  MinimumRefinement refinement;
  refinement.emitters = s.emitters;
  refinement.tolerance = tolerance;
  return certifiedMinimum(s.solution.field, s.polygon, nullptr, &exact, refinement);
}

// The smallest exact E at the n x n points of the polygon's bounding box
// that lie strictly inside it and at n points along each of its edges
// (vertices included), and where.
double denseMinimum(const Solved& s, int n, Vec3d* where = nullptr) {
  const FaceFrame& f = s.solution.field.frame();
  double best = 1e300;
  const auto consider = [&](const Vec3d& p) {
    const double e = irradiance(s.emitters, p, f.normal);
    if (e < best) {
      best = e;
      if (where) *where = p;
    }
  };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      if (insidePolygon(f, s.polygon, u, v)) consider(f.point(u, v));
    }
  for (std::size_t k = 0; k < s.polygon.size(); ++k) {
    const Vec3d a = s.polygon[k], b = s.polygon[(k + 1) % s.polygon.size()];
    for (int i = 0; i < n; ++i)
      consider(a + (b - a) * (static_cast<double>(i) / n));
  }
  return best;
}

TEST(CertifiedMinimum, SquareSourceOverPlaneHasItsMinimumAtACorner) {
  // A 1 m square of L = 100 W/(m^2 sr) 1 m above a receiver of the same
  // square: the minimum is at the corners, L G with G the corner factor of
  // the whole source.
  const double L = 100, h = 1;
  const double tolerance = 0.05;
  const Solved s = solve({PolygonEmitter::fromVertices(facingDown(rectangle(0, 0, 1, 1, h)), L)},
                         rectangle(0, 0, 1, 1, 0), tolerance);
  const double corner = L * cornerFactor(1, 1, h);
  // The closed form and the kernel agree (the oracle's own check).
  ASSERT_NEAR(irradiance(s.emitters, {0, 0, 0}, {0, 0, 1}), corner, 1e-12 * corner);
  ASSERT_NEAR(irradiance(s.emitters, {0.3, 0.6, 0}, {0, 0, 1}), L * squareFactor(1, h, 0.3, 0.6),
              1e-12 * corner);
  // From the solve's cells alone: the corner lies inside, in an interval
  // about two cell bounds wide.
  const std::optional<CertifiedMinimum> coarse = certifiedMinimum(s.solution.field, s.polygon);
  ASSERT_TRUE(coarse);
  EXPECT_LE(coarse->lower, corner);
  EXPECT_GE(coarse->upper, corner);
  EXPECT_EQ(coarse->refinedCells, 0u);
  // Refined where the minimum may lie, with the exact value as the upper
  // bound: narrower than the tolerance.
  const std::optional<CertifiedMinimum> m = certifiedExactly(s, tolerance);
  ASSERT_TRUE(m);
  EXPECT_LE(m->upper - m->lower, coarse->upper - coarse->lower);
  EXPECT_LE(m->lower, corner);
  EXPECT_GE(m->upper, corner);
  EXPECT_LT(m->upper - m->lower, tolerance * corner);
  // At one of the four corners.
  const double toCorner =
      std::hypot(std::min(m->where.x, 1 - m->where.x), std::min(m->where.y, 1 - m->where.y));
  EXPECT_LT(toCorner, 0.05) << m->where.x << ", " << m->where.y;
  // Dense exact evaluation finds nothing lower than the corner.
  EXPECT_NEAR(denseMinimum(s, 200), corner, 1e-12 * corner);
}

TEST(CertifiedMinimum, ScaleExtremesKeepTheCornerValue) {
  // Irradiance from a polygon depends on angles only: the scene scaled by
  // 1e-4 or 1e4 has the same corner value, and the interval still holds it
  // and stays narrower than the tolerance (no absolute length inside).
  const double L = 100, tolerance = 0.05;
  const double corner = L * cornerFactor(1, 1, 1);
  for (double scale : {1e-4, 1e4}) {
    SCOPED_TRACE(scale);
    const Solved s =
        solve({PolygonEmitter::fromVertices(facingDown(rectangle(0, 0, scale, scale, scale)), L)},
              rectangle(0, 0, scale, scale, 0), tolerance);
    const std::optional<CertifiedMinimum> m = certifiedExactly(s, tolerance);
    ASSERT_TRUE(m);
    EXPECT_LE(m->lower, corner);
    EXPECT_GE(m->upper, corner);
    EXPECT_LT(m->upper - m->lower, tolerance * corner);
  }
}

TEST(CertifiedMinimum, NonConvexReceiverClipsItsCells) {
  // An L-shaped floor under a source over its corner: the minimum is at
  // the far end of an arm. The cut-out north-east part, farther from the
  // source and darker, is not part of the floor: the bounds are the L's.
  const double L = 50;
  const std::vector<Vec3d> l = {{0, 0, 0},     {4, 0, 0},   {4, 1.5, 0},
                                {1.5, 1.5, 0}, {1.5, 4, 0}, {0, 4, 0}};
  const double tolerance = 0.02;
  const Solved s =
      solve({PolygonEmitter::fromVertices(facingDown(rectangle(0.2, 0.2, 1.0, 1.0, 1.2)), L)}, l,
            tolerance);
  Vec3d where;
  const double truth = denseMinimum(s, 400, &where);
  const std::optional<CertifiedMinimum> m = certifiedExactly(s, tolerance);
  ASSERT_TRUE(m);
  EXPECT_LE(m->lower, truth);
  EXPECT_GE(m->upper, truth);
  EXPECT_LT(m->upper - m->lower, tolerance * truth);
  // The bounding rectangle's north-east corner (4, 4), outside the L, is
  // darker than the L's minimum: a bound over whole cells would fall to it.
  const double outside = irradiance(s.emitters, {4, 4, 0}, {0, 0, 1});
  ASSERT_LT(outside, 0.5 * truth);
  EXPECT_GT(m->lower, outside);
}

TEST(CertifiedMinimum, TwoSourcesHaveTheirMinimumBetweenThem) {
  // Two sources over the ends of a 6 x 1 m strip: along the strip the
  // minimum lies in the middle, at the long edges; the grid of cell centres
  // would miss the edge.
  const double L = 80;
  const double tolerance = 0.02;
  const Solved s = solve({PolygonEmitter::fromVertices(facingDown(rectangle(0, 0, 1, 1, 1)), L),
                          PolygonEmitter::fromVertices(facingDown(rectangle(5, 0, 6, 1, 1)), L)},
                         rectangle(0, 0, 6, 1, 0), tolerance);
  Vec3d where;
  const double truth = denseMinimum(s, 600, &where);
  ASSERT_NEAR(where.x, 3, 0.02);
  const std::optional<CertifiedMinimum> m = certifiedExactly(s, tolerance);
  ASSERT_TRUE(m);
  EXPECT_LE(m->lower, truth);
  EXPECT_GE(m->upper, truth);
  EXPECT_LT(m->upper - m->lower, tolerance * truth);
  EXPECT_NEAR(m->where.x, 3, 0.1);
}

TEST(CertifiedMinimum, UnboundedCellsCertifyNothing) {
  const Solved s = solve({PolygonEmitter::fromVertices(facingDown(rectangle(0, 0, 1, 1, 1)), 1)},
                         rectangle(0, 0, 1, 1, 0), 0.05);
  const std::vector<double> values(s.solution.field.nodePoints().size(), 1.0);
  EXPECT_FALSE(certifiedMinimum(s.solution.field.withNodeValues(values), s.polygon));
}

TEST(CertifiedMinimum, QuadraticTriangleWithItsMinimumInside) {
  // f = 1 + (x - 0.3)^2 + (y - 0.3)^2 on the unit right triangle: its
  // minimum 1 lies inside, at no node; the bound 0.01 widens it both ways.
  const auto f = [](double x, double y) {
    return 1 + (x - 0.3) * (x - 0.3) + (y - 0.3) * (y - 0.3);
  };
  TriangleMesh mesh;
  const double xy[6][2] = {{0, 0}, {1, 0}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0, 0.5}};
  TriangleMeshCell cell;
  cell.nodeCount = 6;
  for (int k = 0; k < 6; ++k) {
    mesh.positions.push_back({xy[k][0], xy[k][1], 0});
    mesh.irradiance.push_back(f(xy[k][0], xy[k][1]));
    cell.nodes[static_cast<std::size_t>(k)] = k;
  }
  cell.errorEstimate = 0.01;
  mesh.cells.push_back(cell);
  const std::optional<CertifiedMinimum> m = certifiedMinimum(mesh);
  ASSERT_TRUE(m);
  EXPECT_LE(m->lower, 0.99);
  EXPECT_GT(m->lower, 0.99 - 1e-3);
  EXPECT_GE(m->upper, 1.01);
  EXPECT_LT(m->upper, 1.01 + 1e-3);
  EXPECT_NEAR(m->where.x, 0.3, 0.05);
  EXPECT_NEAR(m->where.y, 0.3, 0.05);
}

}  // namespace
}  // namespace isolux
