// `isolux irradiance SCENE.json --points POINTS.csv [--out OUT.csv] [--unoccluded]
//  [--reference montecarlo|pathtrace [--samples N] [--seed S] [--bounces B]]`:
// the direct irradiance at each receiver point, summed over the emitters,
// each evaluated exactly (sampling/irradiance.h, solver/direct_light.h), or
// estimated by the Monte Carlo reference (solver/monte_carlo.h); or the
// total irradiance, direct plus interreflected, path traced
// (solver/path_tracer.h). See docs/cli.md.
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/output.h"
#include "app/path_trace_cli.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/option_values.h"
#include "io/points.h"
#include "io/scene.h"
#include "pipeline/occlusion.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux irradiance SCENE.json --points POINTS.csv [--out OUT.csv] [--unoccluded]
                         [--cylindrical | --semi-cylindrical X,Y,Z]
                         [--tolerance 0.01] [--floor 0.001]
                         [--reference montecarlo|pathtrace [--samples 4096] [--seed 1]
                          [--bounces B]]

The direct irradiance E at each receiver point: the sum over the scene's
emitters of the exact (closed-form) irradiance from each, or with
--reference montecarlo its Monte Carlo estimate. Direct light only: no
interreflection; with --reference pathtrace, the total irradiance (direct
plus interreflected), path traced.

  SCENE.json           the scene (see docs/scene-format.md)
  --points POINTS.csv  the receiver points: a header x,y,z,nx,ny,nz, then
                       one point and its front normal per line
  --out OUT.csv        write the result to OUT.csv (atomically: an earlier
                       OUT.csv is replaced only by a complete new one)
                       instead of to standard output
  --unoccluded         assert that nothing blocks the light: the fast path,
                       no visibility computed. Without it every polygon
                       surface (emitters included) may block light, and each
                       point sees exactly the visible part of each emitter
                       (backprojection, docs/occlusion.md). Disc emitters
                       block nothing; a disc emitter that a surface may
                       shadow is refused (give it as a polygon).
  --cylindrical        instead of the irradiance on each point's plane, the
                       cylindrical irradiance about its normal as the axis
                       (EN 12464-1's cylindrical illuminance for the normal
                       0,0,1): the mean of the exact direct irradiance on
                       the planes that contain the axis, by a composite
                       Gauss-Legendre rule over their directions (48 panels
                       of 8), with the difference from 24 panels as the
                       extra column E_estimated_error. Not with --reference;
                       luminaires are not included yet (refused)
  --semi-cylindrical X,Y,Z
                       instead, the semi-cylindrical irradiance about each
                       point's normal as the axis, facing X,Y,Z (taken
                       perpendicular to the axis): the mean over the planes
                       containing the axis whose normals are within 90
                       degrees of the facing direction (EN 12464-1 and EN
                       13201's semi-cylindrical illuminance, E_sc, for the
                       normal 0,0,1), by the same rule over the half turn
                       (24 panels of 8, E_estimated_error from 12). Not with
                       --reference; luminaires not included yet (refused)
  --tolerance T        the relative error bound of the light of the scene's
                       luminaires (tabulated photometry, docs/luminaires.md),
                       in (0, 1), default 0.01: each luminaire's value is
                       within max(T E, F) of the exact field of its
                       interpolated table (a point where that takes more
                       than 1000000 cells of the opening is refused).
                       Their shadows are exact as the emitters' (the
                       visible part of the opening by backprojection, a
                       point opening's hard shadow); --reference pathtrace
                       samples them, --reference montecarlo refuses them.
  --floor F            the absolute allowance of that bound, lx, >= 0
                       (default 0.001): for points barely lit (the edge of
                       a beam), where a relative bound is costly
  --reference montecarlo
                       instead of the exact value, a Monte Carlo estimate
                       for cross-checking: N uniform samples on each emitter
                       (area sampling), Embree shadow rays to every surface
                       (a disc blocks as a 256-gon of its area), and the
                       standard error of the estimate as an extra column.
                       Deterministic: the same output for the same seed,
                       whatever the number of threads. Not with --unoccluded.
  --reference pathtrace
                       the total irradiance, direct plus diffusely reflected
                       light, path traced: N paths per point, each emitter
                       sampled by area with a shadow ray at every vertex,
                       cosine-weighted bounces off the scene's surfaces with
                       their reflectance (emitters included), Russian
                       roulette after 3 bounces. Columns E_direct, E_indirect
                       and the RGB channels E_r, E_g, E_b, each with its
                       standard error. Deterministic as montecarlo. Not with
                       --unoccluded.
  --samples N          samples per emitter and per point (montecarlo), or
                       paths per point (pathtrace), 2 to 100000000 (default
                       4096); the standard error falls as 1/sqrt(N)
  --seed S             the random seed, 0 to 2^63-1 (default 1)
  --bounces B          pathtrace: at most B bounces after the point, 0 to
                       1000 (0: direct light only; default: no limit, the
                       roulette ends every path)
  -h, --help           show this help

Output: CSV with columns x,y,z,nx,ny,nz,E (normals normalized; E in W/m^2,
or lx for a photometric scene), plus E_standard_error with --reference
(pathtrace: then E_direct, E_direct_standard_error, E_indirect,
E_indirect_standard_error, E_r, E_g, E_b and their E_r_standard_error,
E_g_standard_error, E_b_standard_error), every number printed with %.17g.
Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {
    {"points", true},  {"out", true},          {"unoccluded", false},     {"reference", true},
    {"samples", true}, {"seed", true},         {"bounces", true},         {"tolerance", true},
    {"floor", true},   {"cylindrical", false}, {"semi-cylindrical", true}};

// What --reference asks for: nothing, the direct Monte Carlo reference, or
// the path tracer, with their settings; every inconsistency is a
// UsageError.
struct ReferenceChoice {
  enum class Kind { kNone, kMonteCarlo, kPathTrace } kind = Kind::kNone;
  MonteCarloSettings monteCarlo;
  PathTracerSettings pathTrace;
};

ReferenceChoice referenceSettings(const Arguments& arguments) {
  ReferenceChoice choice;
  const std::optional<std::string> reference = arguments.value("reference");
  if (!reference) {
    for (const char* option : {"samples", "seed", "bounces"})
      if (arguments.value(option))
        throw UsageError(std::string("irradiance: --") + option +
                         " needs --reference montecarlo or pathtrace");
    return choice;
  }
  if (*reference == "montecarlo") {
    choice.kind = ReferenceChoice::Kind::kMonteCarlo;
  } else if (*reference == "pathtrace") {
    choice.kind = ReferenceChoice::Kind::kPathTrace;
  } else {
    throw UsageError("irradiance: --reference: expected 'montecarlo' or 'pathtrace', got '" +
                     *reference + "'");
  }
  if (arguments.flag("unoccluded"))
    throw UsageError("irradiance: --reference " + *reference +
                     " traces shadow rays: it cannot be combined with --unoccluded");
  if (const std::optional<std::string> text = arguments.value("samples"))
    choice.monteCarlo.samples = samplesOption("irradiance", *text);
  if (const std::optional<std::string> text = arguments.value("seed"))
    choice.monteCarlo.seed = seedOption("irradiance", *text);
  choice.pathTrace.samples = choice.monteCarlo.samples;
  choice.pathTrace.seed = choice.monteCarlo.seed;
  if (const std::optional<std::string> text = arguments.value("bounces")) {
    if (choice.kind != ReferenceChoice::Kind::kPathTrace)
      throw UsageError("irradiance: --bounces needs --reference pathtrace");
    choice.pathTrace.maxBounces = bouncesOption("irradiance", *text);
  }
  return choice;
}

// formatIrradianceCsv's columns plus one more (`extra`, e.g.
// "E_standard_error"), every number printed the same way (%.17g); `value`
// and `second` give each point's two numbers.
template <class Value, class Second>
std::string formatTwoColumnCsv(const ReceiverPoints& points, const char* extra, Value value,
                               Second second) {
  std::string out = std::string("x,y,z,nx,ny,nz,E,") + extra + "\n";
  char buffer[8 * 32];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d& p = points.positions[i];
    const Vec3d& n = points.normals[i];
    const int length =
        std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                      p.x, p.y, p.z, n.x, n.y, n.z, value(i), second(i));
    ISOLUX_CHECK(length > 0 && static_cast<std::size_t>(length) < sizeof buffer);
    out.append(buffer, static_cast<std::size_t>(length));
  }
  return out;
}

}  // namespace

int runIrradiance(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "irradiance");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "irradiance", "SCENE.json");
  const std::optional<std::string> pointsPath = arguments.value("points");
  if (!pointsPath)
    throw UsageError("irradiance: missing --points POINTS.csv (see 'isolux irradiance --help')");
  const std::string& scenePath = arguments.positional[0];
  const std::optional<std::string> outPath = arguments.value("out");
  const ReferenceChoice reference = referenceSettings(arguments);

  // Validate everything before touching the output.
  if (outPath) {
    const std::string inputs[] = {scenePath, *pointsPath};
    checkNotAnInput(*outPath, inputs);
  }
  double tolerance = 1e-2, floor = 1e-3;
  if (const std::optional<std::string> text = arguments.value("floor")) {
    floor = numberOption("irradiance", "floor", *text);
    if (!(floor >= 0)) throw UsageError("irradiance: --floor: must be >= 0 (lx), got " + *text);
  }
  if (const std::optional<std::string> text = arguments.value("tolerance")) {
    tolerance = numberOption("irradiance", "tolerance", *text);
    if (!(tolerance > 0 && tolerance < 1))
      throw UsageError("irradiance: --tolerance: must be in (0, 1) (0.001 is 0.1%), got " + *text);
  }
  const Scene scene = readScene(scenePath);
  const ReceiverPoints points = readPoints(*pointsPath);
  const bool cylindrical = arguments.flag("cylindrical");
  std::optional<Vec3d> facing;
  if (const std::optional<std::string> text = arguments.value("semi-cylindrical")) {
    if (cylindrical)
      throw UsageError("irradiance: --cylindrical and --semi-cylindrical exclude each other");
    facing = vec3Option("irradiance", "semi-cylindrical", *text);
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!semiCylinderFacing(points.normals[i], *facing))
        throw InputError(*pointsPath, "point " + std::to_string(i + 1),
                         "the normal (the semi-cylinder's axis) is parallel to "
                         "--semi-cylindrical " +
                             *text + ", which must give a facing direction across it");
  }
  const char* around = cylindrical ? "--cylindrical" : facing ? "--semi-cylindrical" : nullptr;
  if (around && reference.kind != ReferenceChoice::Kind::kNone)
    throw UsageError(std::string("irradiance: ") + around +
                     " evaluates the exact direct light; it cannot be combined with "
                     "--reference");
  if (around && !scene.luminaires.empty())
    throw InputError(scenePath, scene.luminaires.front().place,
                     std::string("luminaires are not included in ") + around + " yet");
  if (!scene.luminaires.empty() && reference.kind == ReferenceChoice::Kind::kMonteCarlo)
    throw InputError(scenePath, scene.luminaires.front().place,
                     "luminaires are not sampled by --reference montecarlo; --reference "
                     "pathtrace includes them (with --bounces 0: direct light only)");
  for (const char* option : {"tolerance", "floor"})
    if (scene.luminaires.empty() && arguments.value(option))
      throw UsageError(std::string("irradiance: --") + option +
                       " bounds the light of luminaires; this scene has none");

  // Open the output before the computation, so that an unwritable path is
  // reported at once; if anything throws, the temporary is removed.
  CommandOutput output(outPath);
  if (reference.kind == ReferenceChoice::Kind::kMonteCarlo) {
    const MonteCarloDirect monteCarlo = monteCarloOf(scene);
    const std::vector<MonteCarloEstimate> e =
        monteCarlo.irradiance(points.positions, points.normals, reference.monteCarlo);
    output.write(formatTwoColumnCsv(
        points, "E_standard_error", [&](std::size_t i) { return e[i].irradiance; },
        [&](std::size_t i) { return e[i].standardError; }));
    return 0;
  }
  if (reference.kind == ReferenceChoice::Kind::kPathTrace) {
    const PathTracer tracer = pathTracerOf(scene);
    output.write(formatPathTraceCsv(
        points, tracer.irradiance(points.positions, points.normals, reference.pathTrace)));
    return 0;
  }
  const bool unoccluded = arguments.flag("unoccluded");
  if (around) {
    // The normal is the cylinder's axis.
    const std::vector<CylindricalIrradiance> e =
        facing ? semiCylindricalIrradiance(scene, points.positions, points.normals, *facing,
                                           unoccluded)
               : cylindricalIrradiance(scene, points.positions, points.normals, unoccluded);
    output.write(formatTwoColumnCsv(
        points, "E_estimated_error", [&](std::size_t i) { return e[i].value; },
        [&](std::size_t i) { return e[i].estimatedError; }));
    return 0;
  }
  const PointIrradiance e =
      pointIrradiance(scene, points.positions, points.normals, unoccluded, tolerance, floor);
  if (e.unbounded) {
    // A point where a luminaire's bound does not converge is refused, naming both.
    const PointIrradiance::Unbounded& u = *e.unbounded;
    throw InputError(*pointsPath, "point " + std::to_string(u.point + 1),
                     "the light of " + scene.luminaires[u.luminaire].place + " (" + scene.path +
                         ") is not bounded within --tolerance " + std::to_string(tolerance) +
                         " after " + std::to_string(u.cells) +
                         " cells of its opening (the point is too close to it?)");
  }
  output.write(formatIrradianceCsv(points, e.values));
  return 0;
}

}  // namespace isolux
