// `isolux irradiance --reference montecarlo`: the extra column, agreement
// with the exact command within 4 standard errors in an occluded scene and
// with the disc's closed form, determinism, and usage errors that leave no
// output.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::expectOneLineError;
using cli_testing::Result;

class ReferenceCli : public cli_testing::CliFixture {};

// A square lamp, a square panel halfway down and a floor: points in the
// umbra, the penumbra and full light.
constexpr const char* kShadowScene = R"({"isolux": 1, "surfaces": [
  {"name": "lamp", "emission": 10,
   "vertices": [[-0.5,-0.5,2],[-0.5,0.5,2],[0.5,0.5,2],[0.5,-0.5,2]]},
  {"name": "panel", "reflectance": 0.5,
   "vertices": [[-0.3,-0.3,1],[0.3,-0.3,1],[0.3,0.3,1],[-0.3,0.3,1]]},
  {"name": "floor", "reflectance": 0.3,
   "vertices": [[-3,-3,0],[3,-3,0],[3,3,0],[-3,3,0]]}]})";

constexpr const char* kShadowPoints =
    "x,y,z,nx,ny,nz\n"
    "0,0,0,0,0,1\n"
    "0.05,0.02,0,0,0,1\n"
    "0.5,0.2,0,0,0,1\n"
    "-0.7,0.4,0,0,0,1\n"
    "1.5,0,0,0,0,1\n"
    "0.2,-0.6,0.5,0.3,0,1\n";

// The rows of an x,y,z,nx,ny,nz,E,E_standard_error CSV.
std::vector<std::vector<double>> parseReferenceCsv(const std::string& csv) {
  const std::vector<std::vector<double>> rows =
      cli_testing::rowsOf(csv, "x,y,z,nx,ny,nz,E,E_standard_error");
  for (const std::vector<double>& row : rows)
    EXPECT_EQ(row.size(), 8u);
  return rows;
}

TEST_F(ReferenceCli, AgreesWithTheExactCommandWithinFourStandardErrors) {
  write("s.json", kShadowScene);
  write("p.csv", kShadowPoints);
  Result r = run("irradiance s.json --points p.csv --out exact.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("irradiance s.json --points p.csv --out mc.csv --reference montecarlo --samples 20000");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto exact = cli_testing::parseResultCsv(/*allowNan=*/false, read("exact.csv"));
  const auto mc = parseReferenceCsv(read("mc.csv"));
  ASSERT_EQ(exact.size(), 6u);
  ASSERT_EQ(mc.size(), exact.size());
  int shadowed = 0, lit = 0;
  for (std::size_t i = 0; i < mc.size(); ++i) {
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(mc[i][c], exact[i][c]) << i;
    const double e = exact[i][6], estimate = mc[i][6], error = mc[i][7];
    if (error == 0) {  // the umbra: no ray gets through
      EXPECT_EQ(estimate, 0) << i;
      EXPECT_NEAR(e, 0, 1e-12) << i;
      ++shadowed;
      continue;
    }
    ++lit;
    EXPECT_GT(error, 0) << i;
    EXPECT_LT(error, 0.05 * estimate) << i;
    EXPECT_LT(std::abs(estimate - e), 4 * error)
        << i << ": " << estimate << " +- " << error << ", exact " << e;
  }
  EXPECT_EQ(shadowed, 2);
  EXPECT_EQ(lit, 4);
}

TEST_F(ReferenceCli, DiscLampAgreesWithItsClosedForm) {
  // E on the axis of a disc of radius R at height h: pi L R^2 / (h^2 + R^2).
  write("s.json", R"({"isolux": 1, "surfaces": [
    {"name": "lamp", "emission": 10, "disc": {"center": [0,0,2], "normal": [0,0,-1], "radius": 0.5}},
    {"name": "floor", "vertices": [[-3,-3,0],[3,-3,0],[3,3,0],[-3,3,0]]}]})");
  write("p.csv", "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n");
  const Result r = run("irradiance s.json --points p.csv --reference montecarlo --samples 40000");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parseReferenceCsv(r.out);
  ASSERT_EQ(rows.size(), 1u);
  const double closed = std::numbers::pi * 10 * 0.25 / (4 + 0.25);
  EXPECT_LT(std::abs(rows[0][6] - closed), 4 * rows[0][7]) << rows[0][6] << " +- " << rows[0][7];
}

TEST_F(ReferenceCli, SameSeedSameOutputAnotherSeedAnother) {
  write("s.json", kShadowScene);
  write("p.csv", kShadowPoints);
  const std::string base = "irradiance s.json --points p.csv --reference montecarlo --samples 300";
  const Result a = run(base), b = run(base), c = run(base + " --seed 1"),
               d = run(base + " --seed 2");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, c.out);  // 1 is the default
  EXPECT_NE(a.out, d.out);
}

TEST_F(ReferenceCli, BadOptionsExitTwoAndWriteNothing) {
  write("s.json", kShadowScene);
  write("p.csv", kShadowPoints);
  const std::string base = "irradiance s.json --points p.csv --out e.csv ";
  const std::pair<std::string, std::string> cases[] = {
      {"--reference montecarlo --samples 0", "irradiance: --samples: expected 2 to 100000000"},
      {"--reference montecarlo --samples 1", "irradiance: --samples: expected 2 to 100000000"},
      {"--reference montecarlo --samples -4", "irradiance: --samples: expected 2 to 100000000"},
      {"--reference montecarlo --samples 100000001", "irradiance: --samples: expected 2 to"},
      {"--reference montecarlo --samples 1e3", "irradiance: --samples: expected an integer"},
      {"--reference montecarlo --samples many", "irradiance: --samples: expected an integer"},
      {"--reference montecarlo --samples 99999999999999999999", "irradiance: --samples: '9"},
      {"--reference montecarlo --seed -1", "irradiance: --seed: expected a non-negative"},
      {"--samples 100", "irradiance: --samples needs --reference montecarlo"},
      {"--seed 3", "irradiance: --seed needs --reference montecarlo"},
      {"--reference exact",
       "irradiance: --reference: expected 'montecarlo' or 'pathtrace', got 'exact'"},
      {"--reference montecarlo --unoccluded", "irradiance: --reference montecarlo traces"},
  };
  for (const auto& [options, message] : cases) {
    const Result r = run(base + options);
    EXPECT_EQ(r.status, 2) << options;
    expectOneLineError(r, message);
    EXPECT_FALSE(exists("e.csv")) << options;
    EXPECT_EQ(listing(), "p.csv s.json") << options;
  }
}

TEST_F(ReferenceCli, HelpNamesTheOptions) {
  const Result r = run("irradiance --help");
  EXPECT_EQ(r.status, 0);
  for (const char* word : {"--reference montecarlo", "--samples N", "--seed S", "E_standard_error"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

}  // namespace
}  // namespace isolux
