// `isolux reference SCENE.json --out REFERENCE.csv [--points-per-surface K]
//  [--samples N] [--seed S] [--bounces B]`: a path-traced reference of the
// total irradiance at K stratified points on every receiver
// (app/reference_points.h, solver/path_tracer.h), with each point's
// surface id, for `isolux compare`. See docs/cli.md.
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/output.h"
#include "app/path_trace_cli.h"
#include "app/reference_points.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/option_values.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "pipeline/occlusion.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux reference SCENE.json --out REFERENCE.csv [--points-per-surface 16]
                        [--points-per-m2 D] [--samples 4096] [--seed 1] [--bounces B]

A reference for 'isolux compare': the total irradiance (direct plus
diffusely interreflected light), path traced as 'isolux irradiance
--reference pathtrace' does, at K deterministic stratified points on every
receiver of the scene (the receivers of 'isolux solve': coplanar OBJ faces
of one object and material merged), each with its receiver's id. The
scene's luminaires (tabulated photometry) are sampled on their luminous
openings, with the direction-dependent radiance of docs/luminaires.md.

  SCENE.json                the scene (see docs/scene-format.md)
  --out REFERENCE.csv       the table, written atomically (required)
  --points-per-surface K    points on each receiver, 1 to 10000 (default 16):
                            stratified by area, off the edges
  --points-per-m2 D         and at least D per m^2 of a receiver (default 0;
                            at most 10000 on one receiver)
  --samples N               paths per point, 2 to 100000000 (default 4096)
  --seed S                  the random seed, 0 to 2^63-1 (default 1)
  --bounces B               at most B bounces, 0 to 1000 (default: no limit)
  -h, --help                show this help

Output: '#' lines saying how the table was made, then CSV with columns
surface_id,x,y,z,nx,ny,nz,E,E_standard_error,E_direct,...  as 'isolux
irradiance --reference pathtrace' (docs/cli.md), every number with %.17g.
Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {{"out", true},           {"points-per-surface", true},
                                   {"points-per-m2", true}, {"samples", true},
                                   {"seed", true},          {"bounces", true}};

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runReference(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "reference");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "reference", "SCENE.json");
  const std::optional<std::string> outPath = arguments.value("out");
  if (!outPath)
    throw UsageError("reference: missing --out REFERENCE.csv (see 'isolux reference --help')");
  int perSurface = 16;
  if (const std::optional<std::string> text = arguments.value("points-per-surface")) {
    const long long k = integerOption("reference", "points-per-surface", *text);
    if (k < 1 || k > 10000)
      throw UsageError("reference: --points-per-surface: expected 1 to 10000, got " + *text);
    perSurface = static_cast<int>(k);
  }
  double perSquareMetre = 0;
  if (const std::optional<std::string> text = arguments.value("points-per-m2")) {
    perSquareMetre = numberOption("reference", "points-per-m2", *text);
    if (!(perSquareMetre >= 0 && perSquareMetre <= 1e6))
      throw UsageError("reference: --points-per-m2: expected 0 to 1000000, got " + *text);
  }
  PathTracerSettings settings;
  settings.samples = 4096;
  if (const std::optional<std::string> text = arguments.value("samples"))
    settings.samples = samplesOption("reference", *text);
  if (const std::optional<std::string> text = arguments.value("seed"))
    settings.seed = seedOption("reference", *text);
  if (const std::optional<std::string> text = arguments.value("bounces"))
    settings.maxBounces = bouncesOption("reference", *text);

  // Validate everything before touching the output.
  const std::string& scenePath = arguments.positional[0];
  const std::string inputs[] = {scenePath};
  checkNotAnInput(*outPath, inputs);
  const Scene scene = readScene(scenePath);
  const std::vector<Receiver> receivers = receiversOf(scene);
  CommandOutput output(outPath);

  const auto start = std::chrono::steady_clock::now();
  const std::vector<ReferencePoint> points = referencePoints(receivers, perSurface, perSquareMetre);
  std::vector<Vec3d> positions, normals;
  for (const ReferencePoint& p : points) {
    positions.push_back(p.position);
    normals.push_back(p.normal);
  }
  const PathTracer tracer = pathTracerOf(scene);
  const std::vector<PathEstimate> estimates = tracer.irradiance(positions, normals, settings);
  const double seconds = secondsSince(start);

  // How it was made, then the table.
  char density[64];
  std::snprintf(density, sizeof density, "%g", perSquareMetre);
  std::string text =
      "# isolux reference " + scenePath + ": " + std::to_string(perSurface) +
      " points per surface and at least " + density + " per m^2, " +
      std::to_string(settings.samples) + " paths per point, seed " + std::to_string(settings.seed) +
      ", bounces " +
      (settings.maxBounces < 0 ? std::string("unlimited") : std::to_string(settings.maxBounces)) +
      "\n# E in " + std::string(irradianceUnit(scene.units)) +
      " (luminance of the total); standard errors of the mean\n";
  text += "surface_id,x,y,z,nx,ny,nz," + std::string(kPathTraceColumns) + "\n";
  char buffer[7 * 32];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d& p = points[i].position;
    const Vec3d& n = points[i].normal;
    const int length =
        std::snprintf(buffer, sizeof buffer, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,",
                      points[i].surfaceId, p.x, p.y, p.z, n.x, n.y, n.z);
    ISOLUX_CHECK(length > 0 && static_cast<std::size_t>(length) < sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(length));
    text += pathTraceFields(estimates[i]);
    text += '\n';
  }
  output.write(text);
  std::printf(
      "isolux reference: %zu points on %zu surfaces, %llu paths each, in %.1f s; wrote %s\n",
      points.size(), receivers.size(), static_cast<unsigned long long>(settings.samples), seconds,
      outPath->c_str());
  return 0;
}

}  // namespace isolux
