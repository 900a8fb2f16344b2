// `isolux line SCENE.json --from X,Y,Z --to X,Y,Z --normal X,Y,Z [...]`:
// the direct irradiance E(t) along a receiver segment, reconstructed as a
// piecewise polynomial by the structured method (seed Sec. 3 to 5, with
// error bounds) or by a uniform baseline (sampling/line_sampling.h).
// See docs/cli.md.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/luminaires_pending.h"
#include "app/output.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/option_values.h"
#include "io/scene.h"
#include "io/solve_options.h"
#include "pipeline/occlusion.h"
#include "sampling/line_sampling.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux line SCENE.json --from X,Y,Z --to X,Y,Z --normal X,Y,Z
                   [--method structured|uniform-linear|uniform-quadratic]
                   [--tolerance 0.05] [--floor 0.001] [--budget N]
                   [--out OUT.json] [--unoccluded]

The direct irradiance E(t) along the receiver segment
p(t) = from + t (to - from), t in [0, 1], reconstructed as a piecewise
linear and quadratic function of t. Direct light only: no interreflection.

  SCENE.json        the scene (see docs/scene-format.md)
  --from X,Y,Z      the segment's ends (m), three numbers, no spaces
  --to X,Y,Z
  --normal X,Y,Z    the receiver's front normal (any nonzero length; it is
                    normalized). It must be perpendicular to the segment:
                    the segment lies in the receiver plane.
  --method M        structured (default): critical points, then
                    error-bounded subdivision; every segment carries a
                    bound on |P - E|. uniform-linear, uniform-quadratic:
                    the baselines, N equally spaced samples, no bound.
  --tolerance TOL   structured only: relative error, in (0, 1); default 0.05
  --floor F         structured only: absolute floor as a fraction of the
                    peak, in [0, 1); default 0.001. On each monotone
                    segment, |P - E| <= TOL * max(E, F * E_peak).
  --budget N        uniform methods only, required: the number of samples,
                    >= 2 for uniform-linear, odd and >= 3 for
                    uniform-quadratic, at most 1000000. (The structured
                    method chooses its own samples and reports their count.)
  --out OUT.json    write the result to OUT.json (atomically) instead of to
                    standard output
  --unoccluded      assert that nothing blocks the light. Without it, a
                    scene is refused if a surface may block light between
                    an emitter and the segment (structured sampling needs
                    the segment in full light)
  -h, --help        show this help

Output: one JSON object (docs/cli.md). Segment i covers [t0, t1] with
P(s) = c0 + c1 s + c2 s^2, s = (t - t0) / (t1 - t0) in [0, 1]. E in W/m^2,
or lx for a photometric scene ("unit").
Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {{"from", true},   {"to", true},        {"normal", true},
                                   {"method", true}, {"tolerance", true}, {"floor", true},
                                   {"budget", true}, {"out", true},       {"unoccluded", false}};

constexpr long long kMaxBudget = 1000000;         // samples; the output grows with it
constexpr double kPerpendicularTolerance = 1e-6;  // |cos| of the normal-segment angle

struct LineRequest {
  Vec3d from, to, normal;  // m; normal unit
  DirectOptions::Method method = DirectOptions::kStructured;
  LineOptions options;
  int budget = 0;  // samples, uniform methods only
};

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("line: " + problem);
}

std::string required(const Arguments& arguments, std::string_view option) {
  const std::optional<std::string> value = arguments.value(option);
  if (!value) usage("missing --" + std::string(option) + " X,Y,Z (see 'isolux line --help')");
  return *value;
}

// |v| without overflow or underflow in the squares.
double scaledLength(const Vec3d& v) {
  const double scale = maxAbsComponent(v);
  return scale > 0 ? scale * length(v / scale) : 0;
}

std::string shortNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

DirectOptions::Method parseMethod(const std::optional<std::string>& text) {
  if (!text) return DirectOptions::kStructured;
  if (const auto method = solve_options::method(*text)) return *method;
  usage("--method: expected " + std::string(solve_options::kMethods) + ", got '" + *text + "'");
}

// The segment and the receiver plane: distinct ends, a finite extent, a
// nonzero normal perpendicular to the segment.
void parseGeometry(const Arguments& arguments, LineRequest& request) {
  request.from = vec3Option("line", "from", required(arguments, "from"));
  request.to = vec3Option("line", "to", required(arguments, "to"));
  const Vec3d normal = vec3Option("line", "normal", required(arguments, "normal"));
  const Vec3d direction = request.to - request.from;
  if (direction == Vec3d{0, 0, 0})
    usage("--to: equals --from; the segment needs two distinct ends");
  if (!isFinite(direction))
    usage("--to: the segment from --from to --to is too long (its extent overflows a double)");
  // Scale before normalizing, so that tiny or huge normals normalize exactly.
  const double scale = maxAbsComponent(normal);
  if (!(scale > 0)) usage("--normal: must not be zero");
  request.normal = normalize(normal / scale);
  const Vec3d unitDirection = normalize(direction / maxAbsComponent(direction));
  const double cosine = std::abs(dot(request.normal, unitDirection));
  if (cosine > kPerpendicularTolerance) {
    usage("--normal: not perpendicular to the segment (|cos| of the angle between them is " +
          shortNumber(cosine) + ", more than 1e-6): the segment must lie in the receiver plane");
  }
}

// The method and its parameters; each option is refused where it has no
// meaning rather than silently ignored.
void parseMethodOptions(const Arguments& arguments, LineRequest& request) {
  request.method = parseMethod(arguments.value("method"));
  const std::optional<std::string> tolerance = arguments.value("tolerance");
  const std::optional<std::string> floor = arguments.value("floor");
  const std::optional<std::string> budget = arguments.value("budget");
  if (request.method == DirectOptions::kStructured) {
    if (budget) {
      usage(
          "--budget applies only to the uniform methods: the structured method chooses its own "
          "samples (their count is reported under \"evaluations\")");
    }
    if (tolerance) {
      request.options.tolerance = numberOption("line", "tolerance", *tolerance);
      if (!solve_options::validTolerance(request.options.tolerance))
        usage("--tolerance: must be " + std::string(solve_options::kToleranceRule) + ", got " +
              *tolerance);
    }
    if (floor) {
      request.options.floor = numberOption("line", "floor", *floor);
      if (!(request.options.floor >= 0 && request.options.floor < 1))
        usage("--floor: must be in [0, 1) (a fraction of the peak irradiance), got " + *floor);
    }
    return;
  }

  const bool quadratic = request.method == DirectOptions::kUniformQuadratic;
  const std::string name = quadratic ? "uniform-quadratic" : "uniform-linear";
  for (const char* option : {"tolerance", "floor"}) {
    if (arguments.value(option)) {
      usage("--" + std::string(option) +
            " applies only to the structured method: the uniform methods take a fixed --budget "
            "and claim no error bound");
    }
  }
  if (!budget) usage("--method " + name + " needs --budget N, the number of samples");
  const long long n = integerOption("line", "budget", *budget);
  if (quadratic && (n < 3 || n % 2 == 0)) {
    usage(
        "--budget: uniform-quadratic needs an odd number of samples >= 3 (each parabola "
        "spans three), got " +
        *budget);
  }
  if (!quadratic && n < 2)
    usage("--budget: uniform-linear needs at least 2 samples, got " + *budget);
  if (n > kMaxBudget)
    usage("--budget: at most " + std::to_string(kMaxBudget) + " samples, got " + *budget);
  request.budget = static_cast<int>(n);
}

LineRequest parseRequest(const Arguments& arguments) {
  onePositional(arguments, "line", "SCENE.json");
  LineRequest request;
  parseGeometry(arguments, request);
  parseMethodOptions(arguments, request);
  // The output reports the critical points themselves, not only the regions.
  request.options.locateCriticalPoints = true;
  return request;
}

using Json = nlohmann::ordered_json;  // keys in the documented order

Json vec3Json(const Vec3d& v) {
  return Json::array({v.x, v.y, v.z});
}

Json criticalJson(const CriticalPoints& critical) {
  return {
      {"t_max", critical.tMax ? Json(*critical.tMax) : Json(nullptr)},
      {"t_peak", critical.tPeak},
      {"t_inflection", critical.inflections},
      {"iterations",
       {{"maximum", critical.maximumIterations}, {"inflection", critical.inflectionIterations}}},
      {"geometric_start", critical.geometricStart}};
}

Json regionsJson(const std::vector<LineRegion>& regions) {
  Json out = Json::array();
  for (const LineRegion& r : regions) {
    out.push_back({{"t0", r.t0},
                   {"t1", r.t1},
                   {"direction", r.direction > 0 ? "increasing" : "decreasing"},
                   {"shape", r.curvature == Curvature::kConvex ? "convex" : "concave"},
                   {"kind", r.tail ? "tail" : "central"}});
  }
  return out;
}

// The documented output object (docs/cli.md). `bounded`: the method claims
// error bounds (structured); the uniform baselines do not.
Json resultJson(const LineRequest& request, Units units, const LineFunction& f,
                const LineReconstruction& r) {
  const bool bounded = request.method == DirectOptions::kStructured;
  const char* method = solve_options::methodName(request.method);
  Json out;
  out["method"] = method;
  out["unit"] = irradianceUnit(units);
  out["tolerance"] = bounded ? Json(request.options.tolerance) : Json(nullptr);
  out["floor"] = bounded ? Json(request.options.floor) : Json(nullptr);
  out["line"] = {{"from", vec3Json(request.from)},
                 {"to", vec3Json(request.to)},
                 {"normal", vec3Json(request.normal)},
                 {"length", scaledLength(request.to - request.from)}};
  // reconstructLine searches for critical points only where it expects the
  // seed's structure (one convex polygon or disc); elsewhere there are none.
  out["critical"] =
      bounded && expectUnimodal(f.emitters()) ? criticalJson(r.critical) : Json(nullptr);
  out["unimodal"] = r.unimodal;
  out["fallback"] = bounded && !r.fallback.empty() ? Json(r.fallback) : Json(nullptr);
  out["converged"] = bounded ? Json(r.converged) : Json(nullptr);
  out["peak"] = r.peak;
  out["regions"] = regionsJson(r.regions);
  Json segments = Json::array();
  for (const Segment& s : r.poly.segments()) {
    segments.push_back({{"t0", s.t0},
                        {"t1", s.t1},
                        {"degree", s.degree},
                        {"coefficients", s.c},
                        {"bound", bounded ? Json(s.bound) : Json(nullptr)}});
  }
  out["segments"] = std::move(segments);
  out["max_bound"] = bounded ? Json(r.poly.maxBound()) : Json(nullptr);
  out["evaluations"] = {{"value", r.evaluations.values}, {"derivative", r.evaluations.derivatives}};
  return out;
}

LineReconstruction reconstruct(const LineRequest& request, LineFunction& f) {
  switch (request.method) {
    case DirectOptions::kUniformLinear:
      return uniformLinear(f, request.budget);
    case DirectOptions::kUniformQuadratic:
      return uniformQuadratic(f, request.budget);
    case DirectOptions::kStructured:
      break;
  }
  return reconstructLine(f, request.options);
}

}  // namespace

int runLine(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "line");
  if (printedHelp(arguments, kHelp)) return 0;
  const LineRequest request = parseRequest(arguments);
  const std::string& scenePath = arguments.positional[0];
  const std::optional<std::string> outPath = arguments.value("out");

  // Validate everything before touching the output.
  if (outPath) {
    const std::string inputs[] = {scenePath};
    checkNotAnInput(*outPath, inputs);
  }
  const Scene scene = readScene(scenePath);
  refuseLuminaires(scene, "line");
  if (!arguments.flag("unoccluded")) refuseShadowedSegment(scene, request.from, request.to);

  CommandOutput output(outPath);
  const std::vector<Emitter> emitters = scene.emitters();
  LineFunction f(emitters, request.from, request.to, request.normal);
  const LineReconstruction r = reconstruct(request, f);
  output.write(resultJson(request, scene.units, f, r).dump(2) + "\n");
  return 0;
}

}  // namespace isolux
