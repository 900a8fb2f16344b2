// Where a command's result goes: standard output, or a file written
// atomically (io/atomic_file.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/atomic_file.h"

namespace isolux {

class CommandOutput {
 public:
  // With a path, creates the temporary file at once, so that an unwritable
  // path is reported before any computation; if the command then throws,
  // the temporary is removed and an earlier file at `path` is untouched.
  explicit CommandOutput(const std::optional<std::string>& path);

  // The whole result, once: written to standard output, or to the
  // temporary file which then replaces the destination.
  void write(std::string_view text);

 private:
  std::optional<AtomicFile> file_;
};

}  // namespace isolux
