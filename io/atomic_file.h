// Writing an output file so that readers see either the old file or the
// complete new one, never a partial one, and so that a failed run leaves an
// earlier result untouched.
//
// The data goes to a temporary file in the destination's directory
// (".OUT.csv.tmp.<pid>": the same file system, so the rename is atomic),
// which is flushed to disk (fsync) and then renamed over the destination.
// On any failure, or if the AtomicFile is destroyed before commit() (an
// exception), the temporary file is removed.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace isolux {

class AtomicFile {
 public:
  // Creates the temporary file. Throws InputError(destination, "", ...) if
  // it cannot (no such directory, no permission).
  explicit AtomicFile(std::string destination);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Appends to the temporary file; throws InputError on failure.
  void write(std::string_view data);
  // Flushes, closes and renames the temporary over the destination. After a
  // failure (InputError) the temporary is gone and the destination as before.
  void commit();

  const std::string& destination() const { return destination_; }
  const std::string& temporaryPath() const { return temporary_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  void discard() noexcept;
  std::string destination_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// The whole of `contents` into `destination`, atomically (as above).
void writeFileAtomically(const std::string& destination, std::string_view contents);

// Throws InputError(output, "", ...) if `output` names the same file as one
// of `inputs` (through any path: symbolic links, "./", hard links), so that
// a run never overwrites its own input.
void checkNotAnInput(const std::string& output, std::span<const std::string> inputs);

// DIR, created if needed (with its parents); an existing non-directory, or
// a directory that cannot be created, is an InputError naming DIR.
void makeOutputDirectory(const std::string& dir);

}  // namespace isolux
