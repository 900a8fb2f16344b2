// `isolux batch --mpi` under mpirun (docs/cluster.md): the one file of
// isolux that includes MPI. Rank 0 runs the batch as without MPI (plans,
// skips, renames, writes batch.json) and hands solves to the other ranks
// through RemoteSolves; each other rank runs them as `isolux solve` child
// processes, --jobs at once, and sends back how each ended. Results travel
// through the shared file system, not MPI: the messages are commands and
// exit statuses only. Without --mpi nothing here runs and MPI is never
// initialised.
#pragma once

#include <memory>

#include "app/remote_solves.h"

namespace isolux {

class MpiJob {
 public:
  // MPI_Init. Throws std::runtime_error if MPI cannot start.
  MpiJob();
  // Rank 0: tells the other ranks to stop (they end their loop in serve()).
  // Then MPI_Finalize, unless interrupted (Ctrl-C, SIGTERM).
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  int rank() const;
  int size() const;

  // Ranks other than 0: runs the solves rank 0 sends (as many at once as
  // it sends: --jobs, which rank 0 keeps to), until it says stop, or until Ctrl-C or SIGTERM (the
  // solves under way are then stopped and waited for). Returns the exit status: 0, or 130 if
  // interrupted.
  int serve();

  // Rank 0: the other ranks' solves, `jobs` at once on each; nullptr when
  // the job has one rank.
  RemoteSolves* remoteSolves(int jobs);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace isolux
