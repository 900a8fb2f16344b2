// The batch directory's locks (app/batch_lock.h).
#include "app/batch_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/read_file.h"

namespace isolux {

namespace {

namespace fs = std::filesystem;

enum class Locked { kYes, kBusy, kUnsupported };

// Errors with which flock says the file system keeps no locks, as opposed
// to EWOULDBLOCK: someone holds it.
bool locksUnsupported(int error) {
  return error == ENOSYS || error == ENOLCK || error == EOPNOTSUPP || error == ENOTSUP;
}

int openLockFile(const fs::path& path, const fs::path& dir) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(
        dir.string(), "",
        "cannot create the lock file " + path.filename().string() + ": " + std::strerror(errno));
  }
  return fd;
}

Locked tryLock(int fd, int operation, const fs::path& dir) {
  if (::flock(fd, operation | LOCK_NB) == 0) return Locked::kYes;
  const int error = errno;
  if (error == EWOULDBLOCK) return Locked::kBusy;
  if (locksUnsupported(error)) {
    std::fprintf(stderr,
                 "isolux: warning: %s: the file system keeps no locks (flock: %s); nothing stops "
                 "a second batch from writing into this directory at the same time\n",
                 dir.c_str(), std::strerror(error));
    return Locked::kUnsupported;
  }
  throw InputError(dir.string(), "",
                   std::string("cannot lock .batch.lock: ") + std::strerror(error));
}

std::string shardLockName(const Shard& shard) {
  return ".batch.shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) +
         ".lock";
}

// Records the shard count in DIR/.batch.shards, or checks it against the
// one recorded. link() creates the file with its contents atomically, so
// that two shards starting together both see a whole file.
void recordShardCount(const fs::path& dir, int count) {
  const fs::path record = dir / ".batch.shards";
  const std::string text = std::to_string(count) + "\n";
  const fs::path temporary = dir / (".batch.shards.tmp." + std::to_string(::getpid()));
  writeFileAtomically(temporary.string(), text);
  const int linked = ::link(temporary.c_str(), record.c_str());
  const int error = errno;
  std::error_code ignored;
  fs::remove(temporary, ignored);
  if (linked == 0) return;
  if (error != EEXIST) {
    throw InputError(record.string(), "", std::string("cannot create it: ") + std::strerror(error));
  }
  const std::string recorded = readTextFile(record.string());
  if (recorded != text) {
    std::string n = recorded;
    while (!n.empty() && (n.back() == '\n' || n.back() == '\r'))
      n.pop_back();
    throw InputError(dir.string(), "",
                     "holds the work of --shard I/" + n + " runs; give --shard I/" + n +
                         ", or finish it with a run without --shard first (or, if no shard "
                         "runs, remove " +
                         record.string() + ")");
  }
}

}  // namespace

BatchLock::BatchLock(const fs::path& dir, const std::optional<Shard>& shard) : dir_(dir) {
  batchFd_ = openLockFile(dir / ".batch.lock", dir);
  try {
    const Locked batch = tryLock(batchFd_, shard ? LOCK_SH : LOCK_EX, dir);
    if (batch == Locked::kBusy) {
      // Whoever holds it: a shared lock is still free only if a whole
      // batch does not.
      const bool shardsHoldIt = !shard && ::flock(batchFd_, LOCK_SH | LOCK_NB) == 0;
      throw InputError(dir.string(), "",
                       shardsHoldIt
                           ? "'isolux batch --shard' runs are writing into this directory; run "
                             "the batch without --shard once they have finished"
                           : "another 'isolux batch' is writing into this directory");
    }
    if (!shard) return;
    recordShardCount(dir, shard->count);
    shardFd_ = openLockFile(dir / shardLockName(*shard), dir);
    // A file system without locks was reported above, once.
    if (batch == Locked::kYes && tryLock(shardFd_, LOCK_EX, dir) == Locked::kBusy) {
      throw InputError(dir.string(), "",
                       "shard " + std::to_string(shard->index) + "/" +
                           std::to_string(shard->count) +
                           " of this batch is already running in this directory");
    }
  } catch (...) {
    if (shardFd_ >= 0) ::close(shardFd_);
    ::close(batchFd_);
    throw;
  }
}

BatchLock::~BatchLock() {
  if (shardFd_ >= 0) ::close(shardFd_);
  ::close(batchFd_);
}

void BatchLock::forgetShards() const {
  std::error_code ec;
  std::vector<fs::path> stale = {dir_ / ".batch.shards"};
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".batch.shard-") && name.ends_with(".lock")) stale.push_back(entry.path());
  }
  for (const fs::path& path : stale)
    fs::remove(path, ec);
}

}  // namespace isolux
