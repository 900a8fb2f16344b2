// Command output to standard output or an atomic file (app/output.h).
#include "app/output.h"

#include <cstdio>
#include <stdexcept>

namespace isolux {

CommandOutput::CommandOutput(const std::optional<std::string>& path) {
  if (path) file_.emplace(*path);
}

void CommandOutput::write(std::string_view text) {
  if (file_) {
    file_->write(text);
    file_->commit();
    return;
  }
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw std::runtime_error("cannot write to standard output");
}

}  // namespace isolux
