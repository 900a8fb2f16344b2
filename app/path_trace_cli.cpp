// The path tracer's options and CSV (app/path_trace_cli.h).
#include "app/path_trace_cli.h"

#include <cstdio>

#include "app/arguments.h"
#include "core/error.h"
#include "io/option_values.h"

namespace isolux {

namespace {

void appendNumber(std::string& out, double value) {
  char buffer[32];
  const int length = std::snprintf(buffer, sizeof buffer, "%.17g", value);
  ISOLUX_CHECK(length > 0 && static_cast<std::size_t>(length) < sizeof buffer);
  out.append(buffer, static_cast<std::size_t>(length));
}

}  // namespace

std::uint64_t samplesOption(std::string_view command, std::string_view text) {
  constexpr long long kMaxSamples = 100'000'000;
  const long long n = integerOption(command, "samples", text);
  if (n < 2 || n > kMaxSamples)
    throw UsageError(std::string(command) + ": --samples: expected 2 to " +
                     std::to_string(kMaxSamples) + " (the standard error needs two samples), got " +
                     std::string(text));
  return static_cast<std::uint64_t>(n);
}

std::uint64_t seedOption(std::string_view command, std::string_view text) {
  const long long seed = integerOption(command, "seed", text);
  if (seed < 0)
    throw UsageError(std::string(command) + ": --seed: expected a non-negative integer, got " +
                     std::string(text));
  return static_cast<std::uint64_t>(seed);
}

int bouncesOption(std::string_view command, std::string_view text) {
  const long long n = integerOption(command, "bounces", text);
  if (n < 0 || n > 1000)
    throw UsageError(std::string(command) + ": --bounces: expected 0 to 1000, got " +
                     std::string(text));
  return static_cast<int>(n);
}

std::string pathTraceFields(const PathEstimate& e) {
  const double values[] = {
      e.total.luminance,       e.total.luminanceError,  e.direct.luminance,
      e.direct.luminanceError, e.indirect.luminance,    e.indirect.luminanceError,
      e.total.value.r,         e.total.value.g,         e.total.value.b,
      e.total.standardError.r, e.total.standardError.g, e.total.standardError.b};
  std::string out;
  for (double v : values) {
    if (!out.empty()) out += ',';
    appendNumber(out, v);
  }
  return out;
}

std::string formatPathTraceCsv(const ReceiverPoints& points,
                               std::span<const PathEstimate> estimates) {
  ISOLUX_CHECK_EQ(points.size(), estimates.size());
  std::string out = "x,y,z,nx,ny,nz," + std::string(kPathTraceColumns) + "\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d& p = points.positions[i];
    const Vec3d& n = points.normals[i];
    for (double v : {p.x, p.y, p.z, n.x, n.y, n.z}) {
      appendNumber(out, v);
      out += ',';
    }
    out += pathTraceFields(estimates[i]);
    out += '\n';
  }
  return out;
}

}  // namespace isolux
