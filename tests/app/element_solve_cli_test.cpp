// `isolux solve --method elements` (the uniform element-meshing baseline,
// app/element_solve.h): its field.vtu holds linear triangles whose nodes
// carry the exact kernel, `isolux compare` measures it against a reference
// and finds it closer on a finer mesh, the report counts one evaluation per
// vertex and emitter and closes the interreflection's energy balance,
// shadows come from shadow rays or exact backprojection, and the options
// are validated.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/field_vtk.h"
#include "sampling/irradiance.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using nlohmann::json;

// A 1 m lamp (radiance 3) 1.5 m over a 2 x 2 m black floor: nothing blocks,
// nothing reflects.
constexpr const char* kLampOverFloor = R"({"isolux": 1, "surfaces": [
  {"name": "floor", "vertices": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]]},
  {"name": "lamp", "emission": 3, "vertices": [[0.5,0.5,1.5],[0.5,1.5,1.5],[1.5,1.5,1.5],[1.5,0.5,1.5]]}]})";

const std::vector<Vec3d> kLamp = {
    {0.5, 0.5, 1.5}, {0.5, 1.5, 1.5}, {1.5, 1.5, 1.5}, {1.5, 0.5, 1.5}};

double exactOnFloor(const Vec3d& x) {
  return 3 * polygonFactor(kLamp, {0, 0, -1}, x, {0, 0, 1});
}

// The lamp over the floor with a 0.8 m two-sided panel at 0.8 m between
// them: an umbra on the floor within 0.28 m (in x and y) of its centre.
constexpr const char* kShadowed = R"({"isolux": 1, "surfaces": [
  {"name": "floor", "vertices": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]]},
  {"name": "lamp", "emission": 3, "vertices": [[0.5,0.5,1.5],[0.5,1.5,1.5],[1.5,1.5,1.5],[1.5,0.5,1.5]]},
  {"name": "panel top", "vertices": [[0.6,0.6,0.8],[1.4,0.6,0.8],[1.4,1.4,0.8],[0.6,1.4,0.8]]},
  {"name": "panel bottom", "vertices": [[0.6,0.6,0.8],[0.6,1.4,0.8],[1.4,1.4,0.8],[1.4,0.6,0.8]]}]})";

class ElementSolveCli : public cli_testing::CliFixture {};

TEST_F(ElementSolveCli, NodesCarryTheExactKernelAndCompareSeesConvergence) {
  write("s.json", kLampOverFloor);
  // A reference at 40 floor points off the mesh's nodes: the exact kernel.
  std::ostringstream csv;
  csv << "surface_id,x,y,z,nx,ny,nz,E,E_standard_error\n";
  for (int i = 0; i < 40; ++i) {
    const Vec3d p{0.05 + 0.0473 * i, 1.9 - 0.0411 * i, 0};
    csv << "0," << p.x << "," << p.y << ",0,0,0,1," << exactOnFloor(p) << ",0\n";
  }
  write("ref.csv", csv.str());
  double previous = 0;
  for (const char* size : {"0.5", "0.1"}) {
    const std::string out = std::string("h") + size;
    cli_testing::Result r = run("solve s.json --method elements --element-size " +
                                std::string(size) + " --out " + out + " --quiet");
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = json::parse(read(out + "/report.json"));
    EXPECT_EQ(report["method"], "elements");
    EXPECT_TRUE(report["tolerance"].is_null());
    EXPECT_TRUE(report["direct_tolerance"].is_null());
    EXPECT_EQ(report["visibility"], "none needed");
    EXPECT_FALSE(report["interreflection"]["ran"].get<bool>());
    const FieldFile field = readFieldVtu((dir / out / "field.vtu").string());
    ASSERT_FALSE(field.cells.empty());
    for (const FieldFile::Cell& c : field.cells)
      EXPECT_EQ(c.type, 5);  // VTK_TRIANGLE: linear per element
    for (std::size_t i = 0; i < field.points.size(); ++i)
      // (boundary nodes are evaluated 1e-6 of an element inside)
      EXPECT_NEAR(field.irradiance[i], exactOnFloor(field.points[i]),
                  1e-5 * exactOnFloor(field.points[i]))
          << i;
    // One evaluation per node (one emitter).
    EXPECT_EQ(report["totals"]["evaluations"]["value"].get<std::size_t>(), field.points.size());
    r = run("compare " + out + " ref.csv --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const double rms = json::parse(r.out)["all"]["rms_relative_error"].get<double>();
    EXPECT_GT(rms, 0);
    if (previous > 0) {
      EXPECT_LT(rms, previous / 4) << previous << " " << rms;
    }
    previous = rms;
  }
  EXPECT_LT(previous, 0.01);
}

TEST_F(ElementSolveCli, InterreflectionOnTheSameElementsBalances) {
  write("cube.json", cli_testing::kClosedCube);
  cli_testing::Result r =
      run("solve cube.json --method elements --element-size 0.4 --out el --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = json::parse(read("el/report.json"));
  const json& pass = report["interreflection"];
  ASSERT_TRUE(pass["ran"].get<bool>());
  EXPECT_EQ(pass["element_size"], 0.4);
  EXPECT_EQ(pass["elements"], report["elements"]["elements"]);
  EXPECT_LT(pass["balance"]["relative_residual"].get<double>(), 1e-6);
  EXPECT_TRUE(pass["final_gather"].is_null());  // the baseline averages, as element meshing does
  // Reflected light on every node of the receivers.
  const FieldFile field = readFieldVtu((dir / "el/field.vtu").string());
  r =
      run("solve cube.json --method elements --element-size 0.4 --out direct --quiet "
          "--no-interreflection");
  ASSERT_EQ(r.status, 0) << r.err;
  const FieldFile direct = readFieldVtu((dir / "direct/field.vtu").string());
  ASSERT_EQ(field.points.size(), direct.points.size());
  for (std::size_t i = 0; i < field.points.size(); ++i)
    EXPECT_GT(field.irradiance[i], direct.irradiance[i]) << i;
}

TEST_F(ElementSolveCli, ShadowsByRaysAndByBackprojection) {
  write("s.json", kShadowed);
  // Under the panel's centre the lamp is wholly hidden; under the lamp's
  // corner two thirds of it are.
  const std::vector<Vec3d> points = {{1, 1, 0}, {0.5, 0.5, 0}};
  const std::vector<Vec3d> normals = {{0, 0, 1}, {0, 0, 1}};
  std::vector<double> corner;
  for (const char* rule : {"rays", "exact"}) {
    const std::string out = rule;
    cli_testing::Result r = run("solve s.json --method elements --element-size 0.1 --out " + out +
                                " --quiet --element-visibility " + rule);
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = json::parse(read(out + "/report.json"));
    EXPECT_EQ(report["visibility"], rule);
    const json& counts = report["elements"];
    if (out == "rays") {
      EXPECT_GT(counts["shadow_rays"].get<long long>(), 0);
    } else {
      EXPECT_GT(counts["backprojections"].get<long long>(), 0);
    }
    const std::vector<double> e =
        probeFieldVtu((dir / out / "field.vtu").string(), points, normals);
    EXPECT_EQ(e[0], 0) << rule;
    EXPECT_GT(e[1], 0.1 * exactOnFloor(points[1])) << rule;
    EXPECT_LT(e[1], 0.9 * exactOnFloor(points[1])) << rule;
    corner.push_back(e[1]);
  }
  // The rays' sub-patches, seen whole or not at all, against exact
  // visibility: the visible part of the lamp is an L about 0.19 m wide,
  // narrower than one sub-patch (0.25 m legs), so the rule errs by up to
  // the partly hidden sub-patches' kernel (here 14%); they must differ.
  EXPECT_NEAR(corner[0], corner[1], 0.2 * corner[1]);
  EXPECT_NE(corner[0], corner[1]);
}

TEST_F(ElementSolveCli, OptionsAreValidated) {
  write("s.json", kLampOverFloor);
  const std::string base = "solve s.json --out o --method elements ";
  expectRefused(base, "solve: --method elements needs --element-size H");
  expectRefused(base + "--element-size 0", "solve: --element-size: must be from 0.001 to 1000 m");
  expectRefused(base + "--element-size 0.5 --tolerance 0.1",
                "solve: --tolerance does not apply to --method elements");
  expectRefused(base + "--element-size 0.5 --budget 9",
                "solve: --budget does not apply to --method elements");
  expectRefused(base + "--element-size 0.5 --element-visibility fuzzy",
                "solve: --element-visibility: expected rays or exact, got 'fuzzy'");
  expectRefused(base + "--element-size 0.5 --element-visibility exact --unoccluded",
                "solve: --element-visibility does not apply with --unoccluded");
  expectRefused("solve s.json --out o --element-visibility rays",
                "solve: --element-visibility applies only to --method elements");
}

}  // namespace
}  // namespace isolux
