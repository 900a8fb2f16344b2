// The subcommands of `isolux`, one file each. Each takes the arguments after
// its name, returns the exit status, and throws InputError (bad input) or
// UsageError (bad usage); main catches both.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace isolux {

struct Command {
  std::string_view name;
  std::string_view summary;  // one line for `isolux --help`
  int (*run)(std::span<const std::string> args);
};

int runIrradiance(std::span<const std::string> args);
int runLine(std::span<const std::string> args);
int runSolve(std::span<const std::string> args);
int runInfo(std::span<const std::string> args);
int runProbe(std::span<const std::string> args);
int runReproduce(std::span<const std::string> args);
int runRender(std::span<const std::string> args);
int runExport(std::span<const std::string> args);
int runBatch(std::span<const std::string> args);
int runReference(std::span<const std::string> args);
int runCompare(std::span<const std::string> args);
int runReport(std::span<const std::string> args);

inline constexpr Command kCommands[] = {
    {"irradiance", "direct irradiance at receiver points (exact, per emitter)", &runIrradiance},
    {"line", "direct irradiance along a receiver segment: polynomial pieces, error-bounded",
     &runLine},
    {"solve", "direct irradiance over every receiving surface: a field file and a report",
     &runSolve},
    {"info", "validate a scene and summarize it (surfaces, receivers, power, camera)", &runInfo},
    {"probe", "the irradiance a field file holds at receiver points", &runProbe},
    {"reproduce", "the seed's Table 1 on data/reproduce: structured vs uniform at equal cost",
     &runReproduce},
    {"render", "a camera view of a solved scene: OpenEXR (radiance, irradiance) and a PNG",
     &runRender},
    {"export", "a solved field as a triangle mesh of small elements (PLY or VTP)", &runExport},
    {"batch", "many scenes and animations from a manifest, each solved into its own folder",
     &runBatch},
    {"reference", "a path-traced reference (direct + interreflected) at points on every receiver",
     &runReference},
    {"compare", "a solved field against a reference: per-surface relative errors", &runCompare},
    {"report", "a solve's results as one printable HTML page: statistics, requirements, plans",
     &runReport},
};

}  // namespace isolux
