// Child processes with fork and exec (app/child_process.h).
#include "app/child_process.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include "app/launcher_environment.h"

extern char** environ;

namespace isolux {

namespace {

ExitStatus statusOf(int wait) {
  ExitStatus s;
  if (WIFEXITED(wait)) s.code = WEXITSTATUS(wait);
  if (WIFSIGNALED(wait)) s.signal = WTERMSIG(wait);
  return s;
}

int openOrThrow(const char* path, int flags) {
  const int fd = ::open(path, flags | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(std::string("cannot open ") + path + ": " + std::strerror(errno));
  return fd;
}

}  // namespace

std::string ExitStatus::describe() const {
  if (signal != 0) {
    const char* name = ::strsignal(signal);
    return "killed by signal " + std::to_string(signal) +
           (name ? std::string(" (") + name + ")" : "");
  }
  return "exit status " + std::to_string(code);
}

ChildProcess::ChildProcess(const std::vector<std::string>& arguments, const std::string& stderrPath,
                           const std::string& workingDirectory) {
  // Everything the child needs is prepared before fork: between fork and
  // exec only async-signal-safe calls are allowed.
  std::vector<std::string> argv = {"isolux"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  std::vector<char*> pointers;
  for (std::string& a : argv)
    pointers.push_back(a.data());
  pointers.push_back(nullptr);
  // The launcher's variables stay with the batch: a solve that saw them
  // would take itself for a rank of the job (and refuse to run, or call
  // MPI_Init in a library).
  std::vector<char*> environment;
  for (char** entry = environ; *entry; ++entry)
    if (!isLauncherVariable(*entry)) environment.push_back(*entry);
  environment.push_back(nullptr);
  const int devNull = openOrThrow("/dev/null", O_RDWR);
  int err = -1;
  try {
    err = openOrThrow(stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC);
  } catch (...) {
    ::close(devNull);
    throw;
  }
  const pid_t parent = ::getpid();

  pid_ = ::fork();
  if (pid_ == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    ::dup2(devNull, STDIN_FILENO);
    ::dup2(devNull, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    if (!workingDirectory.empty() && ::chdir(workingDirectory.c_str()) != 0) ::_exit(127);
    ::execve("/proc/self/exe", pointers.data(), environment.data());
    const char message[] = "isolux: cannot run /proc/self/exe\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(127);
  }
  const int forkErrno = errno;
  ::close(devNull);
  ::close(err);
  if (pid_ < 0)
    throw std::runtime_error(std::string("cannot start a child process: ") +
                             std::strerror(forkErrno));
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), status_(other.status_) {
  other.pid_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) wait();
}

std::optional<ExitStatus> ChildProcess::poll() {
  if (status_ || pid_ <= 0) return status_;
  int wait = 0;
  const pid_t r = ::waitpid(pid_, &wait, WNOHANG);
  if (r == pid_) status_ = statusOf(wait);
  return status_;
}

ExitStatus ChildProcess::wait() {
  while (!status_ && pid_ > 0) {
    int wait = 0;
    const pid_t r = ::waitpid(pid_, &wait, 0);
    if (r == pid_) status_ = statusOf(wait);
    if (r < 0 && errno != EINTR) status_ = ExitStatus{};  // not ours any more: unknown
  }
  return status_.value_or(ExitStatus{});
}

void ChildProcess::sendSignal(int signal) const {
  if (pid_ > 0 && !status_) ::kill(pid_, signal);
}

}  // namespace isolux
