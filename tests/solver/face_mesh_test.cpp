// The cell mesh of a face reconstruction: the Lagrange interpolant of each
// cell's 4 or 9 nodes is the reconstruction itself (bilinear, biquadratic
// and mixed cells alike), nodes are shared, and `inside` follows the polygon.
#include "solver/face_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "solver/direct.h"
#include "tests/solver/lagrange_cell.h"

namespace isolux {
namespace {

using testing::interpolateCell;

const std::vector<Emitter> kLamp = {PolygonEmitter::fromVertices(
    {{-0.5, -0.5, 2.5}, {-0.5, 0.5, 2.5}, {0.5, 0.5, 2.5}, {0.5, -0.5, 2.5}}, 100)};

FaceReconstruction structured(std::span<const Vec3d> polygon, double tolerance) {
  LineOptions options;
  options.tolerance = tolerance;
  return reconstructFace(kLamp, polygon, options);
}

void expectMeshIsTheInterpolant(const FaceReconstruction& field, std::span<const Vec3d> polygon) {
  const FaceMesh mesh = faceMesh(field, polygon);
  ASSERT_EQ(mesh.cells.size(), field.cells().size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (std::size_t k = 0; k < mesh.cells.size(); ++k) {
    const FaceMeshCell& c = mesh.cells[k];
    const FaceCell& cell = field.cells()[k];
    EXPECT_EQ(c.degreeU, cell.degreeU);
    EXPECT_EQ(c.degreeV, cell.degreeV);
    EXPECT_EQ(c.bound, cell.bound);
    const double s0 = field.knotsU()[cell.i], s1 = field.knotsU()[cell.i + 1];
    const double t0 = field.knotsV()[cell.j], t1 = field.knotsV()[cell.j + 1];
    // The corners sit on the cell's corners, in order.
    EXPECT_EQ(mesh.s[c.nodes[0]], s0);
    EXPECT_EQ(mesh.t[c.nodes[0]], t0);
    EXPECT_EQ(mesh.s[c.nodes[2]], s1);
    EXPECT_EQ(mesh.t[c.nodes[2]], t1);
    for (int n = 0; n < 8; ++n) {
      const double x = unit(rng), y = unit(rng);
      const double expected = field(s0 + x * (s1 - s0), t0 + y * (t1 - t0));
      EXPECT_NEAR(interpolateCell(mesh.irradiance, c, x, y), expected,
                  1e-12 * std::abs(expected) + 1e-300)
          << "cell " << k << " degrees " << c.degreeU << c.degreeV;
    }
  }
  // Shared nodes: no two nodes at the same place.
  std::vector<std::pair<double, double>> st;
  for (std::size_t n = 0; n < mesh.s.size(); ++n)
    st.emplace_back(mesh.s[n], mesh.t[n]);
  std::sort(st.begin(), st.end());
  EXPECT_EQ(std::adjacent_find(st.begin(), st.end()), st.end());
}

TEST(FaceMesh, EveryKindOfCellIsTheInterpolant) {
  const std::vector<Vec3d> floor = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  const FaceReconstruction field = structured(floor, 0.02);
  int kinds[3] = {0, 0, 0};
  for (const FaceCell& c : field.cells())
    ++kinds[(c.degreeU == 2) + (c.degreeV == 2)];
  // The scene and tolerance give all three kinds of cell.
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);
  expectMeshIsTheInterpolant(field, floor);
  // Every cell of a rectangle is inside it.
  for (const FaceMeshCell& c : faceMesh(field, floor).cells)
    EXPECT_TRUE(c.inside);
}

TEST(FaceMesh, UniformGridsAndAllQuadratic) {
  const std::vector<Vec3d> floor = {{-3, -1, 0}, {3, -1, 0}, {3, 2, 0}, {-3, 2, 0}};
  for (int degree : {1, 2}) {
    const FaceReconstruction field = uniformFace(kLamp, floor, 5, 3, degree);
    expectMeshIsTheInterpolant(field, floor);
    const FaceMesh mesh = faceMesh(field, floor);
    // Shared nodes: exactly the reconstruction's grid, no midpoints added.
    EXPECT_EQ(mesh.irradiance.size(), field.nodesU().size() * field.nodesV().size());
  }
}

TEST(FaceMesh, InsideFollowsTheTriangle) {
  const std::vector<Vec3d> triangle = {{-2, -2, 0}, {3, -1, 0}, {0, 2, 0}};
  const FaceReconstruction field = structured(triangle, 0.02);
  expectMeshIsTheInterpolant(field, triangle);
  const FaceMesh mesh = faceMesh(field, triangle);
  int inside = 0;
  for (std::size_t k = 0; k < mesh.cells.size(); ++k) {
    const FaceCell& cell = field.cells()[k];
    const double s = 0.5 * (field.knotsU()[cell.i] + field.knotsU()[cell.i + 1]);
    const double t = 0.5 * (field.knotsV()[cell.j] + field.knotsV()[cell.j + 1]);
    // Barycentric oracle: the centre is inside iff all three edge functions agree.
    const Vec3d p = field.frame().point(s, t);
    bool in = true;
    for (int e = 0; e < 3; ++e) {
      const Vec3d &a = triangle[e], &b = triangle[(e + 1) % 3];
      in = in && (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0;
    }
    EXPECT_EQ(mesh.cells[k].inside, in) << k;
    inside += in;
  }
  EXPECT_GT(inside, 0);
  EXPECT_LT(inside, static_cast<int>(mesh.cells.size()));
}

}  // namespace
}  // namespace isolux
