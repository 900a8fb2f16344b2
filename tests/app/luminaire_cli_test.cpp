// `isolux irradiance --unoccluded` with luminaires in the scene: the light
// of a Lambertian table against the closed form of the uniform rectangle,
// added to the surfaces' light; the commands that do not yet include
// luminaires refuse them; `info` lists them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_fixture.h"
#include "tests/io/photometry_files.h"

namespace isolux {
namespace {

using cli_testing::Result;

class LuminaireCli : public cli_testing::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    std::filesystem::create_directories(dir / "files");
    // I0 cos gamma, every quarter degree: within h^2/6 = 3e-6 of Lambert.
    testing::IesOptions o;
    o.width = 0.3;
    o.length = 0.6;
    write("files/lambert.ies",
          testing::iesText(
              testing::tabulate(PhotometricType::kC, {0}, testing::angleRange(0, 90, 0.25),
                                [](double, double g) { return kI0 * std::cos(g * testing::kDeg); }),
              o));
  }
  static constexpr double kI0 = 1800;
};

// A rectangle with half sides a, b at height h above the point under its
// centre, facing it: four corner rectangles of the known form factor.
double squareClosedForm(double L, double a, double b, double h) {
  const double ra = std::sqrt(a * a + h * h), rb = std::sqrt(b * b + h * h);
  return 2 * L * (a / ra * std::atan(b / ra) + b / rb * std::atan(a / rb));
}

const std::string kScene = R"({"isolux": 2, "units": "photometric",
  "surfaces": [{"name": "floor", "vertices": [[-5,-5,0],[5,-5,0],[5,5,0],[-5,5,0]]}],
  "luminaires": [{"name": "L1", "photometry": "files/lambert.ies", "position": [1, 2, 2.5],
                  "multiplier": 0.5, "light_loss_factor": 0.8}]})";

TEST_F(LuminaireCli, IrradianceAddsTheLuminairesLight) {
  write("scene.json", kScene);
  write("points.csv", "x,y,z,nx,ny,nz\n1,2,0,0,0,1\n1,2,2.4,0,0,1\n9,9,9,0,0,1\n");
  const Result r =
      run("irradiance scene.json --points points.csv --unoccluded --tolerance 1e-5 --floor 0");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = cli_testing::parseResultCsv(/*allowNan=*/false, r.out);
  ASSERT_EQ(rows.size(), 3u);
  // Radiance I0 / A over the 0.6 x 0.3 opening, times 0.5 x 0.8.
  const double radiance = 0.4 * kI0 / (0.6 * 0.3);
  for (int i = 0; i < 2; ++i) {
    const double h = 2.5 - rows[i][2];
    const double expected = squareClosedForm(radiance, 0.3, 0.15, h);
    EXPECT_NEAR(rows[i][6], expected, 2e-5 * expected) << h;
  }
  EXPECT_EQ(rows[2][6], 0);  // above the luminaire, which emits nothing upwards

  // The default tolerance (1%) is within 1% of it.
  const Result loose = run("irradiance scene.json --points points.csv --unoccluded");
  ASSERT_EQ(loose.status, 0) << loose.err;
  const auto looseRows = cli_testing::parseResultCsv(false, loose.out);
  EXPECT_NEAR(looseRows[0][6], rows[0][6], 1e-2 * rows[0][6]);
}

TEST_F(LuminaireCli, CommandsWithoutLuminairesRefuseThem) {
  write("scene.json", kScene);
  write("points.csv", "x,y,z,nx,ny,nz\n1,2,0,0,0,1\n");
  const std::string place = "scene.json: luminaire 'L1' (luminaires[0]): ";
  expectRefused("irradiance scene.json --points points.csv --reference montecarlo",
                place +
                    "luminaires are not sampled by --reference montecarlo; --reference "
                    "pathtrace includes them");
  expectRefused("solve scene.json --out out", place + "'isolux solve' does not yet include");
  expectRefused("line scene.json --from 0,0,0 --to 1,0,0 --normal 0,0,1 --unoccluded",
                place + "'isolux line' does not yet include");
  expectRefused("irradiance scene.json --points points.csv --unoccluded --tolerance 2",
                "irradiance: --tolerance: must be in (0, 1)");
  write("plain.json", R"({"isolux": 2, "surfaces": []})");
  expectRefused("irradiance plain.json --points points.csv --unoccluded --tolerance 0.1",
                "irradiance: --tolerance bounds the light of luminaires; this scene has none");
  write("radiometric.json", R"({"isolux": 2, "luminaires": [{"name": "L1",
    "photometry": "files/lambert.ies", "position": [0, 0, 2]}]})");
  expectRefused("irradiance radiometric.json --points points.csv --unoccluded",
                "radiometric.json: top level: luminaires need \"units\": \"photometric\"");
}

// Without --unoccluded: a plate under half the opening darkens the point
// under it, and leaves a point it does not shadow as --unoccluded gives it
// (the floor through the points blocks nothing).
TEST_F(LuminaireCli, IrradianceCastsTheLuminairesShadows) {
  write("scene.json", R"({"isolux": 2, "units": "photometric",
  "surfaces": [{"name": "floor", "vertices": [[-5,-5,0],[5,-5,0],[5,5,0],[-5,5,0]]},
               {"name": "plate", "vertices": [[0,0,2],[1,0,2],[1,4,2],[0,4,2]]}],
  "luminaires": [{"name": "L1", "photometry": "files/lambert.ies", "position": [1, 2, 2.5]}]})");
  write("points.csv", "x,y,z,nx,ny,nz\n1,2,0,0,0,1\n4,2,0,0,0,1\n");
  const Result shadowed = run("irradiance scene.json --points points.csv --tolerance 1e-4");
  const Result open =
      run("irradiance scene.json --points points.csv --unoccluded --tolerance 1e-4");
  ASSERT_EQ(shadowed.status, 0) << shadowed.err;
  ASSERT_EQ(open.status, 0) << open.err;
  const auto s = cli_testing::parseResultCsv(false, shadowed.out);
  const auto o = cli_testing::parseResultCsv(false, open.out);
  // Under the opening's middle: the plate x in [0, 1] hides the half x < 1
  // of the (Lambertian, symmetric) opening, and half the light.
  EXPECT_NEAR(s[0][6], 0.5 * o[0][6], 1e-3 * o[0][6]);
  EXPECT_EQ(s[1][6], o[1][6]);
}

// A point in the opening's own plane, lit edge-on (an isotropic table
// emits along the plane) past a wall that may block that light: refused,
// naming the luminaire, rather than left unshadowed.
TEST_F(LuminaireCli, EdgeOnLightPastAnOccluderIsRefused) {
  write("files/iso.ies", testing::iesText(testing::tabulate(PhotometricType::kC, {0}, {0, 90, 180},
                                                            [](double, double) { return 500.0; }),
                                          {}));
  write("scene.json", R"({"isolux": 2, "units": "photometric",
  "surfaces": [{"name": "wall", "vertices": [[2,0,2],[2,4,2],[2,4,3],[2,0,3]]}],
  "luminaires": [{"name": "L1", "photometry": "files/iso.ies", "position": [1, 2, 2.5],
                  "opening": {"shape": "rectangle", "size": [0.6, 0.3]}}]})");
  write("points.csv", "x,y,z,nx,ny,nz\n3,2,2.5,-1,0,0\n");
  expectRefused("irradiance scene.json --points points.csv",
                "scene.json: luminaire 'L1' (luminaires[0]): lights a point in its opening's own "
                "plane that another surface may shadow");
  EXPECT_EQ(run("irradiance scene.json --points points.csv --unoccluded").status, 0);
}

// End to end: a tilted disc luminaire with upward light and a point one
// over a floor with a table between them: the exact shadowed irradiance
// (to 1%) against the path tracer's direct light (--bounces 0) within 4
// standard errors plus the bound, points under the table in the disc's
// umbra lit by the point light alone, exactly.
TEST_F(LuminaireCli, ShadowedIrradianceAgreesWithThePathTracer) {
  write("files/up.ies",
        testing::iesText(testing::tabulate(PhotometricType::kC, testing::angleRange(0, 180, 45),
                                           testing::angleRange(0, 180, 10),
                                           [](double c, double g) {
                                             const double s = 1 + 0.5 * std::cos(g * testing::kDeg);
                                             const double l = 1 + 0.6 *
                                                                      std::sin(g * testing::kDeg) *
                                                                      std::cos(c * testing::kDeg);
                                             return 900 * s * s * l * l;
                                           }),
                         {}));
  write("scene.json", R"({"isolux": 2, "units": "photometric",
  "surfaces": [{"name": "floor", "vertices": [[-3,-3,0],[3,-3,0],[3,3,0],[-3,3,0]]},
    {"name": "table", "vertices": [[-0.8,-0.5,0.75],[0.3,-0.5,0.75],[0.3,0.6,0.75],[-0.8,0.6,0.75]]},
    {"name": "under", "vertices": [[-0.8,-0.5,0.75],[-0.8,0.6,0.75],[0.3,0.6,0.75],[0.3,-0.5,0.75]]}],
  "luminaires": [{"name": "D", "photometry": "files/up.ies", "position": [0.2, 0.1, 2.2],
    "aim": [0.1, 0, -1], "spin_degrees": 20, "opening": {"shape": "disc", "size": 0.4}},
    {"name": "P", "photometry": "files/up.ies", "position": [-1, -1, 2], "opening": {"shape": "point"}}]})");
  std::string points = "x,y,z,nx,ny,nz\n";
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      points +=
          std::to_string(-1.2 + 0.6 * i) + "," + std::to_string(-1.2 + 0.6 * j) + ",0,0,0,1\n";
  write("points.csv", points);
  const Result exact = run("irradiance scene.json --points points.csv --out exact.csv");
  ASSERT_EQ(exact.status, 0) << exact.err;
  const Result traced =
      run("irradiance scene.json --points points.csv --reference pathtrace --bounces 0 --samples "
          "40000 --out traced.csv");
  ASSERT_EQ(traced.status, 0) << traced.err;
  const auto e = cli_testing::parseResultCsv(false, read("exact.csv"));
  // x,y,z,nx,ny,nz,E,E_standard_error,E_direct,E_direct_standard_error,...
  std::istringstream in(read("traced.csv"));
  std::string line;
  std::getline(in, line);
  std::size_t i = 0;
  int deterministic = 0;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ','))
      row.push_back(std::stod(field));
    ASSERT_LT(i, e.size());
    const double value = e[i][6], direct = row[8], error = row[9];
    EXPECT_LE(std::abs(direct - value), 4 * error + 0.01 * value) << "point " << i;
    if (error == 0) {
      EXPECT_NEAR(direct, value, 1e-12 * value) << "point " << i;
      ++deterministic;
    }
    ++i;
  }
  EXPECT_EQ(i, e.size());
  EXPECT_GE(deterministic, 1);  // under the table: the point light alone
}

// `isolux reference` path-traces the luminaires: on the floor under the
// Lambertian opening, the reference's direct part agrees with the exact
// value within 4 standard errors.
TEST_F(LuminaireCli, ReferenceTracesTheLuminaires) {
  write("scene.json", kScene);
  const Result r = run("reference scene.json --out ref.csv --points-per-surface 4 --samples 4000");
  ASSERT_EQ(r.status, 0) << r.err;
  // surface_id,x,y,z,nx,ny,nz,E,E_standard_error,E_direct,E_direct_standard_error,...
  std::vector<std::vector<double>> rows;
  std::istringstream in(read("ref.csv"));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      EXPECT_EQ(line.rfind("surface_id,x,y,z,nx,ny,nz,E,E_standard_error,E_direct,", 0), 0u);
      header = false;
      continue;
    }
    std::vector<double> row;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ','))
      row.push_back(std::stod(field));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 4u);
  std::string points = "x,y,z,nx,ny,nz\n";
  for (const auto& row : rows) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", row[1], row[2],
                  row[3], row[4], row[5], row[6]);
    points += buffer;
  }
  write("points.csv", points);
  const Result exact = run("irradiance scene.json --points points.csv --tolerance 1e-4");
  ASSERT_EQ(exact.status, 0) << exact.err;
  const auto e = cli_testing::parseResultCsv(false, exact.out);
  ASSERT_EQ(e.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_GT(rows[i][9], 0);
    EXPECT_LT(std::abs(rows[i][9] - e[i][6]), 4 * rows[i][10] + 1e-3 * e[i][6]) << i;
  }
}

TEST_F(LuminaireCli, InfoListsTheLuminaires) {
  write("scene.json", kScene);
  const Result r = run("info scene.json --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["luminaires"].size(), 1u);
  EXPECT_EQ(j["luminaires"][0]["name"], "L1");
  EXPECT_EQ(j["luminaires"][0]["opening"], "rectangle");
  // The Lambertian table's flux, pi I0, to the interpolation's accuracy.
  EXPECT_NEAR(j["luminaires"][0]["lumens"].get<double>(), 0.4 * 3.141592653589793 * kI0,
              1e-4 * kI0);
}

}  // namespace
}  // namespace isolux
