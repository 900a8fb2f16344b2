// `isolux solve` writes DIR/isolux.vtp: every vertex of every line, probed
// on field.vtu with VTK's own shape functions, equals its level; the
// contours of the square lamp over its floor close round the centre; the
// default levels are round; --isolux-levels is checked before any work; a
// stale file goes when a solve draws no line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/polygon.h"
#include "io/field_vtk.h"
#include "io/isolux_vtp.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

const std::string kData = ISOLUX_SOURCE_DIR "/data/scenes/";
const std::string kSquareLamp = "'" + kData + "square_lamp.json'";

class IsoluxCli : public cli_testing::CliFixture {
 protected:
  IsoluxFile solve(const std::string& options) const {
    const cli_testing::Result r = run("solve " + kSquareLamp + " --out out --quiet " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    return readIsoluxVtp((dir / "out/isolux.vtp").string());
  }
};

// Whether the line's xy projection surrounds (0, 0).
bool surroundsTheCentre(const Isoline& line) {
  std::vector<Vec2d> xy;
  for (const Vec3d& p : line.points)
    xy.push_back({p.x, p.y});
  return insideCrossing(xy, {0, 0});
}

// Every vertex of every line, probed on DIR/field.vtu (VTK's own shape
// functions), is within 1e-6 of its line's level.
void expectVerticesOnTheirLevels(const IsoluxFile& file, const std::string& field) {
  std::vector<Vec3d> points, normals;
  std::vector<double> want;
  for (const Isoline& line : file.lines)
    for (const Vec3d& p : line.points) {
      points.push_back(p);
      normals.push_back({0, 0, 1});
      want.push_back(line.level);
    }
  const std::vector<double> probed = probeFieldVtu(field, points, normals);
  ASSERT_EQ(probed.size(), want.size());
  for (std::size_t k = 0; k < probed.size(); ++k)
    ASSERT_LT(std::abs(probed[k] - want[k]), 1e-6 * want[k])
        << points[k].x << " " << points[k].y << ": " << probed[k] << " for " << want[k];
}

TEST_F(IsoluxCli, EveryVertexProbesToItsLevelAndTheLampsContoursCloseRoundIt) {
  const IsoluxFile file = solve("");
  EXPECT_EQ(file.unit, "W/m^2");
  ASSERT_FALSE(file.lines.empty());
  // Round default levels, 8 to 15 of them, increasing.
  std::vector<double> levels;
  for (const Isoline& line : file.lines)
    if (levels.empty() || line.level != levels.back()) levels.push_back(line.level);
  EXPECT_GE(levels.size(), 7u);
  EXPECT_LE(levels.size(), 16u);
  EXPECT_TRUE(std::is_sorted(levels.begin(), levels.end()));
  const double step = levels[1] - levels[0];
  for (double level : levels)
    EXPECT_NEAR(level / step, std::round(level / step), 1e-9) << level;

  expectVerticesOnTheirLevels(file, (dir / "out/field.vtu").string());

  // The field is near radially symmetric about the lamp's axis: a level in
  // the middle of the range is one closed line round the centre.
  const double middle = levels[levels.size() / 2];
  int closedRound = 0, atMiddle = 0;
  for (const Isoline& line : file.lines) {
    if (line.level != middle) continue;
    ++atMiddle;
    if (line.closed && line.points.front() == line.points.back() && surroundsTheCentre(line))
      ++closedRound;
  }
  EXPECT_EQ(atMiddle, 1);
  EXPECT_EQ(closedRound, 1);
}

TEST_F(IsoluxCli, GivenLevelsAreDrawnAndAStaleFileGoes) {
  IsoluxFile file = solve("--isolux-levels 5,7.5,12");
  std::vector<double> levels;
  for (const Isoline& line : file.lines)
    if (levels.empty() || line.level != levels.back()) levels.push_back(line.level);
  EXPECT_EQ(levels, (std::vector<double>{5, 7.5, 12}));
  // Above the field's maximum: no line, and no isolux.vtp of the last solve.
  const cli_testing::Result r =
      run("solve " + kSquareLamp + " --out out --quiet --isolux-levels 1e6");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), "field.vtu report.json");
}

// The element baseline's triangles get their lines too, on the field it
// writes.
TEST_F(IsoluxCli, TheElementBaselineDrawsOnItsTriangles) {
  const IsoluxFile file = solve("--method elements --element-size 0.5 --isolux-levels 6,10");
  ASSERT_FALSE(file.lines.empty());
  expectVerticesOnTheirLevels(file, (dir / "out/field.vtu").string());
}

TEST_F(IsoluxCli, BadLevelsAreRefusedBeforeAnyWork) {
  for (const char* bad : {"0", "-1", "1,nan", "1,inf", "5,3", "2,2", "abc", "1,,2", "1,"})
    for (const char* method : {"", " --method elements --element-size 0.5"})
      expectRefused("solve " + kSquareLamp + method + " --out out --isolux-levels '" + bad + "'",
                    "solve: --isolux-levels: ");
}

}  // namespace
}  // namespace isolux
