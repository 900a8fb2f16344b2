// DIR/isolux.vtp (io/isolux_vtp.h): written and read back exactly, and the
// lines of a field file's cells skip the cells outside their surface.
#include "io/isolux_vtp.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

class IsoluxVtp : public testing::TempDirTest {};

TEST_F(IsoluxVtp, RoundTripsLinesLevelsAndUnit) {
  const std::vector<Isoline> lines = {
      {50, 3, {{0, 0, 0}, {1, 0.5, 0}, {2, 0, 0.25}}, false},
      {100, 7, {{0, 0, 1}, {1, 0, 1}, {0.1234567890123, 1, 1}, {0, 0, 1}}, true}};
  const std::string path = (dir / "isolux.vtp").string();
  writeIsoluxVtp(path, lines, "lx");
  EXPECT_EQ(testing::listDirectory(dir), "isolux.vtp");
  const IsoluxFile file = readIsoluxVtp(path);
  EXPECT_EQ(file.unit, "lx");
  ASSERT_EQ(file.lines.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(file.lines[k].level, lines[k].level);
    EXPECT_EQ(file.lines[k].surfaceId, lines[k].surfaceId);
    EXPECT_EQ(file.lines[k].closed, lines[k].closed);
    EXPECT_EQ(file.lines[k].points, lines[k].points);
  }
  EXPECT_THROW(readIsoluxVtp((dir / "missing.vtp").string()), InputError);
}

// Two bilinear cells side by side, the second outside its surface: lines
// only on the first.
TEST_F(IsoluxVtp, FieldLinesSkipCellsOutsideTheirSurface) {
  FieldFile field;
  field.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  field.irradiance = {0, 1, 2, 0, 1, 2};  // E = x
  field.irradianceUnit = "W/m^2";
  FieldFile::Cell a;
  a.type = 9;
  a.nodes = {0, 1, 4, 3};
  a.inside = 1;
  a.surfaceId = 4;
  FieldFile::Cell b = a;
  b.nodes = {1, 2, 5, 4};
  b.inside = 0;
  field.cells = {a, b};
  const double levels[] = {0.5, 1.5};
  const std::vector<Isoline> lines = fieldIsolines(field, levels);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].level, 0.5);
  EXPECT_EQ(lines[0].surfaceId, 4);
  ASSERT_EQ(lines[0].points.size(), 2u);
  for (const Vec3d& p : lines[0].points)
    EXPECT_DOUBLE_EQ(p.x, 0.5);
  // The default levels come from the inside cells' range, [0, 1].
  const std::vector<double> defaults = defaultIsoluxLevels(field);
  ASSERT_FALSE(defaults.empty());
  EXPECT_LT(defaults.back(), 1);
}

}  // namespace
}  // namespace isolux
