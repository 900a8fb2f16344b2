// Atomic output files with POSIX open/fsync/rename (io/atomic_file.h).
#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace isolux {

namespace fs = std::filesystem;

namespace {

std::string systemError() {
  return std::strerror(errno);
}

}  // namespace

AtomicFile::AtomicFile(std::string destination) : destination_(std::move(destination)) {
  const fs::path target(destination_);
  if (target.filename().empty()) throw InputError(destination_, "", "is not a file name");
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(destination_, "", "is a directory");

  // O_EXCL: never write into a file someone else made. A stale temporary of
  // a crashed run whose pid is reused only makes us pick the next suffix.
  // (Appending rather than "." + name sidesteps GCC 12's false -Wrestrict.)
  std::string hidden = ".";
  hidden += target.filename().string();
  hidden += ".tmp.";
  hidden += std::to_string(::getpid());
  const std::string base = (target.parent_path() / hidden).string();
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temporary_ = attempt == 0 ? base : base + "." + std::to_string(attempt);
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) break;
  }
  if (fd_ < 0) {
    const std::string reason = systemError();
    temporary_.clear();  // nothing of ours to remove
    throw InputError(destination_, "", "cannot create a temporary file next to it: " + reason);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

void AtomicFile::fail(const std::string& what) {
  const std::string reason = systemError();
  discard();
  throw InputError(destination_, "", what + ": " + reason);
}

void AtomicFile::write(std::string_view data) {
  ISOLUX_CHECK(fd_ >= 0);
  while (!data.empty()) {
    const ssize_t n = ::write(fd_, data.data(), data.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write");
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::commit() {
  ISOLUX_CHECK(fd_ >= 0);
  // fsync before rename: otherwise a crash can leave the new name pointing
  // at a file whose data never reached the disk.
  if (::fsync(fd_) != 0) fail("cannot flush to disk");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot close");
  if (std::rename(temporary_.c_str(), destination_.c_str()) != 0) fail("cannot replace");
  committed_ = true;
  temporary_.clear();
  // Make the rename itself durable. Best effort: the file is complete and in
  // place whatever happens here, so a failure is not worth an error.
  const fs::path parent = fs::path(destination_).parent_path();
  const int dir = ::open(parent.empty() ? "." : parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void writeFileAtomically(const std::string& destination, std::string_view contents) {
  AtomicFile file(destination);
  file.write(contents);
  file.commit();
}

void checkNotAnInput(const std::string& output, std::span<const std::string> inputs) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;  // a file that does not exist is no input
  for (const std::string& input : inputs) {
    if (fs::equivalent(output, input, ec)) {
      throw InputError(output, "",
                       "is the same file as the input '" + input + "'; refusing to overwrite it");
    }
  }
}

void makeOutputDirectory(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  if (std::filesystem::exists(dir, ec)) throw InputError(dir, "", "exists and is not a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the directory: " + ec.message());
}

}  // namespace isolux
