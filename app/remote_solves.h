// Solves that `isolux batch` runs somewhere else than in its own child
// processes: on the other ranks of an MPI job (app/mpi_batch.h), each as an
// `isolux solve` child process of that rank. The batch plans, names the
// solves by tickets of its own and reads their results from the shared
// file system; this interface only carries commands out and exit statuses
// back, so that batch.cpp stays free of MPI.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/child_process.h"

namespace isolux {

// One `isolux solve`: argv[1] onwards, where its stderr goes and where it
// runs, as absolute paths (another rank may have another directory).
struct SolveCommand {
  std::vector<std::string> arguments;
  std::string stderrPath, workingDirectory;
};

class RemoteSolves {
 public:
  virtual ~RemoteSolves() = default;
  // Solves that can be started now without exceeding any rank's --jobs.
  virtual int freeSlots() const = 0;
  // Starts `command` on a rank with a free slot and returns that rank;
  // `ticket` names the solve in poll().
  virtual int start(long long ticket, const SolveCommand& command) = 0;
  // The solves that ended since the last call, with how they ended; never
  // blocks.
  virtual std::vector<std::pair<long long, ExitStatus>> poll() = 0;
  // Asks one solve to stop (SIGINT), if it still runs.
  virtual void interrupt(long long ticket) = 0;
  // Ctrl-C: every solve still running is asked to stop, and waited for
  // (briefly: a rank that does not answer is given up on).
  virtual void interruptAll() = 0;
};

}  // namespace isolux
