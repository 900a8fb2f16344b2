// `isolux batch MANIFEST.json --out DIR [--jobs N]`: every scene and
// animation of a manifest (io/manifest.h, docs/batch.md), each solved into
// DIR/<item>/ by `isolux solve` child processes (app/child_process.h), up to
// N at once. An item is built in the hidden sibling DIR/.<item>.partial and
// renamed into place only when complete, so DIR/<item>/report.json means
// "done" (skipped on the next run) and a left-over .partial folder means
// "interrupted" (a scene redone from scratch; an animation's finished
// frames kept, the others redone). Frames are built the same way, each in
// DIR/.<item>.partial/.frame_NNN.partial, renamed to frame_NNN once solved.
//
// With --shard I/N the run plans only its share of the items; with --mpi
// (under mpirun) rank 0 plans as here and the other ranks run solves for it
// (app/mpi_batch.h); docs/cluster.md.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <list>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app/arguments.h"
#include "app/batch_lock.h"
#include "app/batch_summary.h"
#include "app/child_process.h"
#include "app/commands/commands.h"
#include "app/launcher_environment.h"
#include "app/mpi_batch.h"
#include "app/output.h"
#include "app/progress.h"
#include "app/remote_solves.h"
#include "core/cancellation.h"
#include "core/error.h"
#include "io/animation.h"
#include "io/atomic_file.h"
#include "io/manifest.h"
#include "io/option_values.h"
#include "io/read_file.h"

namespace isolux {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

constexpr const char* kHelp =
    R"(Usage: isolux batch MANIFEST.json --out DIR [--jobs N] [--shard I/N | --mpi]
                    [--quiet | --verbose]

Solves every item of the manifest (scenes, and animations: a scene whose
named surfaces move along keyframes, one solve per frame; see docs/batch.md)
into DIR/<item name>/, each solve an 'isolux solve' child process, so that
one failing item does not stop the others.

  MANIFEST.json     the manifest; paths in it are relative to its directory
  --out DIR         the output directory, created if needed
  --jobs N          solves at once, 1 to 64; default 1 (each solve already
                    uses every core); with --mpi, on each rank
  --shard I/N       only the items whose index in the manifest (from 0) is
                    I modulo N, 0 <= I < N: N such runs, at once or not, fill
                    one DIR; a last run without --shard then writes the
                    summary and solves nothing finished (docs/cluster.md)
  --mpi             under mpirun: rank 0 plans and writes the summary, every
                    rank runs solves (docs/cluster.md)
  --quiet           no progress on stderr
  --verbose         also the time of each phase and a line per item
  -h, --help        show this help

Resumable: an item whose folder DIR/<item>/ holds its report.json is
skipped; an interrupted one is redone from scratch. At the end a table on
stdout (item, status, time, evaluations, max bound) and DIR/batch.json.

Exit status: 0 when every item is solved or skipped, 1 when some item
failed (the table says which and why), 2 for a bad manifest or usage
(nothing solved), 130 if interrupted (Ctrl-C, SIGTERM: the solves under way
are stopped, their folders removed, the finished ones kept).
)";

constexpr OptionSpec kOptions[] = {{"out", true},  {"jobs", true},   {"shard", true},
                                   {"mpi", false}, {"quiet", false}, {"verbose", false}};

// How often the children are polled. A solve of a small scene takes tens
// of milliseconds, so a coarser poll would leave cores idle between
// solves; a wake-up costs microseconds.
constexpr auto kPollInterval = std::chrono::milliseconds(2);

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("batch: " + problem);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "frame_007": zero-padded so that folders sort in frame order.
std::string frameName(int frame, int frames) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(frames - 1).size());
  std::string digits = std::to_string(frame);
  if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
  return "frame_" + digits;
}

// The first non-empty line of a child's stderr, or "".
std::string firstLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty()) return line.substr(0, 400);
  }
  return "";
}

// True if `inner` is `outer` or lies below it (paths made absolute and
// normal, without resolving links: both name places batch creates).
bool isWithin(const fs::path& inner, const fs::path& outer) {
  const fs::path a = fs::weakly_canonical(inner), b = fs::weakly_canonical(outer);
  auto i = a.begin();
  for (auto o = b.begin(); o != b.end(); ++o, ++i) {
    if (i == a.end() || *i != *o) return false;
  }
  return true;
}

// One manifest item in this run.
struct ItemRun {
  const BatchItem* item = nullptr;
  ItemOutcome outcome;
  fs::path folder, partial;  // DIR/<name>, DIR/.<name>.partial
  std::string sceneText;     // animations: the scene, moved per frame
  int tasks = 0, done = 0, running = 0;
  bool started = false, failed = false, finished = false;
  bool outside = false;  // another shard's: not touched
  std::set<int> ranks;   // --mpi: where its solves ran
};

struct Task {
  std::size_t item = 0;
  int frame = -1;  // -1: a scene item's one solve
};

struct Running {
  Task task;
  std::optional<ChildProcess> child;  // a solve here, else on another rank
  long long ticket = 0;               // names a solve on another rank
  fs::path stderrFile;
  std::chrono::steady_clock::time_point start;
};

class Batch {
 public:
  // `shard`: only its items; `remote`: solves also run there, beyond the
  // `jobs` run here.
  Batch(const Manifest& manifest, fs::path out, int jobs, Verbosity verbosity,
        std::optional<Shard> shard, RemoteSolves* remote)
      : manifest_(manifest),
        out_(std::move(out)),
        jobs_(jobs),
        verbosity_(verbosity),
        shard_(shard),
        remote_(remote) {}

  // Reads the animations' scenes and checks every frame can be made, and
  // that no input lies where batch writes; throws InputError before any
  // work.
  void check() {
    std::vector<std::string> inputs = {manifest_.path};
    for (const BatchItem& item : manifest_.items)
      inputs.push_back(item.scene);
    checkNotAnInput((out_ / "batch.json").string(), inputs);
    for (const BatchItem& item : manifest_.items) {
      ItemRun run;
      run.item = &item;
      run.outcome.name = item.name;
      run.outcome.animation = item.animation.has_value();
      run.folder = out_ / item.name;
      run.partial = out_ / ("." + item.name + ".partial");
      for (const std::string& input : inputs) {
        if (isWithin(input, run.folder) || isWithin(input, run.partial)) {
          throw InputError(manifest_.path, item.place,
                           "'" + input + "' lies inside the folder batch writes item '" +
                               item.name + "' to; move it out of --out");
        }
      }
      if (item.animation) {
        run.sceneText = readTextFile(item.scene);
        frameScene(run.sceneText, item.scene, *item.animation, manifest_.path, 0);
      }
      items_.push_back(std::move(run));
    }
  }

  // Solves what is not done yet and returns the outcomes (of this shard's
  // items only, with --shard). If interrupted,
  // stops and cleans up first (cancel()); the caller then reports and
  // throws Cancelled.
  std::vector<ItemOutcome> run() {
    const auto start = std::chrono::steady_clock::now();
    plan();
    const std::size_t total = queue_.size();
    std::size_t settled = 0;  // solves ended, and those dropped with their failed item
    {
      Progress progress("isolux batch", "solves", std::max<std::size_t>(total, 1), verbosity_);
      progress_ = &progress;
      while (!queue_.empty() || !running_.empty()) {
        if (cancellationRequested()) break;
        launch();
        for (auto it = running_.begin(); it != running_.end();) {
          const std::optional<ExitStatus> status = it->child ? it->child->poll() : std::nullopt;
          if (status) {
            --localRunning_;
            finishTask(*it, *status);
            ++settled;
            it = running_.erase(it);
          } else {
            ++it;
          }
        }
        if (remote_) {
          for (const auto& [ticket, status] : remote_->poll()) {
            const auto it = std::find_if(running_.begin(), running_.end(), [&](const Running& r) {
              return !r.child && r.ticket == ticket;
            });
            if (it == running_.end()) continue;
            finishTask(*it, status);
            ++settled;
            running_.erase(it);
          }
        }
        progress.update(settled + dropped_);
        if (!running_.empty()) std::this_thread::sleep_for(kPollInterval);
      }
      if (total == 0) progress.update(1);  // nothing to do: say so
      progress_ = nullptr;
    }
    if (cancellationRequested()) cancel();
    printPhase(verbosity_, "isolux batch", "solve", secondsSince(start));
    std::vector<ItemOutcome> out;
    for (const ItemRun& run : items_)
      if (!run.outside) out.push_back(run.outcome);
    return out;
  }

 private:
  // Skips the complete items, removes what interrupted runs left, and
  // queues the solves of the rest.
  void plan() {
    for (std::size_t i = 0; i < items_.size(); ++i) {
      ItemRun& run = items_[i];
      // By index alone, so that every shard of a split, whenever it runs,
      // agrees on who owns what.
      if (shard_ &&
          static_cast<int>(i % static_cast<std::size_t>(shard_->count)) != shard_->index) {
        run.outside = true;
        continue;
      }
      std::error_code ec;
      if (fs::exists(run.folder, ec)) {
        run.finished = true;
        if (fs::is_regular_file(run.folder / "report.json", ec)) {
          run.outcome.status = ItemOutcome::kSkipped;
          run.outcome.folder = run.folder.string();
          try {
            readItemReport((run.folder / "report.json").string(), run.outcome);
          } catch (const InputError& e) {
            // Someone edited it: the item's results cannot be vouched for.
            run.outcome.status = ItemOutcome::kFailed;
            run.outcome.error = std::string(e.what()) + "; remove " + run.folder.string() +
                                " to solve this item again";
          }
        } else {
          run.outcome.status = ItemOutcome::kFailed;
          run.outcome.error = run.folder.string() +
                              " exists but holds no report.json (not made by isolux batch?); "
                              "remove it to solve this item";
        }
        continue;
      }
      const int frames = run.item->animation ? run.item->animation->frames : 1;
      std::vector<bool> kept(static_cast<std::size_t>(frames), false);
      try {
        if (run.item->animation) {
          kept = keptFrames(run);
        } else {
          fs::remove_all(run.partial);
        }
      } catch (const std::exception& e) {
        fail(run, "cannot clean up after the interrupted run in " + run.partial.string() + ": " +
                      e.what());
        continue;
      }
      run.tasks = frames;
      for (int f = 0; f < frames; ++f) {
        if (kept[static_cast<std::size_t>(f)]) {
          ++run.done;
        } else {
          queue_.push_back({i, run.item->animation ? f : -1});
        }
      }
      if (run.done > 0) run.started = true;
      if (run.done == run.tasks) complete(run);  // interrupted while being completed
    }
  }

  // The solve options an animation's frames were solved with, kept in its
  // partial folder: frames solved with other options are not resumed.
  std::string solveRecord(const ItemRun& run) const {
    std::string text;
    for (const std::string& option : solveArguments(run.item->solve))
      text += option + "\n";
    return text;
  }

  // An interrupted animation's finished frames, which are kept: the folders
  // frame_NNN of its partial folder that hold a report.json and the very
  // scene.json this manifest makes for that frame, if they were solved with
  // the same options. Everything else there (frames under way, the item's
  // own files) is removed.
  std::vector<bool> keptFrames(const ItemRun& run) const {
    const int frames = run.item->animation->frames;
    std::vector<bool> kept(static_cast<std::size_t>(frames), false);
    std::error_code ec;
    const fs::path record = run.partial / ".solve_options";
    if (!fs::is_directory(run.partial, ec) || !fs::is_regular_file(record, ec) ||
        readTextFile(record.string()) != solveRecord(run)) {
      fs::remove_all(run.partial);
      return kept;
    }
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(run.partial)) {
      if (entry.path() == record) continue;
      const std::string name = entry.path().filename().string();
      int frame = -1;
      if (name.starts_with("frame_") && name.size() > 6 && name.size() < 16 &&
          name.find_first_not_of("0123456789", 6) == std::string::npos) {
        frame = std::stoi(name.substr(6));
      }
      const bool keep = frame >= 0 && frame < frames && frameName(frame, frames) == name &&
                        fs::is_regular_file(entry.path() / "report.json", ec) &&
                        fs::is_regular_file(entry.path() / "scene.json", ec) &&
                        readTextFile((entry.path() / "scene.json").string()) ==
                            frameScene(run.sceneText, run.item->scene, *run.item->animation,
                                       manifest_.path, frame);
      if (keep) {
        kept[static_cast<std::size_t>(frame)] = true;
      } else {
        stale.push_back(entry.path());
      }
    }
    for (const fs::path& path : stale)
      fs::remove_all(path);
    return kept;
  }

  // Starts queued solves up to --jobs (here, and on each other rank); those
  // of failed items are dropped.
  void launch() {
    while (!queue_.empty() && (localRunning_ < jobs_ || (remote_ && remote_->freeSlots() > 0))) {
      const Task task = queue_.front();
      queue_.pop_front();
      ItemRun& run = items_[task.item];
      if (run.failed) {
        ++dropped_;
        continue;
      }
      try {
        start(task, run);
      } catch (const std::exception& e) {
        fail(run, e.what());
        cleanUpIfIdle(run);
      }
    }
  }

  void start(const Task& task, ItemRun& run) {
    if (!run.started) {
      fs::create_directories(run.partial);
      if (run.item->animation)
        writeFileAtomically((run.partial / ".solve_options").string(), solveRecord(run));
      run.started = true;
    }
    std::vector<std::string> arguments;
    fs::path dir = fs::absolute(run.partial), workingDirectory;
    if (task.frame < 0) {
      arguments = {"solve", fs::absolute(run.item->scene).string(), "--out",
                   fs::absolute(dir).string()};
    } else {
      // The frame's scene is written next to its results and named
      // relative to them, so the folder stays whole once renamed.
      std::string hidden(1, '.');  // (GCC 12 warns falsely of "." + a temporary string)
      hidden += frameName(task.frame, run.item->animation->frames) + ".partial";
      dir /= hidden;
      fs::remove_all(dir);
      fs::create_directories(dir);
      writeFileAtomically((dir / "scene.json").string(),
                          frameScene(run.sceneText, run.item->scene, *run.item->animation,
                                     manifest_.path, task.frame));
      arguments = {"solve", "scene.json", "--out", "."};
      workingDirectory = dir;
    }
    const std::vector<std::string> options = solveArguments(run.item->solve);
    arguments.insert(arguments.end(), options.begin(), options.end());
    arguments.emplace_back("--quiet");
    const fs::path stderrFile = dir / ".solve.stderr";
    if (localRunning_ < jobs_) {
      running_.push_back({task,
                          ChildProcess(arguments, stderrFile.string(), workingDirectory.string()),
                          0, stderrFile, std::chrono::steady_clock::now()});
      ++localRunning_;
      run.ranks.insert(0);
    } else {
      const long long ticket = ++tickets_;
      run.ranks.insert(
          remote_->start(ticket, {arguments, stderrFile.string(), workingDirectory.string()}));
      running_.push_back(
          {task, std::nullopt, ticket, stderrFile, std::chrono::steady_clock::now()});
    }
    ++run.running;
  }

  void finishTask(Running& finished, const ExitStatus& status) {
    ItemRun& run = items_[finished.task.item];
    --run.running;
    if (cancellationRequested()) return;  // cancel() settles the item
    if (!status.success()) {
      const std::string line = firstLine(finished.stderrFile);
      std::string what = "solve " + status.describe();
      if (finished.task.frame >= 0)
        what = frameName(finished.task.frame, run.item->animation->frames) + ": " + what;
      fail(run, line.empty() ? what : what + ": " + line);
      // The item's other frames under way are of no use now.
      for (Running& other : running_) {
        if (other.task.item != finished.task.item) continue;
        if (other.child) {
          other.child->sendSignal(SIGINT);
        } else {
          remote_->interrupt(other.ticket);
        }
      }
    } else {
      // A successful solve's stderr holds its warnings, if any: kept as
      // solve.log beside its results, else removed.
      std::error_code ec;
      if (fs::file_size(finished.stderrFile, ec) > 0 && !ec) {
        fs::rename(finished.stderrFile, finished.stderrFile.parent_path() / "solve.log", ec);
      } else {
        fs::remove(finished.stderrFile, ec);
      }
      if (finished.task.frame >= 0 && !run.failed) {
        // Into place: from now on a finished frame, kept if the item is
        // interrupted.
        const fs::path frameFolder = finished.stderrFile.parent_path();
        fs::rename(frameFolder,
                   run.partial / frameName(finished.task.frame, run.item->animation->frames), ec);
        if (ec) fail(run, "cannot rename " + frameFolder.string() + ": " + ec.message());
      }
      if (!run.failed && ++run.done == run.tasks) complete(run);
    }
    cleanUpIfIdle(run);
  }

  // All solves of an item succeeded: its animation files, then the rename
  // that makes it count as done.
  void complete(ItemRun& run) {
    try {
      if (run.item->animation) {
        writeAnimationFiles(run);
        fs::remove(run.partial / ".solve_options");
      }
      fs::rename(run.partial, run.folder);
      run.finished = true;
      run.outcome.status = ItemOutcome::kSolved;
      run.outcome.folder = run.folder.string();
      readItemReport((run.folder / "report.json").string(), run.outcome);
      if (verbosity_ == Verbosity::kVerbose && progress_) {
        char line[64];
        std::snprintf(line, sizeof line, "%.3g", run.outcome.seconds.value_or(0));
        std::string where;
        for (const int rank : run.ranks)
          where += (where.empty() ? " on ranks " : ", ") + std::to_string(rank);
        progress_->note("isolux batch: item '" + run.item->name + "' solved (" + line +
                        " s of solving" + (remote_ ? where : "") + ")");
      }
    } catch (const std::exception& e) {
      fail(run, e.what());
    }
  }

  // DIR/.<item>.partial/field.pvd (the frames as a ParaView time series)
  // and report.json (the frames' totals), report.json last.
  void writeAnimationFiles(const ItemRun& run) {
    const int frames = run.item->animation->frames;
    std::string pvd =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    Json frameReports = Json::array();
    unsigned long long values = 0, derivatives = 0;
    double seconds = 0;
    std::optional<double> maxBound;
    long long peak = 0;
    for (int f = 0; f < frames; ++f) {
      const std::string name = frameName(f, frames);
      pvd +=
          "  <DataSet timestep=\"" + std::to_string(f) + "\" file=\"" + name + "/field.vtu\"/>\n";
      const std::string path = (run.partial / name / "report.json").string();
      const Json report = Json::parse(readTextFile(path));
      const Json& totals = report.at("totals");
      values += totals.at("evaluations").at("value").get<unsigned long long>();
      derivatives += totals.at("evaluations").at("derivative").get<unsigned long long>();
      const Json& phases = report.at("phases");
      seconds += phases.at("read").get<double>() + phases.at("solve").get<double>() +
                 phases.at("write").get<double>();
      if (!totals.at("max_error_bound").is_null())
        maxBound = std::max(maxBound.value_or(0), totals.at("max_error_bound").get<double>());
      if (report.contains("peak_memory_bytes"))
        peak = std::max(peak, report.at("peak_memory_bytes").get<long long>());
      frameReports.push_back(name + "/report.json");
    }
    pvd += "</Collection>\n</VTKFile>\n";
    writeFileAtomically((run.partial / "field.pvd").string(), pvd);
    Json report;
    report["kind"] = "animation";
    report["scene"] = run.item->scene;
    report["frames"] = frames;
    report["series"] = "field.pvd";
    report["frame_reports"] = std::move(frameReports);
    report["totals"] = {{"evaluations", {{"value", values}, {"derivative", derivatives}}},
                        {"max_error_bound", maxBound ? Json(*maxBound) : Json(nullptr)},
                        {"seconds", seconds}};
    report["peak_memory_bytes"] = peak;
    writeFileAtomically((run.partial / "report.json").string(), report.dump(2) + "\n");
  }

  void fail(ItemRun& run, const std::string& what) {
    if (run.failed) return;  // the first failure is the one reported
    run.failed = true;
    run.finished = true;
    run.outcome.status = ItemOutcome::kFailed;
    run.outcome.error = what;
  }

  // A failed item leaves nothing behind once none of its solves runs.
  void cleanUpIfIdle(ItemRun& run) {
    if (!run.failed || run.running > 0) return;
    std::error_code ec;
    fs::remove_all(run.partial, ec);
  }

  // Ctrl-C or SIGTERM: stop the children (they remove their temporaries),
  // wait for them, and remove the folders of unfinished items but for their
  // finished frames.
  void cancel() {
    for (Running& r : running_)
      if (r.child) r.child->sendSignal(SIGINT);
    if (remote_) remote_->interruptAll();
    for (Running& r : running_)
      if (r.child) r.child->wait();
    running_.clear();
    for (ItemRun& run : items_) {
      if (run.finished || run.outside) continue;
      std::error_code ec;
      if (run.item->animation && run.done > 0) {
        // Its finished frames stay for the next run; those under way go.
        std::vector<fs::path> underWay;
        for (const auto& entry : fs::directory_iterator(run.partial, ec))
          if (entry.path().filename().string().starts_with(".frame_"))
            underWay.push_back(entry.path());
        for (const fs::path& path : underWay)
          fs::remove_all(path, ec);
      } else {
        fs::remove_all(run.partial, ec);
      }
      run.outcome.status = run.started ? ItemOutcome::kInterrupted : ItemOutcome::kNotRun;
    }
  }

  const Manifest& manifest_;
  fs::path out_;
  int jobs_;
  Verbosity verbosity_;
  std::optional<Shard> shard_;
  RemoteSolves* remote_;
  int localRunning_ = 0;  // solves running here
  long long tickets_ = 0;
  std::vector<ItemRun> items_;
  std::deque<Task> queue_;
  std::list<Running> running_;
  std::size_t dropped_ = 0;       // queued solves of items that failed before them
  Progress* progress_ = nullptr;  // while run() runs
};

// "I/N" with 0 <= I < N.
Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto bad = [&] {
    usage("--shard: expected I/N, shard I of N counted from 0 (0 <= I < N), got '" + text + "'");
  };
  if (slash == std::string::npos) bad();
  long long index = 0, count = 0;
  try {
    index = integerOption("batch", "shard", text.substr(0, slash));
    count = integerOption("batch", "shard", text.substr(slash + 1));
  } catch (const UsageError&) {
    bad();
  }
  if (count < 1 || count > 1000000 || index < 0 || index >= count) bad();
  return {static_cast<int>(index), static_cast<int>(count)};
}

}  // namespace

int runBatch(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "batch");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "batch", "MANIFEST.json");
  const std::optional<std::string> out = arguments.value("out");
  if (!out) usage("missing --out DIR, the output directory (see 'isolux batch --help')");
  int jobs = 1;
  if (const std::optional<std::string> text = arguments.value("jobs")) {
    const long long n = integerOption("batch", "jobs", *text);
    if (n < 1 || n > 64) usage("--jobs: must be in [1, 64], got " + *text);
    jobs = static_cast<int>(n);
  }
  const Verbosity verbosity = verbosityOf(arguments, "batch");
  std::optional<Shard> shard;
  if (const std::optional<std::string> text = arguments.value("shard")) shard = parseShard(*text);
  const bool mpi = arguments.flag("mpi");
  if (mpi && shard) usage("--mpi and --shard do not mix: under mpirun the ranks share the solves");

  // N copies of a batch that each plan the whole manifest would remove
  // each other's work as interrupted (shards are meant to run as copies,
  // e.g. srun -n N with the rank as I); and --mpi needs the launcher.
  const LauncherEnvironment launcher = launcherEnvironment();
  if (mpi && !launcher.present) {
    usage(
        "--mpi: not started by an MPI launcher (no OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK); "
        "run 'mpirun -n N isolux batch ... --mpi', or leave out --mpi");
  }
  if (!mpi && !shard && launcher.size.value_or(1) > 1) {
    if (launcher.rank.value_or(0) != 0) return 2;  // rank 0 says why, once
    usage("started by an MPI launcher as " + std::to_string(*launcher.size) +
          " processes: add --mpi to share the solves among them (or give each its --shard I/N), "
          "or run one process");
  }
  enableCancellation();

  // Only --mpi starts MPI; ranks other than 0 run the solves rank 0 sends
  // them and nothing else.
  std::optional<MpiJob> mpiJob;
  if (mpi) {
    mpiJob.emplace();
    if (mpiJob->rank() != 0) return mpiJob->serve();
  }

  // The whole manifest and every animation's scene are checked before any
  // work.
  auto start = std::chrono::steady_clock::now();
  const Manifest manifest = readManifest(arguments.positional[0]);
  Batch batch(manifest, *out, jobs, verbosity, shard,
              mpiJob ? mpiJob->remoteSolves(jobs) : nullptr);
  batch.check();
  printPhase(verbosity, "isolux batch", "read", secondsSince(start));
  makeOutputDirectory(*out);
  const BatchLock lock(*out, shard);
  // Alone in DIR: no shard runs, so their locks and record can go.
  if (!shard) lock.forgetShards();

  const std::vector<ItemOutcome> outcomes = batch.run();

  start = std::chrono::steady_clock::now();
  const bool interrupted = cancellationRequested();
  // batch.json describes the whole directory, so only a run that planned
  // every item writes it.
  const std::string batchJsonPath = (fs::path(*out) / "batch.json").string();
  if (!shard) writeFileAtomically(batchJsonPath, batchJson(manifest.path, outcomes, interrupted));
  std::fputs(summaryTable(outcomes).c_str(), stdout);
  int counts[5] = {};
  for (const ItemOutcome& o : outcomes)
    ++counts[o.status];
  const std::string who =
      shard ? "shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) + ": "
            : "";
  std::printf("isolux batch: %s%d solved, %d skipped, %d failed%s%s%s\n", who.c_str(),
              counts[ItemOutcome::kSolved], counts[ItemOutcome::kSkipped],
              counts[ItemOutcome::kFailed], interrupted ? ", interrupted" : "",
              shard ? "" : "; wrote ", shard ? "" : batchJsonPath.c_str());
  std::fflush(stdout);
  printPhase(verbosity, "isolux batch", "write", secondsSince(start));
  if (interrupted) throw Cancelled();
  return counts[ItemOutcome::kFailed] > 0 ? 1 : 0;
}

}  // namespace isolux
