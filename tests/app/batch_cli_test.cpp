// `isolux batch`, run as a user would: each item's files are those of the
// same `isolux solve` run directly (the oracle: the command batch runs, but
// run here by hand, and for animation frames on a scene moved by hand); a
// failing item is reported and the others are solved; manifest errors exit
// 2 before any work; a batch killed with SIGKILL resumes (finished items
// untouched, the killed one redone, results equal a clean run's); Ctrl-C
// stops the children and keeps what finished; --quiet leaves stderr empty.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/background_process.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::BackgroundIsolux;
using cli_testing::Result;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string kScenes = ISOLUX_SOURCE_DIR "/data/scenes/";

// The lamp of square_lamp.json moved by `offset` (exact in binary).
std::string squareLampMovedBy(double dx, double dz) {
  json scene = json::parse(std::ifstream(kScenes + "square_lamp.json"));
  for (json& v : scene["surfaces"][0]["vertices"]) {
    v[0] = v[0].get<double>() + dx;
    v[2] = v[2].get<double>() + dz;
  }
  return scene.dump();
}

// A manifest next to the scenes it names (copied into the test directory,
// so relative paths are tested): a scene, a uniform run, an animation of
// `frames` frames (the lamp moving by (1, 0, 0.5) from the first frame to
// the last), and `extra` further items.
std::string manifest(int frames, const std::string& extra = "") {
  return R"({"isolux_batch": 1,
 "defaults": {"solve": {"unoccluded": true}},
 "items": [
  {"name": "lamp", "scene": "scenes/square_lamp.json", "solve": {"tolerance": 0.02}},
  {"name": "sweep", "scene": "scenes/square_lamp.json", "animation": {"frames": )" +
         std::to_string(frames) + R"(, "tracks": [
     {"surfaces": ["lamp"], "keys": [{"frame": 0}, {"frame": )" +
         std::to_string(frames - 1) +
         R"(, "translate": [1, 0, 0.5]}]}]}},
  {"name": "grid", "scene": "scenes/square_lamp.json",
   "solve": {"method": "uniform-quadratic", "budget": 81}})" +
         extra + "\n]}";
}

// Modification times (ns) of every file below `dir`, by relative path.
std::map<std::string, long long> mtimes(const fs::path& dir) {
  std::map<std::string, long long> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    struct stat s {};
    ::stat(entry.path().c_str(), &s);
    out[fs::relative(entry.path(), dir).string()] =
        s.st_mtim.tv_sec * 1000000000LL + s.st_mtim.tv_nsec;
  }
  return out;
}

class BatchCli : public cli_testing::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    fs::create_directories(dir / "runs" / "scenes");
    fs::copy_file(kScenes + "square_lamp.json", dir / "runs/scenes/square_lamp.json");
    fs::copy_file(kScenes + "occluded_box.json", dir / "runs/scenes/occluded_box.json");
  }
  // Every file of a finished animation item equals the clean run's, apart
  // from the timings in the reports.
  void expectSameSweep(const std::string& a, const std::string& b, int frames) const {
    EXPECT_EQ(read(a + "/field.pvd"), read(b + "/field.pvd"));
    for (int f = 0; f < frames; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%03d", f);
      EXPECT_EQ(read(a + name + "/field.vtu"), read(b + name + "/field.vtu")) << name;
      EXPECT_EQ(read(a + name + "/scene.json"), read(b + name + "/scene.json")) << name;
    }
    const json ra = json::parse(read(a + "/report.json")),
               rb = json::parse(read(b + "/report.json"));
    EXPECT_EQ(ra["totals"]["evaluations"], rb["totals"]["evaluations"]);
    EXPECT_EQ(ra["totals"]["max_error_bound"], rb["totals"]["max_error_bound"]);
  }
};

TEST_F(BatchCli, SolvesEveryItemAsSolveWouldIntoItsOwnFolder) {
  write("runs/m.json", manifest(2));
  const Result r = run("batch runs/m.json --out out --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), ".batch.lock batch.json grid lamp sweep");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out/lamp"), "field.vtu isolux.vtp report.json");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out/sweep"),
            "field.pvd frame_000 frame_001 report.json");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out/sweep/frame_001"),
            "field.vtu isolux.vtp report.json scene.json");

  // The oracles: the same solves run by hand.
  const std::string scene = "runs/scenes/square_lamp.json";
  ASSERT_EQ(
      run("solve " + scene + " --out by_hand/lamp --tolerance 0.02 --unoccluded --quiet").status,
      0);
  ASSERT_EQ(run("solve " + scene +
                " --out by_hand/grid --method uniform-quadratic --budget 81 "
                "--unoccluded --quiet")
                .status,
            0);
  ASSERT_EQ(run("solve " + scene + " --out by_hand/frame0 --unoccluded --quiet").status, 0);
  write("moved.json", squareLampMovedBy(1, 0.5));
  ASSERT_EQ(run("solve moved.json --out by_hand/frame1 --unoccluded --quiet").status, 0);
  EXPECT_EQ(read("out/lamp/field.vtu"), read("by_hand/lamp/field.vtu"));
  EXPECT_EQ(read("out/grid/field.vtu"), read("by_hand/grid/field.vtu"));
  EXPECT_EQ(read("out/sweep/frame_000/field.vtu"), read("by_hand/frame0/field.vtu"));
  EXPECT_EQ(read("out/sweep/frame_001/field.vtu"), read("by_hand/frame1/field.vtu"));
  EXPECT_EQ(json::parse(read("out/sweep/frame_001/scene.json")), json::parse(read("moved.json")));
  EXPECT_NE(read("out/sweep/frame_000/field.vtu"), read("out/sweep/frame_001/field.vtu"));

  // The animation's report sums its frames; the .pvd lists them in order.
  const json f0 = json::parse(read("by_hand/frame0/report.json"));
  const json f1 = json::parse(read("by_hand/frame1/report.json"));
  const json sweep = json::parse(read("out/sweep/report.json"));
  EXPECT_EQ(sweep["frames"], 2);
  EXPECT_EQ(sweep["totals"]["evaluations"]["value"],
            f0["totals"]["evaluations"]["value"].get<long long>() +
                f1["totals"]["evaluations"]["value"].get<long long>());
  EXPECT_EQ(sweep["totals"]["max_error_bound"],
            std::max(f0["totals"]["max_error_bound"].get<double>(),
                     f1["totals"]["max_error_bound"].get<double>()));
  const std::string pvd = read("out/sweep/field.pvd");
  EXPECT_LT(pvd.find("timestep=\"0\" file=\"frame_000/field.vtu\""),
            pvd.find("timestep=\"1\" file=\"frame_001/field.vtu\""));

  // The table and batch.json give each item's figures from its report.
  const json lamp = json::parse(read("by_hand/lamp/report.json"));
  const json summary = json::parse(read("out/batch.json"));
  ASSERT_EQ(summary["items"].size(), 3u);
  EXPECT_EQ(summary["items"][0]["name"], "lamp");
  EXPECT_EQ(summary["items"][0]["status"], "solved");
  EXPECT_EQ(summary["items"][0]["evaluations"],
            lamp["totals"]["evaluations"]["value"].get<long long>() +
                lamp["totals"]["evaluations"]["derivative"].get<long long>());
  EXPECT_EQ(summary["items"][0]["max_error_bound"], lamp["totals"]["max_error_bound"]);
  EXPECT_TRUE(summary["items"][2]["max_error_bound"].is_null());  // uniform: no bound
  EXPECT_EQ(summary["counts"]["solved"], 3);
  EXPECT_NE(r.out.find("item "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("isolux batch: 3 solved, 0 skipped, 0 failed"), std::string::npos) << r.out;
}

// Regression: the manifest refused an item that `isolux solve` accepts,
// where the scene's settings choose the uniform method or give its budget.
TEST_F(BatchCli, AnItemTakesItsMethodOrBudgetFromTheScenesSettingsAsSolveDoes) {
  json scene = json::parse(read("runs/scenes/square_lamp.json"));
  scene["isolux"] = 2;
  scene["settings"] = {{"method", "uniform-linear"}, {"budget", 16}};
  write("runs/scenes/uniform.json", scene.dump());
  write("runs/m.json", R"({"isolux_batch": 1, "defaults": {"solve": {"unoccluded": true}},
 "items": [{"name": "budget", "scene": "scenes/uniform.json", "solve": {"budget": 25}},
           {"name": "method", "scene": "scenes/uniform.json",
            "solve": {"method": "uniform-quadratic"}}]})");
  const Result r = run("batch runs/m.json --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string solve = "solve runs/scenes/uniform.json --unoccluded --quiet --out by_hand/";
  ASSERT_EQ(run(solve + "budget --budget 25").status, 0);
  ASSERT_EQ(run(solve + "method --method uniform-quadratic").status, 0);
  EXPECT_EQ(read("out/budget/field.vtu"), read("by_hand/budget/field.vtu"));
  EXPECT_EQ(read("out/method/field.vtu"), read("by_hand/method/field.vtu"));
  EXPECT_EQ(json::parse(read("out/method/report.json"))["budget"], 16);
}

TEST_F(BatchCli, AFailingItemIsReportedAndTheOthersAreSolved) {
  // A disc lamp that a panel shadows: solve refuses it (exit 2), since exact
  // occlusion needs polygon emitters.
  write("runs/scenes/shadowed_disc.json", R"({"isolux": 1, "surfaces": [
    {"name": "lamp", "emission": 10, "disc": {"center": [0, 0, 2], "normal": [0, 0, -1], "radius": 0.3}},
    {"name": "floor", "vertices": [[-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]]},
    {"name": "panel", "vertices": [[-0.2, -0.2, 1], [0.2, -0.2, 1], [0.2, 0.2, 1], [-0.2, 0.2, 1]]}]})");
  write("runs/m.json", R"({"isolux_batch": 1, "items": [
    {"name": "box", "scene": "scenes/shadowed_disc.json"},
    {"name": "lamp", "scene": "scenes/square_lamp.json"}]})");
  const Result r = run("batch runs/m.json --out out --quiet");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), ".batch.lock batch.json lamp");
  const std::size_t row = r.out.find("\nbox ");
  ASSERT_NE(row, std::string::npos) << r.out;
  const std::string line = r.out.substr(row + 1, r.out.find('\n', row + 1) - row - 1);
  EXPECT_NE(line.find("failed"), std::string::npos) << line;
  EXPECT_NE(line.find("exit status 2: isolux: "), std::string::npos) << line;
  EXPECT_NE(line.find("disc emitter"), std::string::npos) << line;
  const json summary = json::parse(read("out/batch.json"));
  EXPECT_EQ(summary["items"][0]["status"], "failed");
  EXPECT_EQ(summary["items"][1]["status"], "solved");
}

TEST_F(BatchCli, AFinishedItemWhoseFolderWasTamperedWithFailsAndIsLeftAlone) {
  write("runs/m.json", R"({"isolux_batch": 1, "items": [
    {"name": "a", "scene": "scenes/square_lamp.json"}, {"name": "b", "scene": "scenes/square_lamp.json"},
    {"name": "c", "scene": "scenes/square_lamp.json"}]})");
  ASSERT_EQ(run("batch runs/m.json --out out --quiet").status, 0);
  write("out/a/report.json", "{}");       // not a report any more
  fs::remove(dir / "out/b/report.json");  // no report: not a folder batch made
  const auto before = mtimes(dir / "out");
  const Result r = run("batch runs/m.json --out out --quiet");
  EXPECT_EQ(r.status, 1) << r.out;
  const json items = json::parse(read("out/batch.json"))["items"];
  EXPECT_EQ(items[0]["status"], "failed");
  EXPECT_NE(items[0]["error"].get<std::string>().find("is not an isolux report"),
            std::string::npos);
  EXPECT_EQ(items[1]["status"], "failed");
  EXPECT_NE(items[1]["error"].get<std::string>().find("holds no report.json"), std::string::npos);
  EXPECT_EQ(items[2]["status"], "skipped");
  auto after = mtimes(dir / "out");
  after.erase("batch.json");
  auto expected = before;
  expected.erase("batch.json");
  EXPECT_EQ(after, expected);  // nothing touched but the summary
}

TEST_F(BatchCli, AChildThatCrashesFailsItsItemOnly) {
  // The animation first, so that the scene item runs after the crash.
  write("runs/m.json", R"({"isolux_batch": 1, "items": [
    {"name": "sweep", "scene": "scenes/square_lamp.json", "animation": {"frames": 200, "tracks": [
      {"surfaces": ["lamp"], "keys": [{"frame": 0}, {"frame": 199, "translate": [1, 0, 0]}]}]}},
    {"name": "lamp", "scene": "scenes/square_lamp.json"}]})");
  BackgroundIsolux batch(dir, {"batch", "runs/m.json", "--out", "out", "--quiet"});
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] { return exists("out/.sweep.partial/frame_002"); }));
  // A segmentation fault in one of its solves (whichever is running).
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
    for (const pid_t pid : cli_testing::processesIn(dir / "out/.sweep.partial"))
      ::kill(pid, SIGSEGV);
    return exists("out/lamp") || !exists("out/.sweep.partial");
  }));
  const int status = batch.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string out = batch.out();
  const std::size_t row = out.find("\nsweep ");
  ASSERT_NE(row, std::string::npos) << out;
  const std::string line = out.substr(row + 1, out.find('\n', row + 1) - row - 1);
  EXPECT_NE(line.find("failed"), std::string::npos) << line;
  EXPECT_NE(line.find(": solve killed by signal 11"), std::string::npos) << line;
  EXPECT_LT(line.find("frame_"), line.find(": solve killed")) << line;  // names the frame
  batch.removeCaptures();
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), ".batch.lock batch.json lamp");
  EXPECT_EQ(json::parse(read("out/batch.json"))["items"][1]["status"], "solved");
}

TEST_F(BatchCli, ManifestErrorsExitTwoBeforeAnyWork) {
  write("runs/bad.json",
        "{\"isolux_batch\": 1,\n \"items\": [{\"scene\": \"scenes/square_lamp.json\",\n"
        "   \"solve\": {\"tolerance\": 7}}]}");
  Result r = run("batch runs/bad.json --out out");
  EXPECT_EQ(r.status, 2);
  cli_testing::expectOneLineError(r, "runs/bad.json: line 3, column 27: items[0].solve.tolerance");
  write("runs/ghost.json", R"({"isolux_batch": 1, "items": [{"scene": "scenes/square_lamp.json",
    "animation": {"frames": 2, "tracks": [{"surfaces": ["ghost"], "keys": [{"frame": 0}]}]}}]})");
  r = run("batch runs/ghost.json --out out");
  EXPECT_EQ(r.status, 2);
  cli_testing::expectOneLineError(r, "runs/ghost.json: line 2, column 56: the scene");
  EXPECT_NE(r.err.find("no polygon or disc surface named 'ghost'"), std::string::npos) << r.err;
  r = run("batch runs/m.json --out out --jobs 0");
  EXPECT_EQ(r.status, 2);
  cli_testing::expectOneLineError(r, "batch: --jobs: must be in [1, 64]");
  EXPECT_FALSE(exists("out"));
}

TEST_F(BatchCli, AKilledBatchResumesSkippingFinishedItemsAndFramesAndRedoingTheRest) {
  constexpr int kFrames = 40;
  write("runs/m.json", manifest(kFrames));
  {
    BackgroundIsolux batch(dir, {"batch", "runs/m.json", "--out", "out", "--quiet"});
    ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
      return exists("out/lamp/report.json") && exists("out/.sweep.partial/frame_003/report.json");
    }));
    batch.signal(SIGKILL);
    batch.wait();
    batch.removeCaptures();
  }
  // Its children were sent SIGTERM when it died; let them stop.
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] { return !cli_testing::processesUse(dir / "out"); }));
  ASSERT_TRUE(exists("out/.sweep.partial"));
  ASSERT_FALSE(exists("out/sweep"));
  ASSERT_FALSE(exists("out/grid"));
  const auto before = mtimes(dir / "out/lamp");
  const auto frame3 = mtimes(dir / "out/.sweep.partial/frame_003");
  ASSERT_FALSE(frame3.empty());

  const Result r = run("batch runs/m.json --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(mtimes(dir / "out/lamp"), before);             // skipped: not one file rewritten
  EXPECT_EQ(mtimes(dir / "out/sweep/frame_003"), frame3);  // a finished frame: kept
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), ".batch.lock batch.json grid lamp sweep");
  const json summary = json::parse(read("out/batch.json"));
  EXPECT_EQ(summary["items"][0]["status"], "skipped");
  EXPECT_EQ(summary["items"][1]["status"], "solved");
  EXPECT_EQ(summary["items"][2]["status"], "solved");

  ASSERT_EQ(run("batch runs/m.json --out clean --quiet").status, 0);
  expectSameSweep("out/sweep", "clean/sweep", kFrames);
  EXPECT_EQ(read("out/lamp/field.vtu"), read("clean/lamp/field.vtu"));
  EXPECT_EQ(read("out/grid/field.vtu"), read("clean/grid/field.vtu"));
}

TEST_F(BatchCli, CtrlCStopsTheChildrenAndKeepsFinishedItemsAndFrames) {
  write("runs/m.json", manifest(40));
  BackgroundIsolux batch(dir, {"batch", "runs/m.json", "--out", "out", "--jobs", "2"});
  // Two jobs finish frames out of order: wait for each of the first four.
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
    for (const char* frame : {"frame_000", "frame_001", "frame_002", "frame_003"})
      if (!exists(std::string("out/.sweep.partial/") + frame + "/report.json")) return false;
    return exists("out/lamp/report.json");
  }));
  batch.signal(SIGINT);
  const int status = batch.wait();
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = batch.err(), out = batch.out();
  EXPECT_EQ(err.substr(err.rfind('\n', err.size() - 2) + 1), "isolux: interrupted\n") << err;
  EXPECT_NE(err.find("isolux batch: 0/"), std::string::npos) << err;  // progress without --quiet
  EXPECT_NE(out.find("interrupted"), std::string::npos) << out;  // the summary of what finished
  batch.removeCaptures();
  EXPECT_FALSE(cli_testing::processesUse(dir / "out"));  // every child was waited for
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"),
            ".batch.lock .sweep.partial batch.json lamp");
  const json summary = json::parse(read("out/batch.json"));
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_EQ(summary["items"][0]["status"], "solved");
  EXPECT_EQ(summary["items"][1]["status"], "interrupted");
  // The animation's finished frames stay (frame_000 to frame_003 at least),
  // the frames under way do not.
  std::map<std::string, long long> kept;
  for (const auto& entry : fs::directory_iterator(dir / "out/.sweep.partial")) {
    const std::string name = entry.path().filename().string();
    if (name == ".solve_options") continue;
    EXPECT_EQ(name.rfind("frame_", 0), 0u) << name;
    for (const auto& [file, time] : mtimes(entry.path()))
      kept[name + "/" + file] = time;
  }
  for (const char* frame : {"frame_000", "frame_001", "frame_002", "frame_003"})
    EXPECT_TRUE(kept.contains(std::string(frame) + "/field.vtu")) << frame;
  fs::copy(dir / "out", dir / "changed", fs::copy_options::recursive);

  // Resumed, only the other frames are solved: the kept ones are untouched
  // and the animation is the clean run's.
  Result r = run("batch runs/m.json --out out --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  for (const auto& [file, time] : kept)
    EXPECT_EQ(mtimes(dir / "out/sweep")[file], time) << file;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out/sweep").substr(0, 29),
            "field.pvd frame_000 frame_001");  // the partial's own files gone
  ASSERT_EQ(run("batch runs/m.json --out clean --jobs 2 --quiet").status, 0);
  expectSameSweep("out/sweep", "clean/sweep", 40);

  // Frames solved with other options are not resumed.
  std::string other = manifest(40);
  other.replace(other.find("\"animation\""), 0, "\"solve\": {\"tolerance\": 0.2}, ");
  write("runs/other.json", other);
  r = run("batch runs/other.json --out changed --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(read("changed/sweep/frame_000/field.vtu"), read("out/sweep/frame_000/field.vtu"));
}

}  // namespace
}  // namespace isolux
