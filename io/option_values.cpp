// Strict option values (io/option_values.h).
#include "io/option_values.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "core/error.h"

namespace isolux {

namespace {

[[noreturn]] void fail(std::string_view command, std::string_view option,
                       const std::string& problem) {
  throw UsageError(std::string(command) + ": --" + std::string(option) + ": " + problem);
}

// 'text', built by appending: GCC 12 warns falsely (-Wrestrict) about
// "'" + std::string(text).
std::string quoted(std::string_view text) {
  std::string out = "'";
  out += text;
  out += "'";
  return out;
}

// The number that is the whole of `text`, or nullopt if it is not one.
// Out-of-range values come back as what strtod makes of them (0, a
// subnormal, or an infinity), for the caller to judge.
std::optional<double> wholeNumber(std::string_view text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec == std::errc::invalid_argument || end != text.data() + text.size())
    return std::nullopt;
  if (ec == std::errc::result_out_of_range) value = std::strtod(std::string(text).c_str(), nullptr);
  return value;
}

}  // namespace

double numberOption(std::string_view command, std::string_view option, std::string_view text) {
  const std::optional<double> value = wholeNumber(text);
  if (!value) fail(command, option, "expected a number, got " + quoted(text));
  if (!std::isfinite(*value)) fail(command, option, quoted(text) + " is not a finite number");
  return *value;
}

long long integerOption(std::string_view command, std::string_view option, std::string_view text) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec == std::errc::invalid_argument || end != text.data() + text.size())
    fail(command, option, "expected an integer, got " + quoted(text));
  if (ec == std::errc::result_out_of_range)
    fail(command, option, quoted(text) + " is out of range");
  return value;
}

Vec3d vec3Option(std::string_view command, std::string_view option, std::string_view text) {
  const std::string expected = "expected X,Y,Z (three numbers), got " + quoted(text);
  Vec3d v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) == (comma == std::string_view::npos)) fail(command, option, expected);
    const std::string_view field = text.substr(start, comma - start);
    const std::optional<double> value = wholeNumber(field);
    if (!value) fail(command, option, expected);
    if (!std::isfinite(*value)) {
      fail(command, option, quoted(field) + " in " + quoted(text) + " is not a finite number");
    }
    v[i] = *value;
    start = comma + 1;
  }
  return v;
}

}  // namespace isolux
