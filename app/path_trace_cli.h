// The Monte Carlo references on the command line, shared by `isolux
// irradiance --reference` and `isolux reference`: the --samples, --seed and
// --bounces options, and the CSV columns of the path tracer's estimates.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "io/points.h"
#include "solver/path_tracer.h"

namespace isolux {

// --samples N: an integer from 2 (a standard error needs two samples) to
// 1e8 (a bound so that a slip of the keyboard cannot start a run of days).
std::uint64_t samplesOption(std::string_view command, std::string_view text);
// --seed S: a non-negative integer.
std::uint64_t seedOption(std::string_view command, std::string_view text);
// --bounces B: an integer from 0 to 1000 (UsageError otherwise, naming
// `command`).
int bouncesOption(std::string_view command, std::string_view text);

// The columns after the point's: E,E_standard_error,E_direct,
// E_direct_standard_error,E_indirect,E_indirect_standard_error,E_r,E_g,E_b,
// E_r_standard_error,E_g_standard_error,E_b_standard_error (E the total's
// luminance, the RGB channels the total's).
inline constexpr std::string_view kPathTraceColumns =
    "E,E_standard_error,E_direct,E_direct_standard_error,E_indirect,"
    "E_indirect_standard_error,E_r,E_g,E_b,E_r_standard_error,E_g_standard_error,"
    "E_b_standard_error";

// One CSV line of those columns (no line end), every number with %.17g.
std::string pathTraceFields(const PathEstimate& estimate);

// x,y,z,nx,ny,nz then the columns above, one line per point.
std::string formatPathTraceCsv(const ReceiverPoints& points,
                               std::span<const PathEstimate> estimates);

}  // namespace isolux
