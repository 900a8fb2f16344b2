// Whole-file reads for the input formats (io/read_file.h).
#include "io/read_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "core/error.h"

namespace isolux {

std::string readTextFile(const std::string& path) {
  // fopen succeeds on a directory under Linux and only the read fails, with
  // a less helpful message; say what it is instead.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0)
    text.append(buffer, n);
  if (std::ferror(file.get()))
    throw InputError(path, "", std::string("cannot read: ") + std::strerror(errno));
  return text;
}

}  // namespace isolux
