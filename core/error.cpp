#include "core/error.h"

#include <cstdio>
#include <cstdlib>

namespace isolux {

void checkFailed(const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "isolux: internal error at %s:%d: %s\n", file, line, message.c_str());
  std::abort();
}

}  // namespace isolux
