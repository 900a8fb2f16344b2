// Reading a whole input file into memory, with errors that name the file.
#pragma once

#include <string>

namespace isolux {

// The bytes of the file at `path`. Throws InputError(path, "", reason) if it
// cannot be read (missing, a directory, unreadable).
std::string readTextFile(const std::string& path);

}  // namespace isolux
