// MPI for `isolux batch --mpi` (app/mpi_batch.h). The messages:
//   rank 0 -> rank r: kStart (JSON: ticket, arguments, stderr, cwd),
//                     kInterrupt (the ticket), kStop ("0", or "1" if
//                     interrupted), kRelease (nothing);
//   rank r -> rank 0: kDone (ticket, exit code, signal), kStopped (nothing).
// Both sides poll with MPI_Iprobe and sleep between polls: a blocking
// receive in Open MPI spins, and would take a core from the solves.
//
// Interrupted (Ctrl-C or SIGTERM, which mpirun passes to every rank),
// no rank calls MPI_Finalize: mpirun, aborting the job, no longer serves
// the collective exit it waits for, and it would hang until mpirun's
// SIGKILL. And mpirun kills the whole job as soon as one rank ends without
// it, so the other ranks, once their solves are stopped, wait for rank 0's
// kRelease, sent when its summary is written.
#include "app/mpi_batch.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <list>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/cancellation.h"

namespace isolux {

namespace {

using Json = nlohmann::json;

enum Tag : int { kStart = 1, kInterrupt, kStop, kDone, kStopped, kRelease };

// As often as batch polls its own children: solves of small scenes end
// every few milliseconds.
constexpr auto kPollInterval = std::chrono::milliseconds(2);

// How long rank 0 waits for the other ranks to stop their solves after
// Ctrl-C (a solve stops between surfaces, within milliseconds), and at the
// end of a batch (nothing runs then: at once).
constexpr double kInterruptSeconds = 0.8, kStopSeconds = 30;
// How long an interrupted rank waits for rank 0's kRelease: beyond it,
// rank 0 is taken for dead.
constexpr double kReleaseSeconds = 5;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void sendDone(long long ticket, const ExitStatus& status) {
  const long long message[3] = {ticket, status.code, status.signal};
  MPI_Send(message, 3, MPI_LONG_LONG, 0, kDone, MPI_COMM_WORLD);
}

// The message that MPI_Iprobe found, received as bytes.
std::string receiveText(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

// Rank 0's view of the other ranks' solves.
class RankSolves final : public RemoteSolves {
 public:
  RankSolves(int size, int jobs) : running_(static_cast<std::size_t>(size), 0), jobs_(jobs) {}

  int freeSlots() const override {
    if (stopped_) return 0;
    int free = 0;
    for (std::size_t r = 1; r < running_.size(); ++r)
      free += jobs_ - running_[r];
    return free;
  }

  int start(long long ticket, const SolveCommand& command) override {
    // The rank with most free slots, so that solves spread over nodes.
    std::size_t best = 1;
    for (std::size_t r = 2; r < running_.size(); ++r)
      if (running_[r] < running_[best]) best = r;
    if (stopped_ || running_[best] >= jobs_)
      throw std::runtime_error("no rank has a free slot for a solve");
    const std::string text = Json{{"ticket", ticket},
                                  {"arguments", command.arguments},
                                  {"stderr", command.stderrPath},
                                  {"cwd", command.workingDirectory}}
                                 .dump();
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, static_cast<int>(best), kStart,
             MPI_COMM_WORLD);
    ++running_[best];
    owner_[ticket] = static_cast<int>(best);
    return static_cast<int>(best);
  }

  std::vector<std::pair<long long, ExitStatus>> poll() override {
    std::vector<std::pair<long long, ExitStatus>> out;
    int flag = 0;
    MPI_Status probed;
    while (MPI_Iprobe(MPI_ANY_SOURCE, kDone, MPI_COMM_WORLD, &flag, &probed) == MPI_SUCCESS &&
           flag) {
      long long message[3] = {};
      MPI_Recv(message, 3, MPI_LONG_LONG, probed.MPI_SOURCE, kDone, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      const auto owner = owner_.find(message[0]);
      if (owner == owner_.end()) continue;
      --running_[static_cast<std::size_t>(owner->second)];
      owner_.erase(owner);
      out.push_back(
          {message[0], ExitStatus{static_cast<int>(message[1]), static_cast<int>(message[2])}});
    }
    return out;
  }

  // Interrupted: lets the other ranks end (see the top of the file).
  void release() const {
    for (std::size_t r = 1; r < running_.size(); ++r)
      MPI_Send(nullptr, 0, MPI_CHAR, static_cast<int>(r), kRelease, MPI_COMM_WORLD);
  }

  void interrupt(long long ticket) override {
    const auto owner = owner_.find(ticket);
    if (owner == owner_.end() || stopped_) return;
    MPI_Send(&ticket, 1, MPI_LONG_LONG, owner->second, kInterrupt, MPI_COMM_WORLD);
  }

  void interruptAll() override { stop(true, kInterruptSeconds); }

  // Every other rank told to stop (interrupting what it runs, if
  // `interrupted`), and waited for up to `seconds`.
  void stop(bool interrupted, double seconds) {
    if (stopped_) return;
    stopped_ = true;
    const char interruptedFlag = interrupted ? '1' : '0';
    for (std::size_t r = 1; r < running_.size(); ++r)
      MPI_Send(&interruptedFlag, 1, MPI_CHAR, static_cast<int>(r), kStop, MPI_COMM_WORLD);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::size_t stoppedRanks = 0;
    while (stoppedRanks + 1 < running_.size() && std::chrono::steady_clock::now() < end) {
      int flag = 0;
      MPI_Status probed;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &probed);
      if (!flag) {
        std::this_thread::sleep_for(kPollInterval);
        continue;
      }
      if (probed.MPI_TAG == kDone) {
        long long message[3] = {};
        MPI_Recv(message, 3, MPI_LONG_LONG, probed.MPI_SOURCE, kDone, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
      } else {
        receiveText(probed);
        if (probed.MPI_TAG == kStopped) ++stoppedRanks;
      }
    }
  }

 private:
  std::vector<int> running_;  // solves running on each rank (index 0 unused)
  int jobs_;
  std::map<long long, int> owner_;  // ticket -> rank
  bool stopped_ = false;
};

}  // namespace

struct MpiJob::State {
  int rank = 0, size = 1;
  std::unique_ptr<RankSolves> solves;
  bool interrupted = false;  // a rank other than 0, stopped by Ctrl-C or SIGTERM
};

MpiJob::MpiJob() : state_(std::make_unique<State>()) {
  if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) throw std::runtime_error("MPI_Init failed");
  MPI_Comm_rank(MPI_COMM_WORLD, &state_->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &state_->size);
}

MpiJob::~MpiJob() {
  bool interrupted = state_->interrupted;
  if (state_->rank == 0) {
    interrupted = cancellationRequested();
    if (state_->size > 1) {
      if (!state_->solves) state_->solves = std::make_unique<RankSolves>(state_->size, 1);
      state_->solves->stop(interrupted, interrupted ? kInterruptSeconds : kStopSeconds);
      if (interrupted) state_->solves->release();
    }
  }
  if (!interrupted) MPI_Finalize();
}

int MpiJob::rank() const {
  return state_->rank;
}
int MpiJob::size() const {
  return state_->size;
}

RemoteSolves* MpiJob::remoteSolves(int jobs) {
  if (state_->size == 1) return nullptr;
  state_->solves = std::make_unique<RankSolves>(state_->size, jobs);
  return state_->solves.get();
}

int MpiJob::serve() {
  std::list<std::pair<long long, ChildProcess>> running;
  bool stop = false;
  while (true) {
    if (cancellationRequested()) stop = true;
    int flag = 0;
    MPI_Status probed;
    while (!stop && MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &probed) == MPI_SUCCESS &&
           flag) {
      if (probed.MPI_TAG == kInterrupt) {
        long long ticket = 0;
        MPI_Recv(&ticket, 1, MPI_LONG_LONG, 0, kInterrupt, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        for (const auto& [t, child] : running)
          if (t == ticket) child.sendSignal(SIGINT);
        continue;
      }
      const std::string text = receiveText(probed);
      if (probed.MPI_TAG == kStop) {
        stop = true;
        if (text == "1") state_->interrupted = true;
      } else if (probed.MPI_TAG == kStart) {
        const Json command = Json::parse(text);
        const long long ticket = command.at("ticket").get<long long>();
        const std::string stderrPath = command.at("stderr").get<std::string>();
        try {
          running.emplace_back(ticket,
                               ChildProcess(command.at("arguments").get<std::vector<std::string>>(),
                                            stderrPath, command.at("cwd").get<std::string>()));
        } catch (const std::exception& e) {
          // What batch reports as the failed solve's first line.
          std::ofstream(stderrPath) << "isolux: rank " << state_->rank << ": " << e.what() << "\n";
          sendDone(ticket, ExitStatus{127, 0});
        }
      }
    }
    for (auto it = running.begin(); it != running.end();) {
      if (const std::optional<ExitStatus> status = it->second.poll()) {
        sendDone(it->first, *status);
        it = running.erase(it);
      } else {
        ++it;
      }
    }
    if (stop) {
      for (const auto& [ticket, child] : running)
        child.sendSignal(SIGINT);
      for (auto& [ticket, child] : running)
        sendDone(ticket, child.wait());
      MPI_Send(nullptr, 0, MPI_CHAR, 0, kStopped, MPI_COMM_WORLD);
      if (cancellationRequested()) state_->interrupted = true;
      if (!state_->interrupted) return 0;
      const auto start = std::chrono::steady_clock::now();
      while (secondsSince(start) < kReleaseSeconds) {
        int released = 0;
        MPI_Status probe;
        MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &released, &probe);
        if (released && probe.MPI_TAG == kRelease) break;
        if (released) {
          receiveText(probe);  // a start or stop sent before rank 0 knew: dropped
          continue;
        }
        std::this_thread::sleep_for(kPollInterval);
      }
      return 130;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
}

}  // namespace isolux
