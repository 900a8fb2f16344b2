// `isolux reproduce --animation`, run as a user would on a reduced sequence
// (4 frames, a 32-pixel raster, one table configuration): animation.json
// has every frame and both methods, the temporal error from frame 1 on and
// means that are the frames' means; strip.png decodes to the documented
// layout; one .vtu per frame and a .pvd listing them; a bad --frames exits
// 2 leaving nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/field_vtk.h"
#include "tests/app/cli_fixture.h"
#include "tests/support/png_read.h"

namespace isolux {
namespace {

using cli_testing::expectOneLineError;
using cli_testing::Result;
using nlohmann::json;

const std::string kData = "'" ISOLUX_SOURCE_DIR "/data/reproduce'";
const std::string kReduced = "reproduce --suites 1 --configs 1 --raster 32 --data " + kData;

class ReproduceAnimationCli : public cli_testing::CliFixture {};

TEST_F(ReproduceAnimationCli, WritesTheJsonTheStripAndTheTimeSeries) {
  const Result r = run(kReduced + " --animation --frames 4 --out out");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("animation, 4 frames: temporal error Struct"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 7 animation files in out/animation"), std::string::npos) << r.out;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), "animation table1.json table1.md");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out" / "animation"),
            "animation.json frame_000.vtu frame_001.vtu frame_002.vtu frame_003.vtu strip.png "
            "structured.pvd");

  // animation.json: 4 frames, both methods, temporal error from frame 1 on,
  // the means those of the frames.
  const json a = json::parse(read("out/animation/animation.json"));
  EXPECT_EQ(a["frame_count"], 4);
  EXPECT_EQ(a["raster"], 32);
  ASSERT_EQ(a["frames"].size(), 4u);
  for (const char* method : {"structured", "uniform_linear"}) {
    double maxRelative = 0, peak = 0, temporal = 0;
    for (int k = 0; k < 4; ++k) {
      const json& frame = a["frames"][k];
      EXPECT_EQ(frame["frame"], k);
      EXPECT_GT(frame["evaluations"][method].get<long long>(), 0);
      const json& m = frame[method];
      EXPECT_GE(m["max_relative"].get<double>(), 0) << method << k;
      EXPECT_GE(m["peak_position_error"].get<double>(), 0) << method << k;
      maxRelative += m["max_relative"].get<double>();
      peak += m["peak_position_error"].get<double>();
      if (k == 0) {
        EXPECT_TRUE(m["temporal_error"].is_null());
      } else {
        ASSERT_TRUE(m["temporal_error"].is_number()) << method << k;
        EXPECT_GT(m["temporal_error"].get<double>(), 0) << method << k;
        temporal += m["temporal_error"].get<double>();
      }
    }
    const json& mean = a["mean"][method];
    EXPECT_DOUBLE_EQ(mean["max_relative"].get<double>(), maxRelative / 4) << method;
    EXPECT_DOUBLE_EQ(mean["peak_position_error"].get<double>(), peak / 4) << method;
    EXPECT_DOUBLE_EQ(mean["temporal_error"].get<double>(), temporal / 3) << method;
  }
  // The source moves from x = -2.5 to 2.5 at y = 0.2, z = 1.2.
  EXPECT_EQ(a["frames"][0]["source_centre"], json::array({-2.5, 0.2, 1.2}));
  EXPECT_DOUBLE_EQ(a["frames"][3]["source_centre"][0].get<double>(), 2.5);

  // strip.png: fewer than 8 frames, so all 4 side by side, 3 rows.
  const std::string strip = (dir / "out" / "animation" / "strip.png").string();
  const testing::DecodedPng image = testing::readPng(strip);
  ASSERT_TRUE(image.ok) << image.message;
  EXPECT_EQ(image.width, 4u * 32u);
  EXPECT_EQ(image.height, 3u * 32u);

  // The .pvd lists the four frames with timestep = frame index.
  const std::string pvd = read("out/animation/structured.pvd");
  EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos) << pvd;
  for (int k = 0; k < 4; ++k) {
    const std::string entry = "<DataSet timestep=\"" + std::to_string(k) + "\" file=\"frame_00" +
                              std::to_string(k) + ".vtu\"/>";
    EXPECT_NE(pvd.find(entry), std::string::npos) << entry << "\n" << pvd;
    // Each frame's field file reads back: one surface, the floor, its
    // points in z = 0 within the 4 m x 3 m rectangle.
    const FieldFile field = readFieldVtu(
        (dir / "out" / "animation" / ("frame_00" + std::to_string(k) + ".vtu")).string());
    EXPECT_EQ(field.surfaceNames, std::vector<std::string>{"floor"});
    EXPECT_FALSE(field.cells.empty());
    for (const Vec3d& p : field.points) {
      EXPECT_NEAR(p.z, 0, 1e-12);
      EXPECT_LE(std::abs(p.x), 2 + 1e-12);
      EXPECT_LE(std::abs(p.y), 1.5 + 1e-12);
    }
  }
}

// More than 8 frames: 8 of them in the strip, the first and the last among them.
TEST_F(ReproduceAnimationCli, StripShowsEightEvenlySpacedFrames) {
  const Result r = run(kReduced + " --animation --frames 10 --quiet --out out");
  ASSERT_EQ(r.status, 0) << r.err;
  const json a = json::parse(read("out/animation/animation.json"));
  EXPECT_EQ(a["strip_frames"], json::array({0, 1, 3, 4, 5, 6, 8, 9}));
  const std::string strip = (dir / "out" / "animation" / "strip.png").string();
  const testing::DecodedPng image = testing::readPng(strip);
  ASSERT_TRUE(image.ok) << image.message;
  EXPECT_EQ(image.width, 8u * 32u);
  EXPECT_EQ(image.height, 3u * 32u);
}

TEST_F(ReproduceAnimationCli, BadFramesExitsTwoAndWritesNothing) {
  for (const char* bad : {" --animation --frames 1", " --animation --frames 1001",
                          " --animation --frames x", " --frames 4", " --animation --frames"}) {
    const std::string before = listing();
    const Result r = run(kReduced + " --out out" + bad);
    EXPECT_EQ(r.status, 2) << bad;
    expectOneLineError(r, "reproduce: ");
    EXPECT_NE(r.err.find("--frames"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(listing(), before) << bad;
  }
}

}  // namespace
}  // namespace isolux
