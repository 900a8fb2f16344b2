// `isolux irradiance --cylindrical`: the cylindrical irradiance about each
// point's normal, against the closed form under a disc, and its refusals.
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

}  // namespace
}  // namespace isolux
