// `isolux batch` beyond one process (docs/cluster.md), run as a user would:
// three shards at once plus a closing run, and `mpirun -n 3 ... --mpi`, each
// leave the same tree as one serial batch (the oracle: every field.vtu byte
// for byte, the frames' scenes, the statuses), and so does the rerun after
// one rank was killed with SIGKILL; SIGTERM to mpirun stops every rank
// cleanly; the guards against running N copies by mistake; the directory lock's protocol (who may
// run beside whom) against locks this test holds itself; and a file system without locks, met by
// the real executable through a preloaded flock().
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/background_process.h"
#include "tests/app/cli_fixture.h"

namespace isolux {
namespace {

using cli_testing::BackgroundIsolux;
using cli_testing::Result;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string kScenes = ISOLUX_SOURCE_DIR "/data/scenes/";

// Seven small items, an animation among them, so that each of three shards
// (by index modulo 3: items 0 3 6, 1 4, 2 5) and each of three ranks gets
// work.
constexpr const char* kManifest = R"({"isolux_batch": 1,
 "defaults": {"solve": {"unoccluded": true}},
 "items": [
  {"name": "fine", "scene": "scenes/square_lamp.json", "solve": {"tolerance": 0.02}},
  {"name": "grid", "scene": "scenes/square_lamp.json",
   "solve": {"method": "uniform-quadratic", "budget": 81}},
  {"name": "sweep", "scene": "scenes/square_lamp.json", "animation": {"frames": 3, "tracks": [
     {"surfaces": ["lamp"], "keys": [{"frame": 0}, {"frame": 2, "translate": [1, 0, 0.5]}]}]}},
  {"name": "coarse", "scene": "scenes/square_lamp.json", "solve": {"tolerance": 0.1}},
  {"name": "box", "scene": "scenes/occluded_box.json", "solve": {"unoccluded": false}},
  {"name": "linear", "scene": "scenes/square_lamp.json",
   "solve": {"method": "uniform-linear", "budget": 64}},
  {"name": "default", "scene": "scenes/square_lamp.json"}
 ]})";

const std::vector<std::string> kItems = {"fine", "grid",   "sweep",  "coarse",
                                         "box",  "linear", "default"};

// The environment Open MPI needs to run as root (CI runs as root), and no
// single-copy transfers between ranks (containers often forbid the ptrace
// they need; batch's messages are small anyway).
const std::string kMpirun =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
    "OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun --oversubscribe --bind-to none ";

bool mpirunAvailable() {
  return std::system("command -v mpirun >/dev/null 2>&1") == 0;
}

class ClusterCli : public cli_testing::CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    fs::create_directories(dir / "runs" / "scenes");
    fs::copy_file(kScenes + "square_lamp.json", dir / "runs/scenes/square_lamp.json");
    fs::copy_file(kScenes + "occluded_box.json", dir / "runs/scenes/occluded_box.json");
    write("runs/m.json", kManifest);
  }

  // Starts `mpirun -n RANKS isolux batch MANIFEST --out out --mpi --quiet`
  // in dir, its output in dir/mpirun.out, and returns mpirun's pid (the
  // shell execs it) for the test to signal and reap.
  pid_t startMpiBatch(int ranks, const std::string& manifest) const {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string line = "cd '" + dir.string() + "' && exec env " + kMpirun + "-n " +
                               std::to_string(ranks) + " '" + ISOLUX_EXECUTABLE + "' batch '" +
                               manifest + "' --out out --mpi --quiet >mpirun.out 2>&1";
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return pid;
  }

  // Runs a shell command line in dir, `isolux` standing for the executable.
  Result shell(const std::string& line) const {
    std::string command = line;
    for (std::size_t at = command.find("isolux "); at != std::string::npos;
         at = command.find("isolux ", at + 1)) {
      const std::string exe = std::string("'") + ISOLUX_EXECUTABLE + "' ";
      command.replace(at, 7, exe);
      at += exe.size() - 1;
    }
    const std::string full = "cd '" + dir.string() + "' && { " + command + "; } >'" +
                             (dir / ".stdout").string() + "' 2>'" + (dir / ".stderr").string() +
                             "'";
    const int wait = std::system(full.c_str());
    Result r;
    r.status = WIFEXITED(wait) ? WEXITSTATUS(wait) : -1;
    r.out = read(".stdout");
    r.err = read(".stderr");
    fs::remove(dir / ".stdout");
    fs::remove(dir / ".stderr");
    return r;
  }

  // The tree `out` equals the serial batch's in `serial`: the same files,
  // every field and frame scene byte for byte, every item solved or
  // skipped.
  void expectSameTree(const std::string& out, const std::string& serial) const {
    EXPECT_EQ(isolux::testing::listDirectory(dir / out),
              isolux::testing::listDirectory(dir / serial));
    for (const std::string& item : kItems) {
      EXPECT_EQ(isolux::testing::listDirectory(dir / out / item),
                isolux::testing::listDirectory(dir / serial / item))
          << item;
      if (item == "sweep") {
        EXPECT_EQ(read(out + "/sweep/field.pvd"), read(serial + "/sweep/field.pvd"));
        for (const char* frame : {"frame_000", "frame_001", "frame_002"}) {
          const std::string a = out + "/sweep/" + frame, b = serial + "/sweep/" + frame;
          EXPECT_EQ(read(a + "/field.vtu"), read(b + "/field.vtu")) << frame;
          EXPECT_EQ(read(a + "/scene.json"), read(b + "/scene.json")) << frame;
        }
      } else {
        ASSERT_TRUE(exists(out + "/" + item + "/field.vtu")) << item;
        EXPECT_EQ(read(out + "/" + item + "/field.vtu"), read(serial + "/" + item + "/field.vtu"))
            << item;
      }
    }
    const json a = json::parse(read(out + "/batch.json")),
               b = json::parse(read(serial + "/batch.json"));
    ASSERT_EQ(a["items"].size(), kItems.size());
    for (std::size_t i = 0; i < kItems.size(); ++i) {
      EXPECT_EQ(a["items"][i]["name"], kItems[i]);
      EXPECT_EQ(a["items"][i]["evaluations"], b["items"][i]["evaluations"]) << kItems[i];
      EXPECT_EQ(a["items"][i]["max_error_bound"], b["items"][i]["max_error_bound"]) << kItems[i];
    }
  }

  // Holds a flock on DIR/name while it lives (the other side of the lock
  // protocol: a batch or shard running).
  struct HeldLock {
    HeldLock(const fs::path& path, int operation) {
      fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      EXPECT_GE(fd, 0) << path;
      EXPECT_EQ(::flock(fd, operation | LOCK_NB), 0) << path;
    }
    ~HeldLock() { ::close(fd); }
    int fd = -1;
  };
};

// The items a shard's table lists, in order.
std::vector<std::string> tableItems(const std::string& out) {
  std::vector<std::string> items;
  std::istringstream in(out);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    if (line.rfind("isolux batch:", 0) == 0) break;
    items.push_back(line.substr(0, line.find(' ')));
  }
  return items;
}

TEST_F(ClusterCli, ThreeShardsAtOnceThenAClosingRunEqualASerialBatch) {
  ASSERT_EQ(run("batch runs/m.json --out serial --jobs 2 --quiet").status, 0);
  // Three shards at once, as three jobs of an array would run.
  std::string line;
  for (int i = 0; i < 3; ++i) {
    line += "(isolux batch runs/m.json --out sharded --shard " + std::to_string(i) +
            "/3 --quiet >s" + std::to_string(i) + ".out 2>&1; echo $? >s" + std::to_string(i) +
            ".status) & ";
  }
  ASSERT_EQ(shell(line + "wait").status, 0);
  for (const std::string shard : {"0", "1", "2"}) {
    const std::string output = read("s" + shard + ".out");
    EXPECT_EQ(read("s" + shard + ".status"), "0\n") << output;
    EXPECT_NE(output.find("shard " + shard + "/3: "), std::string::npos) << output;
  }
  // Every item was solved by its shard alone: nothing is left to solve.
  EXPECT_FALSE(exists("sharded/batch.json"));  // a shard describes only its own items
  const Result closing = run("batch runs/m.json --out sharded --quiet");
  ASSERT_EQ(closing.status, 0) << closing.out << closing.err;
  EXPECT_NE(closing.out.find("isolux batch: 0 solved, 7 skipped, 0 failed"), std::string::npos)
      << closing.out;
  expectSameTree("sharded", "serial");  // the shards' lock files are gone too
}

TEST_F(ClusterCli, AShardSolvesItsItemsByIndexModuloTheCountAndReportsOnlyThem) {
  Result r = run("batch runs/m.json --out out --shard 1/3 --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(tableItems(r.out), (std::vector<std::string>{"grid", "box"})) << r.out;
  EXPECT_NE(r.out.find("isolux batch: shard 1/3: 2 solved, 0 skipped, 0 failed\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"),
            ".batch.lock .batch.shard-1-of-3.lock .batch.shards box grid");
  // Run again: its items are skipped, the others still not its business.
  r = run("batch runs/m.json --out out --shard 1/3 --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("shard 1/3: 0 solved, 2 skipped"), std::string::npos) << r.out;
  // The closing run solves the rest, and forgets the shards.
  r = run("batch runs/m.json --out out --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("isolux batch: 5 solved, 2 skipped, 0 failed"), std::string::npos) << r.out;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"),
            ".batch.lock batch.json box coarse default fine grid linear sweep");
}

TEST_F(ClusterCli, BadShardsAndMixedOptionsExitTwoBeforeAnyWork) {
  for (const char* shard : {"3/3", "-1/2", "1", "a/b", "0/0", "1/2/3", "0/", "/2"}) {
    expectRefused(std::string("batch runs/m.json --out out --shard ") + shard,
                  "batch: --shard: expected I/N, shard I of N counted from 0 (0 <= I < N), got '" +
                      std::string(shard) + "'");
  }
  expectRefused("batch runs/m.json --out out --shard 0/2 --mpi",
                "batch: --mpi and --shard do not mix");
}

TEST_F(ClusterCli, TheLockLetsShardsOfOneSplitRunTogetherAndNothingElse) {
  fs::create_directories(dir / "out");
  {
    // A shard 0/2 running: shard 1/2 may run beside it; the same shard, a
    // whole batch and a shard of another split may not.
    const HeldLock batch(dir / "out/.batch.lock", LOCK_SH);
    const HeldLock shard(dir / "out/.batch.shard-0-of-2.lock", LOCK_EX);
    write("out/.batch.shards", "2\n");
    Result r = run("batch runs/m.json --out out --shard 0/2 --quiet");
    EXPECT_EQ(r.status, 2);
    cli_testing::expectOneLineError(
        r, "out: shard 0/2 of this batch is already running in this directory");
    r = run("batch runs/m.json --out out --quiet");
    EXPECT_EQ(r.status, 2);
    cli_testing::expectOneLineError(r, "out: 'isolux batch --shard' runs are writing into this");
    r = run("batch runs/m.json --out out --shard 1/3 --quiet");
    EXPECT_EQ(r.status, 2);
    cli_testing::expectOneLineError(r, "out: holds the work of --shard I/2 runs; give --shard I/2");
    EXPECT_EQ(isolux::testing::listDirectory(dir / "out"),
              ".batch.lock .batch.shard-0-of-2.lock .batch.shards");  // nothing touched
    r = run("batch runs/m.json --out out --shard 1/2 --quiet");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(tableItems(r.out), (std::vector<std::string>{"grid", "coarse", "linear"}));
  }
  {
    // A whole batch running: no shard, no second batch.
    const HeldLock batch(dir / "out/.batch.lock", LOCK_EX);
    Result r = run("batch runs/m.json --out out --shard 0/2 --quiet");
    EXPECT_EQ(r.status, 2);
    cli_testing::expectOneLineError(r,
                                    "out: another 'isolux batch' is writing into this directory");
    r = run("batch runs/m.json --out out --quiet");
    EXPECT_EQ(r.status, 2);
    cli_testing::expectOneLineError(r,
                                    "out: another 'isolux batch' is writing into this directory");
  }
}

TEST_F(ClusterCli, AFileSystemWithoutLocksIsAWarningNotAnotherBatch) {
  for (const char* error : {"ENOLCK", "ENOSYS", "EOPNOTSUPP"}) {
    const std::string out = std::string("out_") + error;
    const Result r = shell(std::string("LD_PRELOAD='") + ISOLUX_NO_FLOCK_PRELOAD +
                           "' ISOLUX_TEST_FLOCK_ERRNO=" + error +
                           " isolux batch runs/m.json --out " + out + " --shard 0/2 --quiet");
    EXPECT_EQ(r.status, 0) << error << r.out << r.err;
    cli_testing::expectOneLineError(
        r, "warning: " + out + ": the file system keeps no locks (flock: " +
               std::strerror(error == std::string("ENOLCK")   ? ENOLCK
                             : error == std::string("ENOSYS") ? ENOSYS
                                                              : EOPNOTSUPP));
    EXPECT_EQ(tableItems(r.out), (std::vector<std::string>{"fine", "sweep", "box", "default"}));
  }
  // The preload really takes flock away: without it, a held lock refuses.
  fs::create_directories(dir / "held");
  const HeldLock held(dir / "held/.batch.lock", LOCK_EX);
  const Result r = shell(std::string("LD_PRELOAD='") + ISOLUX_NO_FLOCK_PRELOAD +
                         "' isolux batch runs/m.json --out held --quiet");
  EXPECT_EQ(r.status, 0) << r.out << r.err;  // a lock it cannot see
  EXPECT_EQ(run("batch runs/m.json --out held --quiet").status, 2);
}

TEST_F(ClusterCli, MpirunWithThreeRanksEqualsASerialBatch) {
  // scripts/install-deps.sh installs Open MPI: without it the set-up is broken, not the test moot.
  ASSERT_TRUE(mpirunAvailable()) << "mpirun is not installed (scripts/install-deps.sh)";
  ASSERT_EQ(run("batch runs/m.json --out serial --quiet").status, 0);
  const Result r = shell(kMpirun + "-n 3 isolux batch runs/m.json --out mpi --mpi --verbose");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("isolux batch: 7 solved, 0 skipped, 0 failed"), std::string::npos) << r.out;
  expectSameTree("mpi", "serial");
  // Every rank ran solves (rank 0 names them per item); children that had
  // seen the launcher's variables would have refused to solve.
  std::set<std::string> ranks;
  for (std::size_t at = r.err.find(" on ranks "); at != std::string::npos;
       at = r.err.find(" on ranks ", at + 1)) {
    std::istringstream list(r.err.substr(at + 10, r.err.find(')', at) - at - 10));
    std::string rank;
    while (std::getline(list, rank, ','))
      ranks.insert(rank.substr(rank.find_first_not_of(' ')));
  }
  EXPECT_EQ(ranks, (std::set<std::string>{"0", "1", "2"})) << r.err;
  // A rerun under mpirun skips everything.
  const Result again = shell(kMpirun + "-n 2 isolux batch runs/m.json --out mpi --mpi --quiet");
  EXPECT_EQ(again.status, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("0 solved, 7 skipped"), std::string::npos) << again.out;
}

TEST_F(ClusterCli, MpiGuardsExitTwoWithOneLine) {
  expectRefused("batch runs/m.json --out out --mpi",
                "batch: --mpi: not started by an MPI launcher");
  // scripts/install-deps.sh installs Open MPI: without it the set-up is broken, not the test moot.
  ASSERT_TRUE(mpirunAvailable()) << "mpirun is not installed (scripts/install-deps.sh)";
  // Two copies each planning the whole manifest: refused, said once.
  Result r = shell(kMpirun + "-n 2 isolux batch runs/m.json --out out --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  const std::string line =
      "isolux: batch: started by an MPI launcher as 2 processes: add --mpi to share the solves "
      "among them (or give each its --shard I/N), or run one process\n";
  ASSERT_NE(r.err.find(line), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(line), r.err.rfind(line)) << r.err;  // once, from rank 0
  r = shell(kMpirun + "-n 2 isolux solve runs/scenes/square_lamp.json --out solved --quiet");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("isolux: solve: started by an MPI launcher as 2 processes"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(exists("out"));
  EXPECT_FALSE(exists("solved"));
  // One process under mpirun is an ordinary run.
  r = shell(kMpirun + "-n 1 isolux solve runs/scenes/square_lamp.json --out solved --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  // Shards are meant to run as copies: each rank its own shard.
  r = shell(kMpirun + "-n 2 sh -c \"isolux batch runs/m.json --out shards " +
            "--shard \\$OMPI_COMM_WORLD_RANK/2 --quiet\"");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("shard 0/2: 4 solved"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shard 1/2: 3 solved"), std::string::npos) << r.out;
}

TEST_F(ClusterCli, SigtermToMpirunStopsEveryRankCleanlyBeforeItsSigkill) {
  // scripts/install-deps.sh installs Open MPI: without it the set-up is broken, not the test moot.
  ASSERT_TRUE(mpirunAvailable()) << "mpirun is not installed (scripts/install-deps.sh)";
  write("runs/long.json", R"({"isolux_batch": 1, "items": [
    {"name": "sweep", "scene": "scenes/square_lamp.json", "animation": {"frames": 2000, "tracks": [
      {"surfaces": ["lamp"], "keys": [{"frame": 0}, {"frame": 1999, "translate": [1, 0, 0]}]}]}},
    {"name": "lamp", "scene": "scenes/square_lamp.json"}]})");
  const std::string manifest = (dir / "runs/long.json").string();
  const pid_t mpirun = startMpiBatch(2, manifest);
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] { return exists("out/.sweep.partial/frame_0010"); }))
      << read("mpirun.out");
  const auto start = std::chrono::steady_clock::now();
  ::kill(mpirun, SIGTERM);  // as a scheduler's kill or a Ctrl-C does
  int status = 0;
  ASSERT_TRUE(
      BackgroundIsolux::waitFor([&] { return ::waitpid(mpirun, &status, WNOHANG) == mpirun; }));
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
    return cli_testing::processesIn(dir / "out").empty() &&
           cli_testing::processesIn(manifest).empty();
  }));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // mpirun passes SIGTERM on after a second of its own and SIGKILLs the
  // ranks a second later: rank 0 must have stopped everything, removed the
  // interrupted item and written the summary before that.
  EXPECT_LT(seconds, 5.0) << read("mpirun.out");  // with room for a loaded CI machine
  EXPECT_NE(read("mpirun.out").find("isolux: interrupted"), std::string::npos)
      << read("mpirun.out");
  EXPECT_TRUE(json::parse(read("out/batch.json"))["interrupted"].get<bool>());
  // The finished frames stay for the rerun, those under way on either rank
  // do not.
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), ".batch.lock .sweep.partial batch.json");
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out/.sweep.partial").find(".frame_"),
            std::string::npos);
  // The rerun finishes what was left.
  write("runs/long.json", R"({"isolux_batch": 1, "items": [
    {"name": "lamp", "scene": "scenes/square_lamp.json"}]})");
  const Result r = shell(kMpirun + "-n 2 isolux batch runs/long.json --out out --mpi --quiet");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
}

TEST_F(ClusterCli, ARankKilledWithSigkillEndsTheJobAndTheRerunEqualsASerialBatch) {
  // scripts/install-deps.sh installs Open MPI: without it the set-up is broken, not the test moot.
  ASSERT_TRUE(mpirunAvailable()) << "mpirun is not installed (scripts/install-deps.sh)";
  write("runs/k.json",
        R"({"isolux_batch": 1, "defaults": {"solve": {"unoccluded": true}}, "items": [
    {"name": "fine", "scene": "scenes/square_lamp.json", "solve": {"tolerance": 0.02}},
    {"name": "sweep", "scene": "scenes/square_lamp.json", "animation": {"frames": 30, "tracks": [
      {"surfaces": ["lamp"], "keys": [{"frame": 0}, {"frame": 29, "translate": [1, 0, 0.5]}]}]}},
    {"name": "grid", "scene": "scenes/square_lamp.json",
     "solve": {"method": "uniform-quadratic", "budget": 81}}]})");
  ASSERT_EQ(run("batch runs/k.json --out serial --quiet").status, 0);
  const std::string manifest = (dir / "runs/k.json").string();
  const pid_t mpirun = startMpiBatch(3, manifest);
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] { return exists("out/.sweep.partial/frame_005"); }))
      << read("mpirun.out");
  // Rank 1, found by the rank its launcher gave it.
  pid_t rank1 = -1;
  for (const pid_t pid : cli_testing::processesIn(manifest)) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
    std::ostringstream environment;
    environment << in.rdbuf();
    if (environment.str().find(std::string("OMPI_COMM_WORLD_RANK=1\0", 23)) != std::string::npos)
      rank1 = pid;
  }
  ASSERT_GT(rank1, 0);
  ::kill(rank1, SIGKILL);
  int status = 0;
  ASSERT_TRUE(
      BackgroundIsolux::waitFor([&] { return ::waitpid(mpirun, &status, WNOHANG) == mpirun; }));
  ASSERT_TRUE(BackgroundIsolux::waitFor([&] {
    return cli_testing::processesIn(dir / "out").empty() &&
           cli_testing::processesIn(manifest).empty();
  }));
  EXPECT_NE(status, 0);  // mpirun says the job failed
  EXPECT_FALSE(exists("out/sweep"));

  // The rerun finishes what was left: the tree is the serial batch's.
  const Result r = shell(kMpirun + "-n 3 isolux batch runs/k.json --out out --mpi --quiet");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out"), ".batch.lock batch.json fine grid sweep");
  EXPECT_EQ(read("out/fine/field.vtu"), read("serial/fine/field.vtu"));
  EXPECT_EQ(read("out/grid/field.vtu"), read("serial/grid/field.vtu"));
  EXPECT_EQ(isolux::testing::listDirectory(dir / "out/sweep"),
            isolux::testing::listDirectory(dir / "serial/sweep"));
  EXPECT_EQ(read("out/sweep/field.pvd"), read("serial/sweep/field.pvd"));
  for (int f = 0; f < 30; ++f) {
    char frame[32];
    std::snprintf(frame, sizeof frame, "/sweep/frame_%03d/", f);
    EXPECT_EQ(read(std::string("out") + frame + "field.vtu"),
              read(std::string("serial") + frame + "field.vtu"))
        << frame;
  }
}

}  // namespace
}  // namespace isolux
