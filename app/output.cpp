// Command output to standard output or an atomic file (app/output.h).
#include "app/output.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "core/error.h"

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

void makeOutputDirectory(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  if (std::filesystem::exists(dir, ec)) throw InputError(dir, "", "exists and is not a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "", "cannot create the directory: " + ec.message());
}

}  // namespace isolux
