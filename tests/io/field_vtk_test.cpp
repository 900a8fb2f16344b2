// Field files: what is written reads back exactly (points, cells in VTK's
// order, every array), and VTK's own shape functions, probed at random
// points, give the reconstruction itself to 1e-9: bilinear, biquadratic and
// mixed cells alike. Writing is atomic; bad files are refused in one line,
// with nothing printed by VTK.
#include "io/field_vtk.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "solver/direct.h"
#include "solver/face_mesh.h"
#include "tests/io/field_scene.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

namespace fs = std::filesystem;

// The scene of tests/io/field_scene.h.
const std::vector<Emitter>& kLamp = testing::kFieldLamp;
const std::vector<SurfaceInput>& kReceivers = testing::kFieldReceivers;

class FieldVtk : public testing::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    DirectOptions options;
    options.tolerance = 0.02;
    solved = solveDirect(kLamp, kReceivers, options);
    for (std::size_t k = 0; k < kReceivers.size(); ++k) {
      surfaces.push_back({static_cast<int>(k) + 1, kReceivers[k].name, kReceivers[k].reflectance,
                          kReceivers[k].vertices, solved[k].field});
    }
  }

  // Random points of the k-th receiver's polygon, and their local (s, t).
  std::vector<Vec3d> pointsInside(std::size_t k, int count, std::vector<double>& s,
                                  std::vector<double>& t) const {
    std::mt19937_64 rng(11 + k);
    std::uniform_real_distribution<double> unit(0, 1);
    const FaceFrame& frame = solved[k].field.frame();
    std::vector<Vec3d> out;
    while (static_cast<int>(out.size()) < count) {
      const double a = unit(rng), b = unit(rng);
      if (!insidePolygon(frame, kReceivers[k].vertices, a, b)) continue;
      out.push_back(frame.point(a, b));
      s.push_back(a);
      t.push_back(b);
    }
    return out;
  }

  std::vector<SurfaceSolution> solved;
  std::vector<FieldSurface> surfaces;
};

TEST_F(FieldVtk, ReadsBackWhatWasWritten) {
  const std::string path = (dir / "field.vtu").string();
  writeFieldVtu(path, surfaces, "lx");
  EXPECT_EQ(testing::listDirectory(dir), "field.vtu");
  const FieldFile file = readFieldVtu(path);
  EXPECT_EQ(file.irradianceUnit, "lx");
  EXPECT_EQ(file.surfaceIds, (std::vector<int>{1, 2}));
  EXPECT_EQ(file.surfaceNames, (std::vector<std::string>{"floor", "west wall"}));
  EXPECT_EQ(file.surfaceReflectances, (std::vector<double>{0.5, 0.25}));

  std::size_t cell = 0, point = 0;
  int kinds[3] = {0, 0, 0};
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const FaceMesh mesh = faceMesh(solved[k].field, kReceivers[k].vertices);
    for (std::size_t n = 0; n < mesh.positions.size(); ++n) {
      ASSERT_LT(point + n, file.points.size());
      EXPECT_EQ(file.points[point + n], mesh.positions[n]);
      EXPECT_EQ(file.irradiance[point + n], mesh.irradiance[n]);
      EXPECT_EQ(file.radiosity[point + n], kReceivers[k].reflectance * mesh.irradiance[n]);
    }
    for (const FaceMeshCell& c : mesh.cells) {
      ASSERT_LT(cell, file.cells.size());
      const FieldFile::Cell& f = file.cells[cell++];
      EXPECT_EQ(f.type, c.nodeCount == 4 ? 9 : 28);
      ASSERT_EQ(f.nodes.size(), static_cast<std::size_t>(c.nodeCount));
      for (int n = 0; n < c.nodeCount; ++n)
        EXPECT_EQ(f.nodes[n], static_cast<long long>(point) + c.nodes[n]);
      EXPECT_EQ(f.surfaceId, surfaces[k].id);
      EXPECT_EQ(f.degreeU, c.degreeU);
      EXPECT_EQ(f.degreeV, c.degreeV);
      EXPECT_EQ(f.inside, c.inside ? 1 : 0);
      EXPECT_EQ(f.errorBound, c.bound);
      EXPECT_EQ(f.faceEvaluations, static_cast<long long>(solved[k].field.evaluations().total()));
      ++kinds[(c.degreeU == 2) + (c.degreeV == 2)];
    }
    point += mesh.positions.size();
  }
  EXPECT_EQ(cell, file.cells.size());
  EXPECT_EQ(point, file.points.size());
  // All three kinds of cell are in the file.
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);
}

TEST_F(FieldVtk, VtkShapeFunctionsAreTheReconstruction) {
  const std::string path = (dir / "field.vtu").string();
  writeFieldVtu(path, surfaces);
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const FaceReconstruction& field = solved[k].field;
    // Every kind of cell is probed.
    std::vector<double> s, t;
    const std::vector<Vec3d> points = pointsInside(k, 200, s, t);
    int kinds[3] = {0, 0, 0};
    for (std::size_t i = 0; i < points.size(); ++i) {
      const int ci = static_cast<int>(
          std::upper_bound(field.knotsU().begin() + 1, field.knotsU().end() - 1, s[i]) -
          field.knotsU().begin() - 1);
      const int cj = static_cast<int>(
          std::upper_bound(field.knotsV().begin() + 1, field.knotsV().end() - 1, t[i]) -
          field.knotsV().begin() - 1);
      const FaceCell& c = field.cells()[cj * (field.knotsU().size() - 1) + ci];
      ++kinds[(c.degreeU == 2) + (c.degreeV == 2)];
    }
    if (k == 0) {
      EXPECT_GT(kinds[0], 0);
      EXPECT_GT(kinds[1], 0);
      EXPECT_GT(kinds[2], 0);
    }
    const std::vector<Vec3d> normals(points.size(), field.frame().normal);
    const std::vector<double> probed = probeFieldVtu(path, points);
    const std::vector<double> facing = probeFieldVtu(path, points, normals);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double expected = field(s[i], t[i]);
      EXPECT_NEAR(probed[i], expected, 1e-9 * expected) << k << " " << s[i] << " " << t[i];
      EXPECT_EQ(facing[i], probed[i]);
    }
  }
}

// Reflected light is added at the nodes of the direct light's grid, which
// follows the direct light only: a shadow in the reflected light narrower
// than the direct cells was lost between their nodes (the office's ceiling,
// one cell of 8 x 6 m, was as bright above its panels as beside them: 150 lx
// against the path tracer's 7). The writer now cuts cells for it (solver/
// refined_mesh.h): what VTK shows is the direct reconstruction plus the
// added field, to the writer's tolerance (1% of the surface's largest
// value) away from the ramps (the direct part alone is unchanged:
// tests/solver/refined_mesh_test.cpp).
TEST_F(FieldVtk, ReflectedLightFinerThanTheDirectGridIsKept) {
  // A 0.4 m square dip from 10 to 0.5 W/m^2 with 2 cm ramps, on the floor.
  const auto ramp = [](double x, double lo, double hi) {
    return std::clamp(std::min(x - lo, hi - x) / 0.02, 0.0, 1.0);
  };
  const auto dip = [&](const Vec3d& p) {
    return 10 - 9.5 * ramp(p.x, 0.9, 1.3) * ramp(p.y, -0.3, 0.1);
  };
  surfaces[0].indirect = [&](const Vec3d& p) { return grey(dip(p)); };
  const std::string path = (dir / "field.vtu").string();
  writeFieldVtu(path, surfaces);
  const FaceReconstruction& field = solved[0].field;
  double largest = 0;
  for (const Vec3d& p : field.nodePoints())
    largest = std::max(largest, field.at(p) + dip(p));
  std::vector<double> s, t;
  const std::vector<Vec3d> points = pointsInside(0, 4000, s, t);
  const std::vector<double> probed = probeFieldVtu(path, points);
  double worst = 0;
  int near = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d& p = points[i];
    const double edge = std::min(
        {std::abs(p.x - 0.9), std::abs(p.x - 1.3), std::abs(p.y + 0.3), std::abs(p.y - 0.1)});
    const bool inBox = p.x > 0.85 && p.x < 1.35 && p.y > -0.35 && p.y < 0.15;
    if (inBox && edge < 0.05) {
      ++near;
      continue;
    }
    worst = std::max(worst, std::abs(probed[i] - (field(s[i], t[i]) + dip(p))));
  }
  EXPECT_GT(near, 0);
  // Measured: 1.4e-14 W/m^2, rounding only (the cells away from the ramps
  // interpolate the flat parts exactly).
  EXPECT_LE(worst, 0.01 * largest) << worst / largest;
}

TEST_F(FieldVtk, EdgesNormalsAndPointsOffTheField) {
  const std::string path = (dir / "field.vtu").string();
  writeFieldVtu(path, surfaces);
  const Vec3d up{0, 0, 1}, east{1, 0, 0};
  // On the edge the floor shares with the wall: each normal picks its surface.
  const std::vector<Vec3d> edge = {{-2, 0.3, 0}, {-2, 0.3, 0}, {-2, 0.3, 0}};
  const std::vector<double> e = probeFieldVtu(path, edge, std::vector<Vec3d>{up, east, {0, 1, 0}});
  const double floorValue = solved[0].field.at(edge[0]), wallValue = solved[1].field.at(edge[0]);
  EXPECT_NEAR(e[0], floorValue, 1e-9 * floorValue);
  EXPECT_NEAR(e[1], wallValue, 1e-9 * wallValue);
  EXPECT_TRUE(std::isnan(e[2]));  // faces neither
  // Off the planes, past the field's edges, behind the floor: NaN.
  const std::vector<double> off = probeFieldVtu(
      path, std::vector<Vec3d>{{0, 0, 0.01}, {2.5, 0, 0}, {0, 0, -1e-3}, {0, 0, 1e-9}});
  EXPECT_TRUE(std::isnan(off[0]));
  EXPECT_TRUE(std::isnan(off[1]));
  EXPECT_TRUE(std::isnan(off[2]));
  // Within the tolerance of the plane (1e-6 of the diagonal): the floor.
  EXPECT_NEAR(off[3], solved[0].field(0.5, 0.5), 1e-9 * off[3]);
}

TEST_F(FieldVtk, WritesAtomically) {
  const std::string path = (dir / "field.vtu").string();
  { std::ofstream(path) << "an earlier result"; }
  writeFieldVtu(path, surfaces);
  EXPECT_EQ(testing::listDirectory(dir), "field.vtu");
  EXPECT_EQ(readFieldVtu(path).cells.size(),
            solved[0].field.cells().size() + solved[1].field.cells().size());
  // No such directory: an InputError naming the file, and nothing created.
  const std::string missing = (dir / "no" / "field.vtu").string();
  testing::expectInputError([&] { writeFieldVtu(missing, surfaces); }, missing, "",
                            "cannot create a temporary file");
  EXPECT_EQ(testing::listDirectory(dir), "field.vtu");
  // An empty field is a valid file with no cells.
  const std::string empty = (dir / "empty.vtu").string();
  writeFieldVtu(empty, {});
  EXPECT_EQ(readFieldVtu(empty).cells.size(), 0u);
  EXPECT_TRUE(std::isnan(probeFieldVtu(empty, std::vector<Vec3d>{{0, 0, 0}})[0]));
}

TEST_F(FieldVtk, RefusesFilesItDidNotWrite) {
  const std::string missing = (dir / "missing.vtu").string();
  testing::expectInputError([&] { readFieldVtu(missing); }, missing, "", "no such file");
  testing::expectInputError([&] { probeFieldVtu(dir.string(), {}); }, dir.string(), "",
                            "is a directory");
  const std::string garbage = (dir / "garbage.vtu").string();
  std::ofstream(garbage) << "x,y,z\n1,2,3\n";
  const std::string truncated = (dir / "truncated.vtu").string();
  writeFieldVtu(truncated, surfaces);
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  // A valid grid without isolux's arrays, and one with a polygon cell
  // (VTK_POLYGON, 7: isolux writes quads and triangles only).
  const std::string bare = (dir / "bare.vtu").string();
  const std::string polygon = (dir / "polygon.vtu").string();
  auto grid = [](const char* type, const char* connectivity, const char* offsets) {
    return std::string(R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
  <UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="1">
    <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
      0 0 0 1 0 0 1 1 0 0 1 0</DataArray></Points>
    <Cells>
      <DataArray type="Int64" Name="connectivity" format="ascii">)") +
           connectivity + R"(</DataArray>
      <DataArray type="Int64" Name="offsets" format="ascii">)" +
           offsets + R"(</DataArray>
      <DataArray type="UInt8" Name="types" format="ascii">)" +
           type + R"(</DataArray>
    </Cells>
  </Piece></UnstructuredGrid>
</VTKFile>
)";
  };
  std::ofstream(bare) << grid("9", "0 1 2 3", "4");
  std::ofstream(polygon) << grid("7", "0 1 2 3", "4");

  ::testing::internal::CaptureStderr();
  testing::expectInputError([&] { readFieldVtu(garbage); }, garbage, "",
                            "is not a VTK unstructured grid");
  testing::expectInputError([&] { probeFieldVtu(truncated, {}); }, truncated, "",
                            "cannot be read as a VTK unstructured grid");
  testing::expectInputError([&] { readFieldVtu(bare); }, bare, "", "no point array 'irradiance'");
  testing::expectInputError([&] { probeFieldVtu(bare, {}); }, bare, "",
                            "no point array 'irradiance'");
  testing::expectInputError([&] { readFieldVtu(polygon); }, polygon, "cell 0",
                            "has VTK cell type 7");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");  // VTK printed nothing
}

}  // namespace
}  // namespace isolux
