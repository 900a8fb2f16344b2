// Cell meshes refined for an added field (solver/refined_mesh.h): the
// direct part is the same function (each refined cell's own Lagrange
// interpolant is the reconstruction, or the parent triangle's), the added
// field is followed to the tolerance, and nothing is refined where it is
// flat.
#include "solver/refined_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sampling/face_reconstruction.h"
#include "tests/solver/lagrange_cell.h"

namespace isolux {
namespace {

using testing::interpolateCell;

const std::vector<Emitter> kLamp = {PolygonEmitter::fromVertices(
    {{-0.5, -0.5, 2.5}, {-0.5, 0.5, 2.5}, {0.5, 0.5, 2.5}, {0.5, -0.5, 2.5}}, 100)};
const std::vector<Vec3d> kFloor = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};

// A cone of height 10 W/m^2 and radius 0.4 m at (1, 0.5): kinks on a circle
// and at its apex.
double cone(const Vec3d& p) {
  return 10 * std::max(0.0, 1 - std::hypot(p.x - 1, p.y - 0.5) / 0.4);
}

TEST(RefinedMesh, TensorCellsKeepTheReconstructionAndFollowTheAddedField) {
  LineOptions options;
  options.tolerance = 0.02;
  const FaceReconstruction field = reconstructFace(kLamp, kFloor, options);
  const double tolerance = 0.1, minEdge = 4.0 / 256;
  const RefinedGrid grid = refineGrid(field, cone, {tolerance, 0}, minEdge);
  for (double k : field.knotsU())
    EXPECT_TRUE(std::binary_search(grid.s.begin(), grid.s.end(), k));
  for (double k : field.knotsV())
    EXPECT_TRUE(std::binary_search(grid.t.begin(), grid.t.end(), k));
  const FaceMesh mesh = faceMesh(field, kFloor, grid);
  ASSERT_EQ(mesh.cells.size(), (grid.s.size() - 1) * (grid.t.size() - 1));
  EXPECT_GT(mesh.cells.size(), 4 * field.cells().size());  // the cone asked for cells
  // Each cell's interpolant is the reconstruction, and the cone's values at
  // its nodes, interpolated by the same shape functions, follow the cone.
  std::vector<double> coneAtNodes;
  for (const Vec3d& p : mesh.positions)
    coneAtNodes.push_back(cone(p));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  double worstDirect = 0, worstAdded = 0, largest = 0;
  for (const FaceMeshCell& c : mesh.cells) {
    const double s0 = mesh.s[c.nodes[0]], s1 = mesh.s[c.nodes[2]];
    const double t0 = mesh.t[c.nodes[0]], t1 = mesh.t[c.nodes[2]];
    for (int n = 0; n < 4; ++n) {
      const double x = unit(rng), y = unit(rng);
      const double s = s0 + x * (s1 - s0), t = t0 + y * (t1 - t0);
      const double expected = field(s, t);
      largest = std::max(largest, expected);
      worstDirect =
          std::max(worstDirect, std::abs(interpolateCell(mesh.irradiance, c, x, y) - expected));
      worstAdded = std::max(worstAdded, std::abs(interpolateCell(coneAtNodes, c, x, y) -
                                                 cone(field.frame().point(s, t))));
    }
  }
  EXPECT_LE(worstDirect, 1e-12 * largest);
  // The check points estimate, not bound, the miss between them; measured
  // 0.161 W/m^2 for the 0.1 asked (random points between the check points).
  EXPECT_LE(worstAdded, 2 * tolerance);

  // Without new knots, the mesh is faceMesh's, node for node.
  const FaceMesh plain = faceMesh(field, kFloor);
  const FaceMesh same = faceMesh(field, kFloor, RefinedGrid{field.knotsU(), field.knotsV()});
  EXPECT_EQ(same.positions, plain.positions);
  ASSERT_EQ(same.irradiance.size(), plain.irradiance.size());
  for (std::size_t n = 0; n < plain.irradiance.size(); ++n)
    EXPECT_NEAR(same.irradiance[n], plain.irradiance[n], 1e-12 * plain.irradiance[n]);
  ASSERT_EQ(same.cells.size(), plain.cells.size());
  for (std::size_t k = 0; k < plain.cells.size(); ++k)
    EXPECT_EQ(same.cells[k].nodes, plain.cells[k].nodes);
  // A flat added field asks for nothing: the grid is the reconstruction's.
  const RefinedGrid flat = refineGrid(
      field, [](const Vec3d&) { return 3.0; }, {tolerance, 0}, minEdge);
  EXPECT_EQ(flat.s, field.knotsU());
  EXPECT_EQ(flat.t, field.knotsV());
}

TEST(RefinedMesh, TrianglesKeepTheirShapeFunctions) {
  // A linear and a quadratic triangle sharing an edge, with the node values
  // of q(x, y) = 1 + x + 2 y + x y + y^2 (exact for the quadratic one) and of
  // the linear l(x, y) = 1 + x + 2 y.
  const auto q = [](const Vec3d& p) { return 1 + p.x + 2 * p.y + p.x * p.y + p.y * p.y; };
  const auto l = [](const Vec3d& p) { return 1 + p.x + 2 * p.y; };
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0},   // linear: 0 1 2
                    {2, 0, 0}, {2, 2, 0}, {0, 2, 0},   // quadratic corners: 3 4 5
                    {2, 1, 0}, {1, 2, 0}, {1, 1, 0}};  // its midpoints: 6 7 8
  for (std::size_t n = 0; n < mesh.positions.size(); ++n) {
    const double v = n < 3 ? l(mesh.positions[n]) : q(mesh.positions[n]);
    mesh.irradiance.push_back(v);
    for (auto& c : mesh.channels)
      c.push_back(2 * v);
  }
  mesh.cells = {{3, {0, 1, 2, 0, 0, 0}, 0.5, 1, 3}, {6, {3, 4, 5, 6, 7, 8}, 0.25, 0, -1}};
  const double tolerance = 0.05, minEdge = 0.01;
  const TriangleMesh out = refineTriangles(mesh, cone, {tolerance, 0}, minEdge);
  EXPECT_GT(out.cells.size(), 50u);
  double worstAdded = 0;
  for (const TriangleMeshCell& c : out.cells) {
    const bool linear = c.nodeCount == 3;
    EXPECT_EQ(c.region, linear ? 1 : 0);
    EXPECT_EQ(c.emitter, linear ? 3 : -1);
    EXPECT_EQ(c.errorEstimate, linear ? 0.5 : 0.25);
    for (int k = 0; k < c.nodeCount; ++k) {
      const auto n = static_cast<std::size_t>(c.nodes[k]);
      const double expected = linear ? l(out.positions[n]) : q(out.positions[n]);
      EXPECT_NEAR(out.irradiance[n], expected, 1e-12 * expected);
      EXPECT_NEAR(out.channels[1][n], 2 * expected, 2e-12 * expected);
    }
    // The cone, linear between the corners, at the centroid.
    const Vec3d& a = out.positions[static_cast<std::size_t>(c.nodes[0])];
    const Vec3d& b = out.positions[static_cast<std::size_t>(c.nodes[1])];
    const Vec3d& d = out.positions[static_cast<std::size_t>(c.nodes[2])];
    const double longest = std::max({length(b - a), length(d - b), length(a - d)});
    if (longest > minEdge)
      worstAdded = std::max(worstAdded,
                            std::abs((cone(a) + cone(b) + cone(d)) / 3 - cone((a + b + d) / 3.0)));
  }
  EXPECT_LE(worstAdded, tolerance);
}

// A relative tolerance holds the total to a fraction of itself: on a dark
// triangle (direct 0) a dim cone (0.05 W/m^2 high, on 0.01) is followed to
// 1% of itself, which an absolute 1% of a bright neighbour's total would
// not ask for; where the direct light is 100 W/m^2, 1% of the total lets
// the same cone be.
TEST(RefinedMesh, ARelativeToleranceFollowsTheTotalWhereItIsSmall) {
  const auto dim = [](const Vec3d& p) { return 0.01 + 0.005 * cone(p); };
  auto flat = [](double direct) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    mesh.irradiance.assign(4, direct);
    for (auto& c : mesh.channels)
      c.assign(4, direct);
    mesh.cells = {{3, {0, 1, 2, 0, 0, 0}, 0, 0, -1}, {3, {0, 2, 3, 0, 0, 0}, 0, 0, -1}};
    return mesh;
  };
  const double minEdge = 0.005;
  const AddedTolerance relative{.absolute = 1e-5, .relative = 0.01};
  const TriangleMesh dark = refineTriangles(flat(0), dim, relative, minEdge);
  double worst = 0;
  for (const TriangleMeshCell& c : dark.cells) {
    const Vec3d& a = dark.positions[static_cast<std::size_t>(c.nodes[0])];
    const Vec3d& b = dark.positions[static_cast<std::size_t>(c.nodes[1])];
    const Vec3d& d = dark.positions[static_cast<std::size_t>(c.nodes[2])];
    if (std::max({length(b - a), length(d - b), length(a - d)}) <= minEdge) continue;
    const Vec3d centre = (a + b + d) / 3.0;
    worst = std::max(worst, std::abs((dim(a) + dim(b) + dim(d)) / 3 - dim(centre)) / dim(centre));
  }
  EXPECT_LE(worst, 0.01);
  EXPECT_GT(dark.cells.size(), 50u);
  // 1% of a bright neighbour's 100 W/m^2 asks for nothing here.
  EXPECT_EQ(refineTriangles(flat(0), dim, {.absolute = 1.0}, minEdge).cells.size(), 2u);
  // Under 100 W/m^2 of direct light the cone is within 1% of the total.
  EXPECT_EQ(refineTriangles(flat(100), dim, relative, minEdge).cells.size(), 2u);
}

// Two faces meeting along x = 1 with doubled nodes there (a D0 line): each
// node reads an added field inside its own face.
TEST(RefinedMesh, DoubledNodesReadTheirOwnSide) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  mesh.cells = {{3, {0, 1, 2, 0, 0, 0}, 0, 0, -1}, {3, {3, 4, 5, 0, 0, 0}, 0, 0, -1}};
  const std::vector<Vec3d> probes = pointsInsideCells(mesh);
  ASSERT_EQ(probes.size(), mesh.positions.size());
  for (std::size_t n = 0; n < probes.size(); ++n) {
    EXPECT_LT(length(probes[n] - mesh.positions[n]), 1e-5) << n;
    if (mesh.positions[n].x == 1) {
      EXPECT_EQ(probes[n].x < 1, n < 3) << n;
    }
  }
}

}  // namespace
}  // namespace isolux
