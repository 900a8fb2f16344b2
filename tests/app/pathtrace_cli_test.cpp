// The path-traced reference on the command line: `isolux irradiance
// --reference pathtrace` (columns, its direct part against the exact
// command, --bounces), `isolux reference` (points on every receiver) and
// `isolux compare` (a closed box solved with --interreflection agrees with
// its path-traced reference; direct light alone misses the ceiling's
// light), and usage errors that leave no output.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::Result;

class PathTraceCli : public cli_testing::CliFixture {};

constexpr const char* kColumns =
    "x,y,z,nx,ny,nz,E,E_standard_error,E_direct,E_direct_standard_error,E_indirect,"
    "E_indirect_standard_error,E_r,E_g,E_b,E_r_standard_error,E_g_standard_error,"
    "E_b_standard_error";

// A lamp, a panel halfway down and a floor, both reflecting (colour).
constexpr const char* kShadowScene = R"({"isolux": 2, "surfaces": [
  {"name": "lamp", "emission": [10, 8, 6],
   "vertices": [[-0.5,-0.5,2],[-0.5,0.5,2],[0.5,0.5,2],[0.5,-0.5,2]]},
  {"name": "panel", "reflectance": [0.6, 0.5, 0.4],
   "vertices": [[-0.3,-0.3,1],[0.3,-0.3,1],[0.3,0.3,1],[-0.3,0.3,1]]},
  {"name": "floor", "reflectance": [0.5, 0.4, 0.3],
   "vertices": [[-3,-3,0],[3,-3,0],[3,3,0],[-3,3,0]]}]})";

constexpr const char* kPoints =
    "x,y,z,nx,ny,nz\n"
    "0.5,0.2,0,0,0,1\n"
    "-0.7,0.4,0,0,0,1\n"
    "1.5,0,0,0,0,1\n"
    "0.1,0.1,1,0,0,-1\n";

using cli_testing::rowsOf;

TEST_F(PathTraceCli, DirectPartAgreesWithTheExactCommand) {
  write("s.json", kShadowScene);
  write("p.csv", kPoints);
  Result r = run("irradiance s.json --points p.csv --out exact.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("irradiance s.json --points p.csv --out pt.csv --reference pathtrace --samples 20000");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto exact = cli_testing::parseResultCsv(false, read("exact.csv"));
  const auto pt = rowsOf(read("pt.csv"), kColumns);
  ASSERT_EQ(pt.size(), exact.size());
  for (std::size_t i = 0; i < pt.size(); ++i) {
    ASSERT_EQ(pt[i].size(), 18u);
    const double e = pt[i][6], direct = pt[i][8], directError = pt[i][9], indirect = pt[i][10];
    EXPECT_LT(std::abs(direct - exact[i][6]), 4 * directError + 1e-12) << i;
    EXPECT_NEAR(e, direct + indirect, 1e-12 * e) << i;
    // E is the luminance of the RGB channels (Rec. 709).
    EXPECT_NEAR(e, 0.2126 * pt[i][12] + 0.7152 * pt[i][13] + 0.0722 * pt[i][14], 1e-12 * e) << i;
    EXPECT_GT(pt[i][7], 0) << i;
  }
  EXPECT_EQ(pt[3][8], 0);   // the panel's underside sees no lamp
  EXPECT_GT(pt[3][10], 0);  // but the floor's reflected light
}

TEST_F(PathTraceCli, ZeroBouncesLeavesNoIndirectLight) {
  write("s.json", kShadowScene);
  write("p.csv", kPoints);
  const Result r =
      run("irradiance s.json --points p.csv --reference pathtrace --samples 500 --bounces 0");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& row : rowsOf(r.out, kColumns)) {
    EXPECT_EQ(row[10], 0);
    EXPECT_EQ(row[6], row[8]);
  }
}

TEST_F(PathTraceCli, BadOptionsExitTwoAndWriteNothing) {
  write("s.json", kShadowScene);
  write("p.csv", kPoints);
  const std::string base = "irradiance s.json --points p.csv --out e.csv ";
  expectRefused(base + "--bounces 2", "irradiance: --bounces needs --reference montecarlo or");
  expectRefused(base + "--reference montecarlo --bounces 2",
                "irradiance: --bounces needs --reference pathtrace");
  expectRefused(base + "--reference pathtrace --bounces 1001",
                "irradiance: --bounces: expected 0 to 1000");
  expectRefused(base + "--reference pathtrace --unoccluded",
                "irradiance: --reference pathtrace traces");
  expectRefused("reference s.json", "reference: missing --out");
  expectRefused("reference s.json --out r.csv --points-per-surface 0",
                "reference: --points-per-surface: expected 1 to 10000");
  expectRefused("reference s.json --out s.json", "");
  expectRefused("compare out", "compare: expected DIR and REFERENCE.csv");
  expectRefused("compare out.vtu p.csv --floor 1", "compare: --floor: expected a number in [0, 1)");
  expectRefused("compare out.vtu p.csv --part indirect",
                "compare: --part: expected 'total' or 'direct', got 'indirect'");
  write("total.csv", "surface_id,x,y,z,nx,ny,nz,E,E_standard_error\n0,0,0,0,0,0,1,3,0.1\n");
  expectRefused("compare out.vtu total.csv --part direct", "total.csv: line 1: --part direct");
  write("bad.csv", "surface_id,x,y,z,nx,ny,nz,E\n0,0,0,0,0,0,1,3\n");
  expectRefused("compare missing bad.csv", "bad.csv: line 1");
}

// A 2 m closed box, reflectance 0.5 (0.6, 0.5, 0.4 on the floor), lit by a
// lamp set into the ceiling (the ceiling is four pieces around it): a
// convex enclosure, so `isolux solve` needs no visibility.
constexpr const char* kClosedBox = R"({"isolux": 2, "surfaces": [
  {"name": "lamp", "emission": 20, "reflectance": 0.5,
   "vertices": [[0.75,0.75,2],[0.75,1.25,2],[1.25,1.25,2],[1.25,0.75,2]]},
  {"name": "floor", "reflectance": [0.6, 0.5, 0.4], "vertices": [[0,0,0],[2,0,0],[2,2,0],[0,2,0]]},
  {"name": "wall x0", "reflectance": 0.5, "vertices": [[0,0,0],[0,2,0],[0,2,2],[0,0,2]]},
  {"name": "wall x2", "reflectance": 0.5, "vertices": [[2,0,0],[2,0,2],[2,2,2],[2,2,0]]},
  {"name": "wall y0", "reflectance": 0.5, "vertices": [[0,0,0],[0,0,2],[2,0,2],[2,0,0]]},
  {"name": "wall y2", "reflectance": 0.5, "vertices": [[0,2,0],[2,2,0],[2,2,2],[0,2,2]]},
  {"name": "ceiling a", "reflectance": 0.5, "vertices": [[0,0,2],[0,2,2],[0.75,2,2],[0.75,0,2]]},
  {"name": "ceiling b", "reflectance": 0.5,
   "vertices": [[1.25,0,2],[1.25,2,2],[2,2,2],[2,0,2]]},
  {"name": "ceiling c", "reflectance": 0.5,
   "vertices": [[0.75,0,2],[0.75,0.75,2],[1.25,0.75,2],[1.25,0,2]]},
  {"name": "ceiling d", "reflectance": 0.5,
   "vertices": [[0.75,1.25,2],[0.75,2,2],[1.25,2,2],[1.25,1.25,2]]}]})";

// --points-per-m2: ceil(D x area) points where that exceeds K; every point
// inside its receiver (the box's faces are axis-aligned rectangles), off
// its edges, with the receiver's normal.
TEST_F(PathTraceCli, ReferencePointsFollowTheAreaAndStayInside) {
  write("box.json", kClosedBox);
  const Result r =
      run("reference box.json --out ref.csv --points-per-surface 1 --points-per-m2 3 --samples 16");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = rowsOf(read("ref.csv"), std::string("surface_id,") + kColumns);
  // Floor and walls: 4 m^2, 12 each; ceilings a and b 1.5 m^2 (5), c and
  // d 0.375 m^2 (2).
  std::map<int, int> count;
  for (const auto& row : rows)
    ++count[static_cast<int>(row[0])];
  const std::map<int, int> expected = {{1, 12}, {2, 12}, {3, 12}, {4, 12}, {5, 12},
                                       {6, 5},  {7, 5},  {8, 2},  {9, 2}};
  EXPECT_EQ(count, expected);
  const double bounds[10][6] = {{},
                                {0, 2, 0, 2, 0, 0},
                                {0, 0, 0, 2, 0, 2},
                                {2, 2, 0, 2, 0, 2},
                                {0, 2, 0, 0, 0, 2},
                                {0, 2, 2, 2, 0, 2},
                                {0, 0.75, 0, 2, 2, 2},
                                {1.25, 2, 0, 2, 2, 2},
                                {0.75, 1.25, 0, 0.75, 2, 2},
                                {0.75, 1.25, 1.25, 2, 2, 2}};
  const double normals[10][3] = {{},         {0, 0, 1},  {1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, -1}, {0, 0, -1}, {0, 0, -1}, {0, 0, -1}};
  for (const auto& row : rows) {
    const int id = static_cast<int>(row[0]);
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = bounds[id][2 * axis], hi = bounds[id][2 * axis + 1];
      if (lo == hi) {
        EXPECT_NEAR(row[1 + axis], lo, 1e-12) << id;
      } else {
        EXPECT_GT(row[1 + axis], lo) << id;
        EXPECT_LT(row[1 + axis], hi) << id;
      }
      EXPECT_EQ(row[4 + axis], normals[id][axis]) << id;
    }
  }
}

TEST_F(PathTraceCli, InterreflectionSolveAgreesWithItsReference) {
  write("box.json", kClosedBox);
  Result r = run("reference box.json --out ref.csv --points-per-surface 12 --samples 8192");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("108 points on 9 surfaces"), std::string::npos) << r.out;
  const auto rows = rowsOf(read("ref.csv"), std::string("surface_id,") + (kColumns + 0));
  ASSERT_EQ(rows.size(), 108u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 19u);
    EXPECT_LT(row[8], 0.015 * row[7]);  // the reference's own noise: under 1.5% everywhere
  }

  r = run("solve box.json --out full --interreflection --element-size 0.25 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("compare full ref.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json full = nlohmann::json::parse(r.out);
  // The margin: the direct reconstruction's 5% tolerance (it is usually far
  // tighter) and the indirect field's 0.25 m elements, linear between
  // vertex averages, which do not resolve the fall of the ceiling's
  // (reflected only) light towards the walls: measured 2.4% RMS and 16% at
  // worst, on the ceiling 2 cm from a wall; the reference's own noise is
  // 0.7% RMS.
  EXPECT_LT(full["all"]["rms_relative_error"].get<double>(), 0.04) << r.out;
  EXPECT_LT(full["all"]["max_relative_error"].get<double>(), 0.25) << r.out;
  EXPECT_EQ(full["all"]["missing"].get<int>(), 0);
  EXPECT_EQ(full["all"]["unlit"].get<int>(), 0);  // every point of a closed box sees light
  EXPECT_EQ(full["surfaces"].size(), 9u);

  r = run("solve box.json --out direct --no-interreflection --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("compare direct/field.vtu ref.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json direct = nlohmann::json::parse(r.out);
  // Without interreflection the ceiling gets nothing (it faces away from
  // the lamp in its own plane): 100% error at every one of its points.
  for (const auto& s : direct["surfaces"]) {
    if (s["name"].get<std::string>().rfind("ceiling", 0) != 0) continue;
    EXPECT_EQ(s["solve_mean"].get<double>(), 0) << s;
    EXPECT_NEAR(s["max_relative_error"].get<double>(), 1, 1e-12) << s;
    EXPECT_EQ(s["beyond"], s["points"]) << s;
  }
  EXPECT_GT(direct["all"]["rms_relative_error"].get<double>(),
            3 * full["all"]["rms_relative_error"].get<double>());
  // Against the reference's direct part the direct solve agrees (its 5%
  // tolerance; the ceiling is 0 in both).
  r = run("compare direct ref.csv --part direct --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json directPart = nlohmann::json::parse(r.out);
  EXPECT_EQ(directPart["part"], "direct");
  EXPECT_LT(directPart["all"]["rms_relative_error"].get<double>(), 0.02) << r.out;
  EXPECT_LT(directPart["all"]["max_relative_error"].get<double>(), 0.05) << r.out;
  EXPECT_EQ(directPart["all"]["beyond"].get<int>(), 0) << r.out;

  // The table form names every surface.
  r = run("compare full ref.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"floor", "wall x0", "ceiling d", "all"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace isolux
