// What an MPI launcher (mpirun, mpiexec, srun) tells a process through its
// environment before any MPI call: whether it was started by one, the job's
// size and this process's rank. Read without MPI, so that every command can
// refuse to run N copies of itself by mistake, and so that the child
// processes of `isolux batch` can be given an environment without the
// launcher's variables (a child that saw them would take itself for a rank).
#pragma once

#include <optional>
#include <string_view>

namespace isolux {

struct LauncherEnvironment {
  bool present = false;     // some launcher variable is set
  std::optional<int> size;  // processes in the job, if the launcher says
  std::optional<int> rank;  // this process's rank, if the launcher says
};

// Open MPI's OMPI_COMM_WORLD_SIZE / _RANK, else PMI_SIZE / PMI_RANK (MPICH's
// Hydra, Slurm's PMI-2), else PMIX_RANK with Slurm's SLURM_STEP_NUM_TASKS.
LauncherEnvironment launcherEnvironment();

// True for an environment entry ("NAME=value") a child solve must not
// inherit: names starting with OMPI_, PMIX_ or PMI_.
bool isLauncherVariable(std::string_view entry);

}  // namespace isolux
