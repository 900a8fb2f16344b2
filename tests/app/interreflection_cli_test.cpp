// Interreflection in `isolux solve` (on by default) on a closed cube whose
// ceiling is the lamp: the reflected light is added to the field
// (irradiance_indirect holds it), the report's energy balance closes and
// says why the pass ran or was skipped, --no-interreflection turns it off,
// the default element size follows its documented rule, occluded scenes
// use shadow rays, and --element-size and --unshot are validated.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "io/field_lookup.h"
#include "io/field_vtk.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using nlohmann::json;

class InterreflectionCli : public cli_testing::CliFixture {};

TEST_F(InterreflectionCli, ReflectedLightIsAddedAndTheBalanceCloses) {
  write("cube.json", cli_testing::kClosedCube);
  // With reflected light the direct light gets half the tolerance
  // (docs/cli.md): the direct-only solve to compare with is at 2.5%.
  cli_testing::Result r =
      run("solve cube.json --out direct --quiet --no-interreflection --tolerance 0.025");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("solve cube.json --out total --quiet --element-size 0.5");
  ASSERT_EQ(r.status, 0) << r.err;
  const json report = json::parse(read("total/report.json"));
  EXPECT_EQ(report["tolerance"], 0.05);
  EXPECT_EQ(report["direct_tolerance"], 0.025);
  EXPECT_EQ(json::parse(read("direct/report.json"))["direct_tolerance"], 0.025);
  const json& pass = report["interreflection"];
  ASSERT_TRUE(pass["ran"].get<bool>());
  EXPECT_EQ(pass["reason"], "some reflectance is above zero");
  EXPECT_EQ(pass["element_size"], 0.5);
  EXPECT_EQ(pass["visibility"], "enclosure");
  EXPECT_TRUE(pass["converged"].get<bool>());
  EXPECT_LE(pass["unshot_ratio"].get<double>(), 1e-3);
  EXPECT_LT(pass["balance"]["relative_residual"].get<double>(), 1e-6);
  EXPECT_GT(pass["elements"].get<int>(), 5 * 16);
  // The final gather: at least every element vertex gathered.
  ASSERT_TRUE(pass["final_gather"].is_object());
  EXPECT_GT(pass["final_gather"]["points"].get<int>(), pass["elements"].get<int>() / 2);
  EXPECT_GE(pass["final_gather"]["triangles"].get<int>(), pass["elements"].get<int>());
  EXPECT_GE(pass["final_gather"]["rounds"].get<int>(), 0);
  EXPECT_GE(pass["final_gather"]["seconds"].get<double>(), 0);
  const json off = json::parse(read("direct/report.json"))["interreflection"];
  EXPECT_FALSE(off["ran"].get<bool>());
  EXPECT_EQ(off["reason"], "--no-interreflection");

  // Node by node: total = direct + indirect, the indirect part positive.
  // The total's cells are the direct ones cut where the reflected light
  // needs it (docs/outputs.md): a node of the direct file keeps its value
  // (the reconstruction's nodes crowd within 1e-10 m of the edges that meet
  // the emitting ceiling, where E jumps to 0 in the plane itself), and a
  // new node is looked up in the direct field on its own surface.
  const std::string directPath = (dir / "direct/field.vtu").string();
  const FieldFile direct = readFieldVtu(directPath);
  const FieldFile total = readFieldVtu((dir / "total/field.vtu").string());
  const FieldLookup lookup(direct, directPath);
  std::vector<int> surfaceOf(total.points.size(), -1), directSurfaceOf(direct.points.size(), -1);
  for (const FieldFile::Cell& c : total.cells)
    for (long long n : c.nodes)
      surfaceOf[static_cast<std::size_t>(n)] = c.surfaceId;
  for (const FieldFile::Cell& c : direct.cells)
    for (long long n : c.nodes)
      directSurfaceOf[static_cast<std::size_t>(n)] = c.surfaceId;
  std::map<std::tuple<int, double, double, double>, double> directNodes;
  for (std::size_t i = 0; i < direct.points.size(); ++i)
    directNodes[{directSurfaceOf[i], direct.points[i].x, direct.points[i].y, direct.points[i].z}] =
        direct.irradiance[i];
  std::size_t kept = 0;
  for (std::size_t i = 0; i < total.points.size(); ++i) {
    const Vec3d& p = total.points[i];
    const auto it = directNodes.find({surfaceOf[i], p.x, p.y, p.z});
    double e;
    if (it != directNodes.end()) {
      e = it->second;
      ++kept;
    } else {
      const FieldSample sample = lookup.sample(surfaceOf[i], p);
      ASSERT_TRUE(sample) << i;
      e = sample(direct.irradiance);
    }
    EXPECT_GT(total.irradiance[i], e) << i << " at " << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(total.radiosity[i], 0.5 * total.irradiance[i], 1e-12 * total.irradiance[i]);
  }
  EXPECT_EQ(kept, direct.points.size());  // every node of the direct field is still there
}

// --interreflection, the old way to ask for the pass, is still accepted:
// the same numbers as the default.
TEST_F(InterreflectionCli, TheOldFlagGivesTheDefault) {
  write("cube.json", cli_testing::kClosedCube);
  ASSERT_EQ(run("solve cube.json --out a --quiet --element-size 0.7").status, 0);
  ASSERT_EQ(run("solve cube.json --out b --quiet --element-size 0.7 --interreflection").status, 0);
  const FieldFile a = readFieldVtu((dir / "a/field.vtu").string());
  const FieldFile b = readFieldVtu((dir / "b/field.vtu").string());
  EXPECT_EQ(a.irradiance, b.irradiance);
}

// Without --element-size: about 400 elements over the scene's area A, edge
// sqrt(4 A / 400) (docs/cli.md); the cube's six 2 x 2 m faces: A = 24 m^2.
TEST_F(InterreflectionCli, DefaultElementSizeFollowsTheArea) {
  write("cube.json", cli_testing::kClosedCube);
  ASSERT_EQ(run("solve cube.json --out out --quiet").status, 0);
  const json pass = json::parse(read("out/report.json"))["interreflection"];
  EXPECT_NEAR(pass["element_size"].get<double>(), std::sqrt(4 * 24.0 / 400), 1e-12);
}

// No reflectance anywhere: no pass, and the report says why.
TEST_F(InterreflectionCli, NothingReflectsSoThePassIsSkipped) {
  write("dark.json", R"({"isolux": 1, "surfaces": [
    {"name": "lamp", "emission": 10, "vertices": [[0,0,2],[0,1,2],[1,1,2],[1,0,2]]},
    {"name": "floor", "vertices": [[-1,-1,0],[2,-1,0],[2,2,0],[-1,2,0]]}]})");
  ASSERT_EQ(run("solve dark.json --out out --quiet").status, 0);
  const json report = json::parse(read("out/report.json"));
  const json& pass = report["interreflection"];
  EXPECT_FALSE(pass["ran"].get<bool>());
  EXPECT_EQ(pass["reason"], "every reflectance is zero");
  // Nothing reflected: the direct light has the whole tolerance.
  EXPECT_EQ(report["direct_tolerance"], 0.05);
}

// A two-sided table between the lamp and a reflecting floor: not a convex
// enclosure, so the pass uses shadow rays (docs/radiosity.md), and the
// balance still closes; --unoccluded asserts nothing blocks, for reflected
// light too.
TEST_F(InterreflectionCli, OccludedScenesUseShadowRays) {
  write("table.json", R"({"isolux": 1, "surfaces": [
    {"name": "lamp", "emission": 10, "vertices": [[0,0,2],[0,1,2],[1,1,2],[1,0,2]]},
    {"name": "floor", "reflectance": 0.5, "vertices": [[-1,-1,0],[2,-1,0],[2,2,0],[-1,2,0]]},
    {"name": "top", "reflectance": 0.4, "vertices": [[0.2,0.2,1],[0.8,0.2,1],[0.8,0.8,1],[0.2,0.8,1]]},
    {"name": "under", "reflectance": 0.4, "vertices": [[0.2,0.2,1],[0.2,0.8,1],[0.8,0.8,1],[0.8,0.2,1]]}]})");
  cli_testing::Result r = run("solve table.json --out rays --quiet --element-size 0.4");
  ASSERT_EQ(r.status, 0) << r.err;
  const json pass = json::parse(read("rays/report.json"))["interreflection"];
  ASSERT_TRUE(pass["ran"].get<bool>());
  EXPECT_EQ(pass["visibility"], "rays");
  EXPECT_LT(pass["balance"]["relative_residual"].get<double>(), 1e-6);
  r = run("solve table.json --out free --quiet --element-size 0.4 --unoccluded");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(read("free/report.json"))["interreflection"]["visibility"], "enclosure");
}

TEST_F(InterreflectionCli, OptionsAreValidated) {
  write("cube.json", cli_testing::kClosedCube);
  for (const char* args :
       {"--no-interreflection --element-size 0.5", "--no-interreflection --unshot 0.01",
        "--interreflection --no-interreflection", "--element-size 0", "--unshot 1"}) {
    const cli_testing::Result r = run(std::string("solve cube.json --out out ") + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_FALSE(exists("out")) << args;
  }
}

}  // namespace
}  // namespace isolux
