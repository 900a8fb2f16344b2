// Progress and Ctrl-C in `isolux solve`, run as a user would: progress
// lines on stderr unless --quiet (which leaves stderr empty), phase timings
// with --verbose, peak memory in the report; SIGINT during a long solve
// stops it with status 130, leaves no file behind and an earlier result
// intact.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/app/background_process.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::BackgroundIsolux;
using cli_testing::Result;
using nlohmann::json;

const std::string kSquareLamp = "'" ISOLUX_SOURCE_DIR "/data/scenes/square_lamp.json'";

// A 1 m lamp over a floor of n x n tiles, each its own receiver.
std::string tiledFloor(int n) {
  json surfaces = json::array();
  surfaces.push_back(
      {{"name", "lamp"},
       {"vertices", {{-0.5, -0.5, 2.5}, {-0.5, 0.5, 2.5}, {0.5, 0.5, 2.5}, {0.5, -0.5, 2.5}}},
       {"emission", 100}});
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double d = 4.0 / n, x = -2 + i * d, y = -2 + j * d;
      surfaces.push_back(
          {{"name", "tile " + std::to_string(i) + "," + std::to_string(j)},
           {"vertices", {{x, y, 0}, {x + d, y, 0}, {x + d, y + d, 0}, {x, y + d, 0}}}});
    }
  }
  return json{{"isolux", 1}, {"surfaces", surfaces}}.dump();
}

class InterruptCli : public cli_testing::CliFixture {};

// The interreflection pass reports its progress too (the corridor's takes
// minutes): its first tenth from all of the unshot flux to the tolerance on
// a log scale, the rest the final gather's points over their budget.
TEST_F(InterruptCli, InterreflectionReportsItsProgress) {
  const Result r = run("solve '" ISOLUX_SOURCE_DIR "/data/scenes/room.json' --out r");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("isolux solve: 0/100 interreflection (shots, then the final gather) (0%)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(
      r.err.find(
          "isolux solve: 100/100 interreflection (shots, then the final gather) (100%), done in "),
      std::string::npos)
      << r.err;
  const Result off =
      run("solve '" ISOLUX_SOURCE_DIR "/data/scenes/room.json' --out s --no-interreflection");
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_EQ(off.err.find("interreflection (shots"), std::string::npos) << off.err;
}

TEST_F(InterruptCli, ProgressLinesUnlessQuietAndPhaseTimingsWhenVerbose) {
  const Result normal = run("solve " + kSquareLamp + " --out a");
  ASSERT_EQ(normal.status, 0) << normal.err;
  EXPECT_NE(normal.err.find("isolux solve: 0/1 surfaces (0%)"), std::string::npos) << normal.err;
  EXPECT_NE(normal.err.find("isolux solve: 1/1 surfaces (100%), done in "), std::string::npos)
      << normal.err;
  EXPECT_EQ(normal.err.find(" read "), std::string::npos) << normal.err;

  const Result quiet = run("solve " + kSquareLamp + " --out b --quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");

  const Result verbose = run("solve " + kSquareLamp + " --out c --verbose");
  ASSERT_EQ(verbose.status, 0) << verbose.err;
  for (const char* phase : {"isolux solve: read ", "isolux solve: solve ", "isolux solve: write "})
    EXPECT_NE(verbose.err.find(phase), std::string::npos) << verbose.err;

  const Result both = run("solve " + kSquareLamp + " --out d --quiet --verbose");
  EXPECT_EQ(both.status, 2);
  cli_testing::expectOneLineError(both, "solve: --quiet and --verbose exclude each other");

  // The report's peak memory is this process's, in bytes: more than 8 MiB
  // (the shared libraries alone - Embree, VTK, TBB, libstdc++ - exceed it;
  // the same figure taken as KiB would be 1024x smaller), and a whole
  // number of KiB. Not the executable's file size: under the asan preset
  // the file is mostly debug information that is never loaded (239 MB
  // against a 167 MB peak).
  const json report = json::parse(read("a/report.json"));
  const auto peak = report.at("peak_memory_bytes").get<long long>();
  EXPECT_GT(peak, 8ll << 20);
  EXPECT_EQ(peak % 1024, 0);
  EXPECT_TRUE(report.at("phases").contains("solve"));
}

TEST_F(InterruptCli, CtrlCStopsASolveCleanlyAndKeepsTheEarlierResult) {
  // An earlier, complete result in out/.
  ASSERT_EQ(run("solve " + kSquareLamp + " --out out --quiet").status, 0);
  const std::string field = read("out/field.vtu"), report = read("out/report.json");
  ASSERT_FALSE(field.empty());

  // 64 surfaces of 10^6 samples each: seconds of work, interrupted as soon
  // as the first progress line shows the solve has started.
  write("tiles.json", tiledFloor(8));
  BackgroundIsolux solve(dir, {"solve", "tiles.json", "--out", "out", "--method", "uniform-linear",
                               "--budget", "1000000"});
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
    return solve.err().find("isolux solve: 0/64 surfaces") != std::string::npos;
  })) << solve.err();
  solve.signal(SIGINT);
  const int status = solve.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = solve.err();
  EXPECT_EQ(err.substr(err.rfind('\n', err.size() - 2) + 1), "isolux: interrupted\n") << err;
  // The solve had not finished: nothing was written, nothing left over.
  EXPECT_EQ(err.find("64/64"), std::string::npos) << err;
  solve.removeCaptures();
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), "field.vtu isolux.vtp report.json");
  EXPECT_EQ(read("out/field.vtu"), field);
  EXPECT_EQ(read("out/report.json"), report);
}

// A regression: Ctrl-C while the office's shadowed receivers are meshed
// (nested parallel loops, which TBB cancels silently along with the
// receivers' loop) crashed with a segmentation fault instead of stopping.
TEST_F(InterruptCli, CtrlCWhileShadowsAreMeshedStopsCleanly) {
  BackgroundIsolux solve(dir, {"solve", ISOLUX_SOURCE_DIR "/data/scenes/office/office.json",
                               "--out", "out", "--threads", "2", "--no-interreflection"});
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
    return solve.err().find("shadowed surfaces") != std::string::npos;
  })) << solve.err();
  // Into the first receivers' meshes.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  solve.signal(SIGINT);
  const int status = solve.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130) << solve.err();
  solve.removeCaptures();
  EXPECT_FALSE(exists("out/field.vtu"));
}

}  // namespace
}  // namespace isolux
