// Values of command-line options, parsed strictly: the whole text must be
// the value, with no spaces, no trailing characters, no NaN or infinity.
// Every error is a UsageError "COMMAND: --OPTION: PROBLEM", one line.
#pragma once

#include <string_view>

#include "core/vecmath.h"

namespace isolux {

// A finite decimal number ("0.05", "-1", "2.5e-3"; no "+" sign, no hex).
double numberOption(std::string_view command, std::string_view option, std::string_view text);

// A decimal integer (digits only, optionally a leading "-").
long long integerOption(std::string_view command, std::string_view option, std::string_view text);

// "X,Y,Z": exactly three finite numbers separated by commas.
Vec3d vec3Option(std::string_view command, std::string_view option, std::string_view text);

}  // namespace isolux
