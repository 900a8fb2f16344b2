// The locks that keep runs of `isolux batch` into one DIR from spoiling each
// other's work (docs/batch.md, "Resuming", and docs/cluster.md, "Locks").
//
// A run without --shard (a whole batch, or the closing run after shards)
// plans every item, so it removes what looks interrupted: it must be alone.
// A shard touches only its own items, so shards of one split may run at
// once. Hence a readers-writer lock on DIR/.batch.lock (flock: exclusive for
// a whole batch, shared for a shard), and for shard I of N an exclusive
// lock on DIR/.batch.shard-I-of-N.lock, so that the same shard never runs
// twice at once. DIR/.batch.shards holds N while shards have run: shards of
// another N would own other items and could redo a running shard's items,
// so they are refused until a whole batch has finished the directory.
//
// flock's locks are the kernel's, released however the process ends. On a
// file system without them (flock fails with ENOSYS, ENOLCK or EOPNOTSUPP,
// as on some cluster mounts) the run goes on with a warning on stderr:
// nothing then stops two runs from colliding.
#pragma once

#include <filesystem>
#include <optional>

namespace isolux {

struct Shard {
  int index = 0;  // 0 <= index < count
  int count = 1;
};

class BatchLock {
 public:
  // Takes the locks for a whole batch (no shard) or for `shard`, without
  // waiting. Throws InputError(dir, "", ...) saying who holds them, or if
  // the directory holds shards of another count.
  BatchLock(const std::filesystem::path& dir, const std::optional<Shard>& shard);
  ~BatchLock();
  BatchLock(const BatchLock&) = delete;
  BatchLock& operator=(const BatchLock&) = delete;

  // A whole batch, once done with the directory: removes the shards' lock
  // files and DIR/.batch.shards (no shard can be running: this run holds
  // the exclusive lock).
  void forgetShards() const;

 private:
  std::filesystem::path dir_;
  int batchFd_ = -1, shardFd_ = -1;
};

}  // namespace isolux
