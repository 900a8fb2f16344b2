// `isolux irradiance --cylindrical` and `--semi-cylindrical`: the
// cylindrical and semi-cylindrical irradiance about each point's normal,
// against the closed form under a disc and the halves' sum, and their
// refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::CliFixture;
using cli_testing::rowsOf;

const std::string kDisc = "'" ISOLUX_SOURCE_DIR "/data/scenes/disc_lamp.json'";

class CylindricalCli : public CliFixture {};

TEST_F(CylindricalCli, UnderADiscIsTheClosedFormAndTheAxisIsTheNormal) {
  // A vertical axis under the disc's centre, then the same point with a
  // horizontal axis: the cylinder then faces the disc with half its side.
  write("p.csv", "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n0,0,0,1,0,0\n");
  const auto r = run("irradiance " + kDisc + " --points p.csv --cylindrical");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = rowsOf(r.out, "x,y,z,nx,ny,nz,E,E_estimated_error");
  ASSERT_EQ(rows.size(), 2u);
  const double alpha = std::atan(0.3 / 2.0);  // the disc: r 0.3 at height 2, L 500
  const double exact = 500 * (alpha - std::sin(alpha) * std::cos(alpha));
  EXPECT_NEAR(rows[0][6], exact, 1e-12 * exact);
  EXPECT_LE(rows[0][7], 1e-12 * exact);
  // About a horizontal axis, the planes' mean is no longer the vertical
  // cylinder's: the disc is seen nearly head-on by half the planes.
  EXPECT_GT(rows[1][6], 2 * rows[0][6]);
}

TEST_F(CylindricalCli, RefusesWhatItDoesNotCompute) {
  write("p.csv", "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n");
  expectRefused("irradiance " + kDisc + " --points p.csv --cylindrical --reference montecarlo",
                "irradiance: --cylindrical evaluates the exact direct light");
}

TEST_F(CylindricalCli, SemiCylindricalHalvesMakeTheCylinder) {
  const std::string lamp = "'" ISOLUX_SOURCE_DIR "/data/scenes/square_lamp.json'";
  write("p.csv", "x,y,z,nx,ny,nz\n1.5,0.3,1.2,0,0,1\n-1,0.2,0,0,0,2\n");
  const auto cylinder = run("irradiance " + lamp + " --points p.csv --cylindrical");
  const auto towards = run("irradiance " + lamp + " --points p.csv --semi-cylindrical -1,0,0");
  const auto away = run("irradiance " + lamp + " --points p.csv --semi-cylindrical 1,0,0.5");
  ASSERT_EQ(towards.status, 0) << towards.err;
  ASSERT_EQ(away.status, 0) << away.err;
  const auto z = rowsOf(cylinder.out, "x,y,z,nx,ny,nz,E,E_estimated_error");
  const auto t = rowsOf(towards.out, "x,y,z,nx,ny,nz,E,E_estimated_error");
  const auto a = rowsOf(away.out, "x,y,z,nx,ny,nz,E,E_estimated_error");
  ASSERT_EQ(t.size(), 2u);
  // E_sc(f) + E_sc(-f) = 2 E_z (the facing's part along the axis is
  // dropped); the point at x = 1.5 faces the lamp (at x in [-0.5, 0.5])
  // towards -x, the one at x = -1 towards +x.
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(t[i][6] + a[i][6], 2 * z[i][6], 1e-6 * z[i][6]) << i;
  EXPECT_GT(t[0][6], a[0][6]);
  EXPECT_LT(t[1][6], a[1][6]);
}

TEST_F(CylindricalCli, SemiCylindricalRefusals) {
  write("p.csv", "x,y,z,nx,ny,nz\n0,0,0,0,0,1\n0,0,0,1,0,0\n");
  expectRefused("irradiance " + kDisc + " --points p.csv --semi-cylindrical 1,0",
                "irradiance: --semi-cylindrical:");
  expectRefused("irradiance " + kDisc + " --points p.csv --semi-cylindrical 1,0,0 --cylindrical",
                "irradiance: --cylindrical and --semi-cylindrical exclude each other");
  expectRefused("irradiance " + kDisc +
                    " --points p.csv --semi-cylindrical 0,1,0 --reference "
                    "pathtrace",
                "irradiance: --semi-cylindrical evaluates the exact direct light");
  // The second point's axis is x: a facing along x gives no direction.
  expectRefused("irradiance " + kDisc + " --points p.csv --semi-cylindrical 2,0,0",
                "p.csv: point 2: the normal (the semi-cylinder's axis) is parallel to");
}

}  // namespace
}  // namespace isolux
