// A child process of `isolux batch`: this same executable (/proc/self/exe)
// running one `isolux solve`, so that a crash or an error in one item ends
// only that child, and batch depends on nothing of solve but its command
// line and its files.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace isolux {

// How a child ended.
struct ExitStatus {
  int code = -1;   // its exit status, or -1 if a signal ended it
  int signal = 0;  // the signal that ended it, or 0
  bool success() const { return code == 0; }
  // "exit status 2", "killed by signal 11 (Segmentation fault)".
  std::string describe() const;
};

class ChildProcess {
 public:
  // Starts /proc/self/exe with `arguments` (argv[1] onwards) in
  // `workingDirectory` (empty: this process's), in this process's
  // environment less an MPI launcher's variables (app/launcher_environment.h), its stdin and stdout
  // on /dev/null and its stderr into the file `stderrPath` (created or truncated; relative to this
  // process's directory). The child gets its own process group, so that a Ctrl-C in the terminal
  // reaches only the parent (which forwards it once), and is sent SIGTERM if the parent dies
  // (PR_SET_PDEATHSIG), so that a killed batch leaves no solve running. Throws std::runtime_error
  // if it cannot.
  ChildProcess(const std::vector<std::string>& arguments, const std::string& stderrPath,
               const std::string& workingDirectory = "");
  // Waits for the child if it is still running (so none is left a zombie).
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The status if the child has ended, without blocking.
  std::optional<ExitStatus> poll();
  // Blocks until the child ends (retrying after signals).
  ExitStatus wait();
  // Sends `signal` (SIGINT to ask it to stop cleanly) if it is still running.
  void sendSignal(int signal) const;

 private:
  pid_t pid_ = -1;
  std::optional<ExitStatus> status_;
};

}  // namespace isolux
