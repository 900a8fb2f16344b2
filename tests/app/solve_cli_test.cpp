// `isolux solve` and `isolux probe`, run as a user would: the two files
// appear (and nothing else), the report's totals add up, probing the field
// gives the in-memory reconstruction back and stays within twice the
// tolerance of the exact irradiance, bad input leaves no file behind, and a
// scene where a surface blocks light gets exact shadows.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/discontinuities_vtp.h"
#include "io/field_vtk.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"
#include "solver/direct.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::expectOneLineError;
using cli_testing::Result;
using nlohmann::json;

const std::string kData = ISOLUX_SOURCE_DIR "/data/scenes/";
const std::string kSquareLamp = "'" + kData + "square_lamp.json'";
const std::string kFloorGrid = "'" + kData + "floor_grid.csv'";

// data/scenes/square_lamp.json: a 1 m square lamp at 2.5 m facing down,
// over a 4 m x 4 m floor.
const std::vector<Emitter> kLamp = {PolygonEmitter::fromVertices(
    {{-0.5, -0.5, 2.5}, {-0.5, 0.5, 2.5}, {0.5, 0.5, 2.5}, {0.5, -0.5, 2.5}}, 100.0)};
const std::vector<Vec3d> kFloor = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};

class SolveCli : public cli_testing::CliFixture {
 protected:
  // Runs `isolux solve ARGS --out out`, expects success, parses the report.
  json solve(const std::string& args) const {
    const Result r = run("solve " + args + " --out out --quiet");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), "field.vtu isolux.vtp report.json");
    return json::parse(read("out/report.json"));
  }
};

TEST_F(SolveCli, WritesTheFieldAndAReportWhoseTotalsAddUp) {
  const json report = solve(kSquareLamp);
  EXPECT_EQ(report["method"], "structured");
  EXPECT_EQ(report["tolerance"], 0.05);
  // The floor reflects, but nothing it faces receives: no reflected light
  // can arrive, so the direct light keeps the whole tolerance.
  EXPECT_EQ(report["direct_tolerance"], 0.05);
  EXPECT_TRUE(report["budget"].is_null());
  EXPECT_EQ(report["unit"], "W/m^2");
  EXPECT_EQ(report["field"], "field.vtu");
  EXPECT_EQ(report["emitters"], 1);
  ASSERT_EQ(report["surfaces"].size(), 1u);
  const json& floor = report["surfaces"][0];
  EXPECT_EQ(floor["id"], 1);
  EXPECT_EQ(floor["name"], "floor");

  // The floor's figures are those of the reconstruction in memory.
  LineOptions options;
  options.tolerance = 0.05;
  // One emitter: dominant, on the lines through its maximum
  // (solver/emitter_split.h), checked over the whole face.
  FaceReconstruction field = reconstructFace(kLamp, kFloor, options, FaceLines::kThroughMaximum);
  field.verifyCells(kLamp, options, DirectOptions{}.verifyRounds);
  EXPECT_EQ(floor["emitter_groups"]["dominant"], json::array({0}));
  EXPECT_EQ(floor["emitter_groups"]["merged"], 0);
  EXPECT_EQ(floor["emitter_groups"]["skipped"], 0);
  EXPECT_EQ(floor["emitter_groups"]["dominant_tolerance"], 0.05);
  EXPECT_EQ(floor["evaluations"]["value"], field.evaluations().values);
  EXPECT_EQ(floor["evaluations"]["derivative"], field.evaluations().derivatives);
  EXPECT_EQ(floor["cells"], field.cells().size());
  double bound = 0;
  for (const FaceCell& c : field.cells())
    bound = std::max(bound, c.bound);
  EXPECT_EQ(floor["max_error_bound"], bound);

  // Totals are the sums (and the largest bound) over the surfaces.
  const json& totals = report["totals"];
  std::uint64_t values = 0, derivatives = 0, cells = 0;
  double seconds = 0, largest = 0;
  for (const json& s : report["surfaces"]) {
    values += s["evaluations"]["value"].get<std::uint64_t>();
    derivatives += s["evaluations"]["derivative"].get<std::uint64_t>();
    cells += s["cells"].get<std::uint64_t>();
    seconds += s["seconds"].get<double>();
    largest = std::max(largest, s["max_error_bound"].get<double>());
  }
  EXPECT_EQ(totals["surfaces"], report["surfaces"].size());
  EXPECT_EQ(totals["evaluations"]["value"], values);
  EXPECT_EQ(totals["evaluations"]["derivative"], derivatives);
  EXPECT_EQ(totals["cells"], cells);
  EXPECT_EQ(totals["max_error_bound"], largest);
  EXPECT_DOUBLE_EQ(totals["seconds"].get<double>(), seconds);
  for (const char* phase : {"read", "solve", "write"})
    EXPECT_GE(report["phases"][phase].get<double>(), 0) << phase;
}

TEST_F(SolveCli, ProbeGivesTheReconstructionBackWithinTheToleranceOfTheExact) {
  solve(kSquareLamp + " --tolerance 0.02");
  const Result probed = run("probe out/field.vtu --points " + kFloorGrid);
  ASSERT_EQ(probed.status, 0) << probed.err;
  const Result exact = run("irradiance " + kSquareLamp + " --unoccluded --points " + kFloorGrid);
  ASSERT_EQ(exact.status, 0) << exact.err;
  const std::vector<std::vector<double>> p = cli_testing::parseResultCsv(/*allowNan=*/true,
                                                                         probed.out),
                                         e = cli_testing::parseResultCsv(/*allowNan=*/true,
                                                                         exact.out);
  ASSERT_EQ(p.size(), 81u);
  ASSERT_EQ(e.size(), p.size());
  LineOptions options;
  options.tolerance = 0.02;
  const FaceReconstruction field = reconstructFace(kLamp, kFloor, options);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(p[i][c], e[i][c]);  // the same points and normals
    const double stored = field.at({p[i][0], p[i][1], p[i][2]});
    EXPECT_NEAR(p[i][6], stored, 1e-9 * stored) << i;
    EXPECT_NEAR(p[i][6], e[i][6], 2 * 0.02 * e[i][6]) << i;
  }

  // --out: the same CSV, written to a file.
  ASSERT_EQ(run("probe out/field.vtu --points " + kFloorGrid + " --out probed.csv").status, 0);
  EXPECT_EQ(read("probed.csv"), probed.out);
}

TEST_F(SolveCli, ProbeOffTheFieldIsNan) {
  solve(kSquareLamp);
  write("points.csv",
        "x,y,z,nx,ny,nz\n"
        "0,0,0,0,0,1\n"
        "0,0,0,0,0,-1\n"   // the floor's back
        "0,0,0.5,0,0,1\n"  // above the floor
        "3,0,0,0,0,1\n");  // past its edge
  const Result r = run("probe out/field.vtu --points points.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::vector<double>> rows =
      cli_testing::parseResultCsv(/*allowNan=*/true, r.out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_GT(rows[0][6], 0);
  for (std::size_t i = 1; i < rows.size(); ++i)
    EXPECT_TRUE(std::isnan(rows[i][6])) << i;
}

TEST_F(SolveCli, UniformMethodsSpendTheirBudget) {
  for (const char* method : {"uniform-linear", "uniform-quadratic"}) {
    const json report = solve(kSquareLamp + " --method " + method + " --budget 100");
    EXPECT_EQ(report["method"], method);
    EXPECT_TRUE(report["tolerance"].is_null());
    EXPECT_TRUE(report["direct_tolerance"].is_null());
    EXPECT_EQ(report["budget"], 100);
    const json& floor = report["surfaces"][0];
    EXPECT_LE(floor["evaluations"]["value"].get<int>(), 100);
    EXPECT_EQ(floor["evaluations"]["derivative"], 0);
    EXPECT_TRUE(floor["max_error_bound"].is_null());
    EXPECT_TRUE(report["totals"]["max_error_bound"].is_null());
  }
  // The second run replaced the first's files (solve() checked that no
  // temporary is left).
  EXPECT_EQ(json::parse(read("out/report.json"))["method"], "uniform-quadratic");
}

TEST_F(SolveCli, MakesTheOutputDirectoryWithItsParents) {
  const Result r = run("solve " + kSquareLamp + " --out a/b/c");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "a/b/c"), "field.vtu isolux.vtp report.json");
}

// A scene where a surface blocks light is solved with exact shadows: the
// shadowed floor becomes triangles with regions, the events go to
// discontinuities.vtp, and the probed field agrees with the exact occluded
// irradiance (`isolux irradiance`, backprojection) within the tolerance at
// random points, except a measured few near the shadow's edges; the umbra
// is exactly dark. --unoccluded still asserts nothing blocks.
TEST_F(SolveCli, OccludedScenesGetExactShadows) {
  const std::string box = "'" + kData + "occluded_box.json'";
  const Result r = run("solve " + box + " --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"),
            "discontinuities.vtp field.vtu isolux.vtp report.json");
  const json report = json::parse(read("out/report.json"));
  EXPECT_EQ(report["visibility"], "exact");
  EXPECT_EQ(report["discontinuities"], "discontinuities.vtp");
  ASSERT_EQ(report["surfaces"].size(), 2u);
  const json& floor = report["surfaces"][0];
  ASSERT_FALSE(floor["shadows"].is_null());
  EXPECT_GT(floor["shadows"]["mesh_faces"].get<int>(), 1);
  EXPECT_EQ(floor["cells"], floor["shadows"]["triangles"]);

  const FieldFile field = readFieldVtu((dir / "out/field.vtu").string());
  int umbraCells = 0, penumbraCells = 0, triangles = 0;
  for (const FieldFile::Cell& c : field.cells) {
    if (c.surfaceId != 1) continue;
    triangles += c.type == 5 || c.type == 22;
    umbraCells += c.region == 2;
    penumbraCells += c.region == 1;
  }
  EXPECT_EQ(triangles, floor["cells"].get<int>());
  EXPECT_GT(umbraCells, 0);
  EXPECT_GT(penumbraCells, 0);
  const std::vector<DiscontinuityLine> lines =
      readDiscontinuitiesVtp((dir / "out/discontinuities.vtp").string());
  int ev = 0, ve = 0;
  for (const DiscontinuityLine& l : lines) {
    ev += l.eventType == 0;
    ve += l.eventType == 1;
    EXPECT_EQ(l.surface, 1);
    EXPECT_NEAR(l.a.z, 0, 1e-12);
  }
  EXPECT_GT(ev, 0);
  EXPECT_GT(ve, 0);

  // Random floor points, the umbra's centre first.
  std::string csv = "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n";
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  for (int i = 0; i < 300; ++i)
    csv += std::to_string(u(rng)) + "," + std::to_string(u(rng)) + ",0,0,0,1\n";
  write("points.csv", csv);
  const Result probed = run("probe out/field.vtu --points points.csv");
  ASSERT_EQ(probed.status, 0) << probed.err;
  const Result exact = run("irradiance " + box + " --points points.csv");
  ASSERT_EQ(exact.status, 0) << exact.err;
  const auto p = cli_testing::parseResultCsv(/*allowNan=*/false, probed.out);
  const auto e = cli_testing::parseResultCsv(/*allowNan=*/false, exact.out);
  ASSERT_EQ(p.size(), e.size());
  EXPECT_EQ(e[0][6], 0);  // the umbra: exactly dark in both
  EXPECT_EQ(p[0][6], 0);
  double emax = 0;
  for (const auto& row : e)
    emax = std::max(emax, row[6]);
  int violations = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    violations += std::abs(p[i][6] - e[i][6]) > 0.05 * std::max(e[i][6], 1e-3 * emax);
  EXPECT_LE(violations, 6) << "of " << p.size();  // 2%

  // Asserting that nothing blocks gives the unshadowed structured field.
  const json unoccluded = solve(box + " --unoccluded");
  EXPECT_EQ(unoccluded["visibility"], "none needed");
  EXPECT_TRUE(unoccluded["surfaces"][0]["shadows"].is_null());
}

TEST_F(SolveCli, BadInputLeavesNoFiles) {
  write("disc_floor.json", R"({"isolux": 1, "surfaces": [
      {"name": "lamp", "disc": {"center": [0, 0, 2], "normal": [0, 0, -1], "radius": 0.2},
       "emission": 10},
      {"name": "table", "disc": {"center": [0, 0, 0], "normal": [0, 0, 1], "radius": 1}}]})");
  write("bad.json", R"({"isolux": 1, "surfaces": [{"name": "floor"}]})");
  write("file", "not a directory");
  const std::string two = "'" + kData + "two_lamps.json'";
  expectRefused("solve missing.json --out out", "missing.json");
  expectRefused("solve bad.json --out out", "bad.json: surface 'floor'");
  expectRefused("solve " + kSquareLamp, "solve: missing --out DIR");
  expectRefused("solve --out out", "solve: expected one SCENE.json, got 0");
  expectRefused("solve " + kSquareLamp + " --out out --tolerance 2", "solve: --tolerance:");
  expectRefused("solve " + kSquareLamp + " --out out --tolerance x", "solve: --tolerance:");
  expectRefused("solve " + kSquareLamp + " --out out --budget 10",
                "solve: --budget applies only to the uniform methods");
  expectRefused("solve " + kSquareLamp + " --out out --method uniform-linear",
                "solve: --method uniform-linear needs --budget, the samples per face");
  expectRefused("solve " + kSquareLamp + " --out out --method uniform-quadratic --budget 8",
                "solve: --method uniform-quadratic needs a --budget of at least 9");
  expectRefused("solve " + kSquareLamp + " --out out --method uniform-linear --budget 1000001",
                "solve: --budget: at most 1000000");
  expectRefused("solve " + kSquareLamp +
                    " --out out --method uniform-linear --budget 9 "
                    "--tolerance 0.1",
                "solve: --tolerance applies only to the structured method");
  expectRefused("solve " + kSquareLamp + " --out out --method adaptive", "solve: --method:");
  expectRefused("solve " + kSquareLamp + " --out out --bogus", "solve: unknown option '--bogus'");
  expectRefused("solve disc_floor.json --out out --unoccluded",
                "disc_floor.json: surface 'table' (surfaces[1]): is a disc that does not emit");
  expectRefused("solve " + two + " --out out", kData + "two_lamps.json: has no receiving surface");
  expectRefused("solve " + kSquareLamp + " --out file", "file: exists and is not a directory");
  // Probe: a missing field, a file that is not one, bad points.
  expectRefused("probe missing.vtu --points " + kFloorGrid, "missing.vtu: no such file");
  expectRefused("probe bad.json --points " + kFloorGrid,
                "bad.json: is not a VTK unstructured grid (.vtu) file");
  expectRefused("probe missing.vtu", "probe: missing --points POINTS.csv");
  expectRefused("probe --points " + kFloorGrid, "probe: expected one FIELD.vtu, got 0");
}

TEST_F(SolveCli, AFailedRunKeepsAnEarlierResult) {
  solve(kSquareLamp);
  const std::string field = read("out/field.vtu"), report = read("out/report.json");
  const Result r = run("solve " + kSquareLamp + " --out out --tolerance 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(read("out/field.vtu"), field);
  EXPECT_EQ(read("out/report.json"), report);
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), "field.vtu isolux.vtp report.json");
  // The probe's output may not overwrite its inputs.
  expectRefused("probe out/field.vtu --points " + kFloorGrid + " --out out/field.vtu",
                "out/field.vtu: is the same file as the input");
}

}  // namespace
}  // namespace isolux
