// The three tiers of failure (after pbrt-v4):
//  - ISOLUX_CHECK(a op b): always on, for invariants whose violation is a bug;
//    prints both operands and aborts.
//  - ISOLUX_DCHECK: the same, compiled only in debug builds.
//  - InputError: a user's input is wrong. Carries the file and the place
//    (line and column, a surface name, a field) so that the one line printed
//    by `isolux` tells the user where to look. Caught once, in main.
//  - UsageError: the options of a command (or of a library call that takes
//    the same options) are wrong.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace isolux {

class InputError : public std::runtime_error {
 public:
  // file: the input file (may be empty); where: "line 3, column 7",
  // "surface 'lamp'", ... (may be empty); what: the problem.
  InputError(std::string file, std::string where, const std::string& what)
      : std::runtime_error(format(file, where, what)),
        file_(std::move(file)),
        where_(std::move(where)) {}

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  static std::string format(const std::string& file, const std::string& where,
                            const std::string& what) {
    std::string out = file;
    if (!where.empty()) out += (out.empty() ? "" : ": ") + where;
    if (!out.empty()) out += ": ";
    return out + what;
  }
  std::string file_, where_;
};

// Bad usage (an unknown option, a missing or impossible value): `isolux`
// prints it and exits 2. The message starts with the command's name, as in
// "irradiance: ...".
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void checkFailed(const char* file, int line, const std::string& message);

namespace detail {
template <class A, class B>
std::string checkMessage(const char* expr, const A& a, const B& b) {
  std::ostringstream os;
  os.precision(17);
  os << "CHECK(" << expr << ") failed with " << a << " vs " << b;
  return os.str();
}
}  // namespace detail

}  // namespace isolux

#define ISOLUX_CHECK(cond)                                                             \
  do {                                                                                 \
    if (!(cond)) ::isolux::checkFailed(__FILE__, __LINE__, "CHECK(" #cond ") failed"); \
  } while (false)

#define ISOLUX_CHECK_OP(a, op, b)                                                   \
  do {                                                                              \
    const auto& isolux_a_ = (a);                                                    \
    const auto& isolux_b_ = (b);                                                    \
    if (!(isolux_a_ op isolux_b_))                                                  \
      ::isolux::checkFailed(                                                        \
          __FILE__, __LINE__,                                                       \
          ::isolux::detail::checkMessage(#a " " #op " " #b, isolux_a_, isolux_b_)); \
  } while (false)

#define ISOLUX_CHECK_LE(a, b) ISOLUX_CHECK_OP(a, <=, b)
#define ISOLUX_CHECK_LT(a, b) ISOLUX_CHECK_OP(a, <, b)
#define ISOLUX_CHECK_GE(a, b) ISOLUX_CHECK_OP(a, >=, b)
#define ISOLUX_CHECK_GT(a, b) ISOLUX_CHECK_OP(a, >, b)
#define ISOLUX_CHECK_EQ(a, b) ISOLUX_CHECK_OP(a, ==, b)

#ifdef NDEBUG
#define ISOLUX_DCHECK(cond) \
  do {                      \
  } while (false)
#else
#define ISOLUX_DCHECK(cond) ISOLUX_CHECK(cond)
#endif
