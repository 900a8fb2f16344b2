// `isolux solve SCENE.json --out DIR [...]`: the direct irradiance over every
// receiving surface of a scene, reconstructed once and for all (seed Sec.
// 4.2, solver/direct.h), written as DIR/field.vtu (io/field_vtk.h, for
// ParaView and `isolux probe`) and DIR/report.json. See docs/cli.md and
// docs/outputs.md.
#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/calculation_output.h"
#include "app/calculation_plan.h"
#include "app/commands/commands.h"
#include "app/launcher_environment.h"
#include "app/luminaires_pending.h"
#include "app/option_values.h"
#include "app/output.h"
#include "app/progress.h"
#include "app/solve_report.h"
#include "core/cancellation.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/discontinuities_vtp.h"
#include "io/field_vtk.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "pipeline/calculation.h"
#include "pipeline/element_solve.h"
#include "pipeline/occlusion.h"
#include "pipeline/render_view.h"
#include "pipeline/scene_solve.h"
#include "pipeline/shadows.h"
#include "solver/direct.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux solve SCENE.json --out DIR
                    [--method structured|uniform-linear|uniform-quadratic]
                    [--tolerance 0.05] [--budget N] [--threads N] [--unoccluded]
                    [--method elements --element-size H [--element-visibility rays|exact]]
                    [--events all|extremal] [--render [VIEW.exr]]
                    [--no-interreflection | [--element-size M] [--unshot R]]
                    [--zones auto|one]
                    [--quiet | --verbose]

The direct irradiance over every receiver of the scene (its non-emitting
polygons, coplanar faces of one OBJ object and material merged into one
region), from all its emitters, reconstructed as bilinear, biquadratic and
mixed cells (the seed's structured sampling along each face's midlines,
Sec. 4.2), per colour channel on one shared grid, plus the light reflected
between surfaces (interreflection) unless every reflectance is zero. The
scene's "settings" give defaults for --method,
--tolerance, --budget and --threads; the options override them.

  SCENE.json        the scene (see docs/scene-format.md)
  --out DIR         the output directory, created if needed. Writes
                    DIR/field.vtu (the field, for ParaView and 'isolux probe')
                    and DIR/report.json (costs and bounds), each atomically;
                    with "calculation_surfaces" in the scene, also
                    DIR/calculation.json (EN 12464-1 statistics and the
                    certified minimum), DIR/calculation.csv (E at every
                    grid point) and a plan DIR/calculation-K.png of each
  --method M        structured (default): error-bounded midline sampling.
                    uniform-linear, uniform-quadratic: the baselines, equal
                    cells near square, at most N samples per face; no bound.
                    elements: uniform element-meshing radiosity (what
                    isolux replaces): every surface cut into triangles of
                    edge at most H (--element-size, required), direct light
                    at their vertices, interreflection on the same
                    elements, linear per element; no bound.
  --tolerance TOL   structured only: relative error, in (0, 1); default 0.05.
                    Where reflected light can arrive, half of it goes to
                    the direct light's reconstruction, the rest to the
                    reflected light's (report.json: direct_tolerance)
  --budget N        uniform methods only, required: samples (grid nodes) per
                    face, at most; >= 4 for uniform-linear, >= 9 for
                    uniform-quadratic, at most 1000000
  --threads N       worker threads, at least 1 (default: every core)
  --unoccluded      assert that nothing blocks the light: no visibility is
                    computed. Without it, unless every surface lies in front
                    of every other's plane (then none can block light),
                    each receiver that an occluder shadows is solved on its
                    discontinuity mesh (docs/occlusion.md): exact shadows,
                    triangles in field.vtu (cell data region, emitter), the
                    events in DIR/discontinuities.vtp. Structured method only.
  --events E        extremal (default): the umbra and penumbra boundaries
                    and D0 lines, the refinement resolves the rest; all:
                    every EV, VE and D0 event (more faces, the same
                    accuracy on the shipped office, BENCHMARKS.md)
  --render [VIEW.exr]
                    after solving, render the scene's "camera" (required) as
                    'isolux render DIR/field.vtu' does into DIR/view.exr (or
                    VIEW.exr: the next argument, if it ends in .exr) and the
                    PNG preview DIR/view.png
  --no-interreflection
                    direct light only. By default, when some surface has a
                    reflectance above zero, the light reflected between
                    surfaces is added to the field (progressive refinement
                    on uniform elements, docs/radiosity.md; shadow rays
                    where something may block). --interreflection (the
                    default) is accepted.
  --element-size M  the elements' longest edge, m (default: about 400
                    elements over the scene's area A, sqrt(4 A / 400) m, at
                    most 1 m); with --method elements, required: the one
                    mesh of direct and reflected light
  --element-visibility V
                    --method elements only: rays (default): shadow rays to
                    4 x 4 sub-patches per emitter triangle; exact:
                    backprojection at every vertex an occluder may shadow
  --unshot R        stop when unshot flux / reflected flux <= R (default
                    0.001)
  --clusters X      the final gather takes a far group of elements of one
                    surface whole when its radius is below X times its
                    distance and its halves agree on visibility (default
                    0.2; 0: every element one by one)
  --zones Z         auto (default): the scene split into zones, groups of
                    surfaces that exchange light only among themselves
                    (closed rooms), each solved with its own surfaces
                    alone (docs/zones.md; report.json: zones); one: the
                    whole scene as one zone
  --quiet           no progress on stderr (only errors)
  --verbose         also the time of each phase (read, solve, write)
  -h, --help        show this help

Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error, 130 if interrupted (Ctrl-C, SIGTERM: no file
written, earlier ones untouched).
)";

constexpr OptionSpec kOptions[] = {{"out", true},
                                   {"method", true},
                                   {"tolerance", true},
                                   {"budget", true},
                                   {"threads", true},
                                   {"unoccluded", false},
                                   {"events", true},
                                   {"quiet", false},
                                   {"verbose", false},
                                   {"interreflection", false},
                                   {"no-interreflection", false},
                                   {"element-size", true},
                                   {"element-visibility", true},
                                   {"unshot", true},
                                   {"clusters", true},
                                   {"zones", true}};

constexpr long long kMaxBudget = 1000000;  // samples per face

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("solve: " + problem);
}

// The method and its parameters: the options, else the scene's settings.
// Each option is refused where it has no meaning rather than silently
// ignored; a setting that does not apply to the method chosen on the
// command line is left unused.
DirectOptions parseOptions(const Arguments& arguments, const SceneSettings& settings) {
  DirectOptions options;
  std::optional<std::string> method = arguments.value("method");
  if (!method) method = settings.method;
  if (!method || *method == "structured") {
    options.method = DirectOptions::kStructured;
  } else if (*method == "uniform-linear") {
    options.method = DirectOptions::kUniformLinear;
  } else if (*method == "uniform-quadratic") {
    options.method = DirectOptions::kUniformQuadratic;
  } else {
    usage("--method: expected structured, uniform-linear, uniform-quadratic or elements, got '" +
          *method + "'");
  }
  const std::optional<std::string> tolerance = arguments.value("tolerance");
  const std::optional<std::string> budget = arguments.value("budget");
  if (options.method == DirectOptions::kStructured) {
    if (budget) {
      usage(
          "--budget applies only to the uniform methods: the structured method chooses its own "
          "samples (report.json counts them)");
    }
    if (tolerance) {
      options.tolerance = numberOption("solve", "tolerance", *tolerance);
      if (!(options.tolerance > 0 && options.tolerance < 1))
        usage("--tolerance: must be in (0, 1) (0.05 is 5%), got " + *tolerance);
    } else if (settings.tolerance) {
      options.tolerance = *settings.tolerance;
    }
    return options;
  }
  if (tolerance) {
    usage(
        "--tolerance applies only to the structured method: the uniform methods take a fixed "
        "--budget and claim no error bound");
  }
  const std::string name = methodName(options.method);
  if (!budget && !settings.budget)
    usage("--method " + name + " needs --budget N (or settings.budget), the samples per face");
  const long long n = budget ? integerOption("solve", "budget", *budget) : *settings.budget;
  const long long least = options.method == DirectOptions::kUniformLinear ? 4 : 9;
  if (n < least) {
    usage("--budget: " + name + " needs at least " + std::to_string(least) +
          " samples per face (one cell), got " + std::to_string(n));
  }
  if (n > kMaxBudget)
    usage("--budget: at most " + std::to_string(kMaxBudget) + " samples per face, got " +
          std::to_string(n));
  options.budget = static_cast<int>(n);
  return options;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Takes "--render [VIEW.exr]" (or "--render=VIEW.exr") out of `args`, which
// parseArguments cannot do: its value is optional. Returns "" for DIR/view.exr.
std::optional<std::string> takeRender(std::span<const std::string> args,
                                      std::vector<std::string>& rest) {
  std::optional<std::string> render;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool flag = arg == "--render", valued = arg.rfind("--render=", 0) == 0;
    if (arg == "--") {
      rest.insert(rest.end(), args.begin() + static_cast<std::ptrdiff_t>(i), args.end());
      break;
    }
    if (!flag && !valued) {
      rest.push_back(arg);
      continue;
    }
    if (render) usage("option '--render' given twice");
    render = valued ? arg.substr(9) : "";
    const auto isExr = [](const std::string& a) {
      return a.size() > 4 && a.compare(a.size() - 4, 4, ".exr") == 0;
    };
    if (flag && i + 1 < args.size() && isExr(args[i + 1])) render = args[++i];
    if (valued && render->empty()) usage("option '--render' needs a non-empty value");
  }
  return render;
}

// The output files of one solve.
struct SolveFiles {
  std::string dir, field, report;
  const std::optional<std::string>& render;
  const ViewFiles& view;
};

// `--method elements`: the uniform element-meshing baseline
// (pipeline/element_solve.h), everything read and checked but the output
// directory; `phases.read` so far.
int solveWithElements(const Arguments& arguments, const Scene& scene, const SolveFiles& files,
                      Verbosity verbosity, std::optional<int> threads, Phases phases,
                      std::chrono::steady_clock::time_point readStart) {
  if (!scene.calculationSurfaces.empty())
    throw InputError(scene.path, scene.calculationSurfaces[0].place,
                     "calculation surfaces are not solved by --method elements (yet); solve "
                     "with the structured method");
  for (const char* structuredOnly : {"tolerance", "budget", "events", "zones", "clusters"})
    if (arguments.value(structuredOnly))
      usage("--" + std::string(structuredOnly) +
            " does not apply to --method elements (a uniform mesh of --element-size H; no "
            "error bound)");
  ElementSolveOptions options;
  const std::optional<std::string> size = arguments.value("element-size");
  if (!size) usage("--method elements needs --element-size H, the elements' longest edge in m");
  options.elementSize = numberOption("solve", "element-size", *size);
  if (!(options.elementSize >= 1e-3 && options.elementSize <= 1e3))
    usage("--element-size: must be from 0.001 to 1000 m, got " + *size);
  const bool unoccluded = arguments.flag("unoccluded");
  const bool blocking = !unoccluded && !isConvexEnclosure(scene);
  const std::optional<std::string> rule = arguments.value("element-visibility");
  if (rule && *rule != "rays" && *rule != "exact")
    usage("--element-visibility: expected rays or exact, got '" + *rule + "'");
  if (rule && unoccluded) usage("--element-visibility does not apply with --unoccluded");
  using Rule = ElementDirectOptions::Visibility;
  options.direct.visibility = !blocking                  ? Rule::kNone
                              : rule && *rule == "exact" ? Rule::kBackprojection
                                                         : Rule::kRays;
  options.interreflection = !arguments.flag("no-interreflection");
  if (!options.interreflection && arguments.flag("interreflection"))
    usage("--interreflection and --no-interreflection contradict each other");
  if (const auto value = arguments.value("unshot")) {
    if (!options.interreflection) usage("--unshot does not apply with --no-interreflection");
    options.radiosity.tolerance = numberOption("solve", "unshot", *value);
    if (!(options.radiosity.tolerance > 0 && options.radiosity.tolerance < 1))
      usage("--unshot: must be in (0, 1), got " + *value);
  }
  if (unoccluded) options.radiosity.visibility = std::make_shared<UnoccludedVisibility>();
  const std::vector<Receiver> receivers = receiversOf(scene);
  phases.read = secondsSince(readStart);
  printPhase(verbosity, "isolux solve", "read", phases.read);

  makeOutputDirectory(files.dir);
  AtomicFile report(files.report);
  auto start = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threadLimit;
  if (threads) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, *threads);
  const ElementSolve solved = solveElements(scene, receivers, options);
  printPhase(verbosity, "isolux solve", "direct", solved.directSeconds);
  if (solved.indirect)
    printPhase(verbosity, "isolux solve", "interreflection", solved.indirect->seconds);
  phases.solve = secondsSince(start);
  printPhase(verbosity, "isolux solve", "solve", phases.solve);
  throwIfCancelled();

  start = std::chrono::steady_clock::now();
  static const FaceReconstruction kNoField{};  // the triangles carry the field
  std::vector<FieldSurface> surfaces;
  surfaces.reserve(receivers.size());
  const bool reflected = solved.indirect && !solved.indirect->skipped;
  for (std::size_t k = 0; k < receivers.size(); ++k) {
    const Receiver& r = receivers[k];
    std::function<Rgb(const Vec3d&)> indirect;
    if (reflected)
      indirect = [&field = solved.indirect->fields[k]](const Vec3d& p) {
        return field.channelsAt(p);
      };
    surfaces.push_back({r.id, r.name, luminance(r.reflectance), r.outer, kNoField, nullptr,
                        r.reflectance, r.holes, &solved.triangles[k], indirect});
  }
  writeFieldVtu(files.field, surfaces, irradianceUnit(scene.units));
  // No events in this method: a file left by an earlier solve would not
  // belong to this field.
  std::error_code ignored;
  std::filesystem::remove(std::filesystem::path(files.dir) / "discontinuities.vtp", ignored);
  phases.write = secondsSince(start);
  printPhase(verbosity, "isolux solve", "write", phases.write);

  const char* visibility = options.direct.visibility == Rule::kRays             ? "rays"
                           : options.direct.visibility == Rule::kBackprojection ? "exact"
                                                                                : "none needed";
  Json json = elementReportJson(scene, options, receivers, solved, phases, visibility);
  json["interreflection"] =
      interreflectionJson(solved.indirect ? &*solved.indirect : nullptr, options.elementSize);
  json["peak_memory_bytes"] = peakMemoryBytes();
  report.write(json.dump(2) + "\n");
  report.commit();
  std::printf(
      "isolux solve: %zu surface%s, %zu elements, %llu evaluations in %.3g s; wrote %s and %s\n",
      receivers.size(), receivers.size() == 1 ? "" : "s", solved.mesh.elements.size(),
      json["totals"]["evaluations"]["value"].get<unsigned long long>(), phases.solve,
      files.field.c_str(), files.report.c_str());
  if (files.render) {
    const ViewSummary rendered = renderFieldFile(scene, files.field, *scene.camera, files.view);
    std::printf("isolux solve: rendered %dx%d in %.3g s; wrote %s and %s\n", rendered.width,
                rendered.height, rendered.seconds, files.view.exr.c_str(), files.view.png->c_str());
  }
  return 0;
}

}  // namespace

int runSolve(std::span<const std::string> args) {
  std::vector<std::string> rest;
  const std::optional<std::string> render = takeRender(args, rest);
  const Arguments arguments = parseArguments(rest, kOptions, "solve");
  if (arguments.help) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (arguments.positional.size() != 1) {
    usage("expected one SCENE.json, got " + std::to_string(arguments.positional.size()) +
          " arguments (see 'isolux solve --help')");
  }
  const std::optional<std::string> outDir = arguments.value("out");
  if (!outDir) usage("missing --out DIR, the output directory (see 'isolux solve --help')");
  const Verbosity verbosity = verbosityOf(arguments, "solve");
  // N copies under mpirun would each solve the whole scene into one DIR.
  const LauncherEnvironment launcher = launcherEnvironment();
  if (launcher.size.value_or(1) > 1) {
    if (launcher.rank.value_or(0) != 0) return 2;  // rank 0 says why, once
    usage("started by an MPI launcher as " + std::to_string(*launcher.size) +
          " processes, each of which would solve the whole scene: run one process (many scenes: "
          "'isolux batch --mpi')");
  }
  enableCancellation();
  const std::string& scenePath = arguments.positional[0];
  const std::string fieldPath = (std::filesystem::path(*outDir) / "field.vtu").string();
  const std::string reportPath = (std::filesystem::path(*outDir) / "report.json").string();
  const std::string calculationJsonPath =
      (std::filesystem::path(*outDir) / "calculation.json").string();
  const std::string calculationCsvPath =
      (std::filesystem::path(*outDir) / "calculation.csv").string();

  // Read and validate everything before touching the output directory.
  Phases phases;
  auto start = std::chrono::steady_clock::now();
  const std::string sceneInputs[] = {scenePath};
  checkNotAnInput(fieldPath, sceneInputs);
  checkNotAnInput(reportPath, sceneInputs);
  const Scene scene = readScene(scenePath);
  refuseLuminaires(scene, "solve");
  // The included models are inputs too.
  std::vector<std::string> modelFiles;
  for (const SceneObject& object : scene.objects)
    modelFiles.push_back(object.file);
  checkNotAnInput(fieldPath, modelFiles);
  checkNotAnInput(reportPath, modelFiles);
  for (const std::string& path : {calculationJsonPath, calculationCsvPath}) {
    checkNotAnInput(path, sceneInputs);
    checkNotAnInput(path, modelFiles);
  }
  ViewFiles view{(std::filesystem::path(*outDir) / "view.exr").string(),
                 (std::filesystem::path(*outDir) / "view.png").string()};
  if (render) {
    if (!scene.camera) usage("--render: the scene has no \"camera\" (docs/scene-format.md)");
    if (!render->empty()) view.exr = *render;
    const std::string ours[] = {fieldPath, reportPath};
    for (const std::string& path : {view.exr, *view.png}) {
      checkNotAnInput(path, sceneInputs);
      checkNotAnInput(path, modelFiles);
      checkNotAnInput(path, ours);
    }
  }
  std::optional<int> threads = scene.settings.threads;
  if (const auto value = arguments.value("threads")) {
    const long long n = integerOption("solve", "threads", *value);
    if (n < 1 || n > 1024) usage("--threads: must be from 1 to 1024, got " + *value);
    threads = static_cast<int>(n);
  }
  if (arguments.value("method") == std::optional<std::string>("elements")) {
    return solveWithElements(arguments, scene, {*outDir, fieldPath, reportPath, render, view},
                             verbosity, threads, phases, start);
  }
  if (arguments.value("element-visibility"))
    usage("--element-visibility applies only to --method elements");
  SceneSolveOptions options;
  options.direct = parseOptions(arguments, scene.settings);
  // Visibility when something may block light and the user did not say
  // otherwise.
  options.visibility = !arguments.flag("unoccluded");
  if (options.visibility && options.direct.method != DirectOptions::kStructured &&
      !isConvexEnclosure(scene)) {
    usage("--method " + std::string(methodName(options.direct.method)) +
          ": the uniform baselines solve unshadowed scenes only (the scene is not a convex "
          "enclosure); pass --unoccluded to assert nothing blocks the light");
  }
  // Interreflection unless turned off; solveIndirect skips it when every
  // reflectance is zero.
  options.interreflection = !arguments.flag("no-interreflection");
  if (!options.interreflection && arguments.flag("interreflection"))
    usage("--interreflection and --no-interreflection contradict each other");
  if (const auto value = arguments.value("element-size")) {
    if (!options.interreflection) usage("--element-size does not apply with --no-interreflection");
    options.elementSize = numberOption("solve", "element-size", *value);
    if (!(*options.elementSize >= 1e-3 && *options.elementSize <= 1e3))
      usage("--element-size: must be from 0.001 to 1000 m, got " + *value);
  }
  if (const auto value = arguments.value("unshot")) {
    if (!options.interreflection) usage("--unshot does not apply with --no-interreflection");
    options.unshot = numberOption("solve", "unshot", *value);
    if (!(options.unshot > 0 && options.unshot < 1))
      usage("--unshot: must be in (0, 1), got " + *value);
  }
  if (const auto value = arguments.value("clusters")) {
    if (!options.interreflection) usage("--clusters does not apply with --no-interreflection");
    options.clusters.opening = numberOption("solve", "clusters", *value);
    if (!(options.clusters.opening >= 0 && options.clusters.opening <= 0.5))
      usage("--clusters: must be from 0 to 0.5, got " + *value);
  }
  if (const auto value = arguments.value("events")) {
    if (*value == "all") {
      options.events.interiorEvents = true;
    } else if (*value != "extremal") {
      usage("--events: expected all or extremal, got '" + *value + "'");
    }
  }
  if (const auto value = arguments.value("zones")) {
    if (*value != "auto" && *value != "one")
      usage("--zones: expected auto or one, got '" + *value + "'");
    options.zones = *value == "auto";
  }
  // Receivers are checked (a disc that does not emit cannot receive), and
  // the calculation surfaces' grids made, before anything is written. The
  // calculation surfaces are solved as receivers that block nothing, after
  // the scene's own.
  std::vector<Receiver> receivers = receiversOf(scene);
  const std::size_t sceneReceivers = receivers.size();
  const std::vector<CalculationGrid> grids = calculationGrids(scene);
  for (Receiver& r : calculationReceivers(scene))
    receivers.push_back(std::move(r));
  phases.read = secondsSince(start);
  printPhase(verbosity, "isolux solve", "read", phases.read);

  // The report's temporary first, so that an unwritable directory fails
  // before the computation.
  makeOutputDirectory(*outDir);
  AtomicFile report(reportPath);
  std::optional<AtomicFile> calculationJsonFile, calculationCsvFile;
  if (!grids.empty()) {
    calculationJsonFile.emplace(calculationJsonPath);
    calculationCsvFile.emplace(calculationCsvPath);
  }

  start = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threadLimit;
  if (threads) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, *threads);
  // One bar per stage, each opened as the stage starts.
  std::optional<Progress> progress;
  std::string stage;
  std::mutex progressMutex;
  options.progress = [&](const char* name, std::size_t done, std::size_t total) {
    const std::lock_guard<std::mutex> lock(progressMutex);
    if (stage != name) {
      progress.reset();
      stage = name;
      const std::string unit =
          stage == "interreflection" ? "interreflection (shots, then the final gather)" : stage;
      progress.emplace("isolux solve", unit, std::max<std::size_t>(total, 1), verbosity);
    }
    progress->update(done);
  };
  const SceneSolution solution = solveScene(scene, std::move(receivers), options);
  progress.reset();
  for (const SolvedZone& z : solution.solved)
    if (z.indirect) printPhase(verbosity, "isolux solve", "interreflection", z.indirect->seconds);
  phases.solve = secondsSince(start);
  printPhase(verbosity, "isolux solve", "solve", phases.solve);
  throwIfCancelled();  // a request during the last surfaces: still nothing written

  start = std::chrono::steady_clock::now();
  const std::vector<SurfaceSolution>& solved = solution.direct;
  const std::optional<SolveShadows>& shadows = solution.shadows;
  std::vector<FieldSurface> surfaces;
  surfaces.reserve(sceneReceivers);
  // The scene's own receivers: the calculation surfaces are in
  // calculation.json and .csv only.
  for (std::size_t k = 0; k < sceneReceivers; ++k) {
    const Receiver& r = solution.receivers[k];
    const TriangleMesh* triangles = shadows && shadows->meshes[k] ? &*shadows->meshes[k] : nullptr;
    std::function<Rgb(const Vec3d&)> reflected;
    if (const IndirectField* field = solution.reflected[k])
      reflected = [field](const Vec3d& p) { return field->channelsAt(p); };
    surfaces.push_back({r.id, r.name, luminance(r.reflectance), r.outer, solved[k].field,
                        &solved[k].channels, r.reflectance, r.holes, triangles, reflected});
  }
  writeFieldVtu(fieldPath, surfaces, irradianceUnit(scene.units));
  // The events of this solve, or none: a file left by an earlier solve of
  // another scene in this directory would not belong to this field.
  const std::string linesPath = (std::filesystem::path(*outDir) / "discontinuities.vtp").string();
  std::vector<DiscontinuityLine> lines;
  if (shadows)
    for (const DiscontinuityLine& line : shadows->lines)
      if (line.surface < static_cast<int>(scene.surfaces.size())) lines.push_back(line);
  if (!lines.empty()) {
    writeDiscontinuitiesVtp(linesPath, lines);
  } else {
    std::error_code ignored;
    std::filesystem::remove(linesPath, ignored);
  }
  // The calculation surfaces, or none: files of an earlier solve would not
  // belong to this one.
  std::vector<CalculationResult> calculation;
  std::vector<std::string> plans;
  if (!grids.empty()) {
    calculation = calculationResults(scene, solution, sceneReceivers, grids,
                                     options.direct.method == DirectOptions::kStructured);
    for (std::size_t c = 0; c < calculation.size(); ++c) {
      plans.push_back("calculation-" + std::to_string(c) + ".png");
      const PlanSize size = planSize(calculation[c].grid);
      const std::vector<double> raster =
          receiverRaster(solution, sceneReceivers + c, calculation[c].grid.frame,
                         scene.calculationSurfaces[c].polygon, size.width, size.height);
      writeCalculationPlan((std::filesystem::path(*outDir) / plans.back()).string(), calculation[c],
                           scene.calculationSurfaces[c].polygon, raster,
                           irradianceUnit(scene.units));
    }
    calculationJsonFile->write(
        calculationJson(calculation, irradianceUnit(scene.units), plans).dump(2) + "\n");
    calculationCsvFile->write(calculationCsv(calculation));
  } else {
    std::error_code ignored;
    std::filesystem::remove(calculationJsonPath, ignored);
    std::filesystem::remove(calculationCsvPath, ignored);
  }
  // Plans of an earlier solve that this one did not write (it may have
  // fewer calculation surfaces, or none).
  {
    std::error_code ignored;
    std::vector<std::filesystem::path> stale;
    for (const auto& entry : std::filesystem::directory_iterator(*outDir, ignored)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("calculation-", 0) == 0 && name.size() > 16 &&
          name.compare(name.size() - 4, 4, ".png") == 0 &&
          std::find(plans.begin(), plans.end(), name) == plans.end())
        stale.push_back(entry.path());
    }
    for (const std::filesystem::path& path : stale)
      std::filesystem::remove(path, ignored);
  }
  phases.write = secondsSince(start);
  printPhase(verbosity, "isolux solve", "write", phases.write);

  Json json = reportJson(scene, options.direct, solution.receivers, solved, solution.emitters,
                         phases, shadows ? &*shadows : nullptr);
  json["direct_tolerance"] = options.direct.method == DirectOptions::kStructured
                                 ? Json(solution.directTolerance)
                                 : Json(nullptr);
  json["interreflection"] = interreflectionJson(solution, options.interreflection);
  json["zones"] = zonesJson(solution);
  json["peak_memory_bytes"] = peakMemoryBytes();
  report.write(json.dump(2) + "\n");
  report.commit();
  std::printf(
      "isolux solve: %zu surface%s, %llu cells, %llu evaluations in %.3g s; wrote %s and %s\n",
      solved.size(), solved.size() == 1 ? "" : "s",
      json["totals"]["cells"].get<unsigned long long>(),
      json["totals"]["evaluations"]["value"].get<unsigned long long>() +
          json["totals"]["evaluations"]["derivative"].get<unsigned long long>(),
      phases.solve, fieldPath.c_str(), reportPath.c_str());
  if (!grids.empty()) {
    calculationJsonFile->commit();
    calculationCsvFile->commit();
    std::printf("isolux solve: %zu calculation surface%s; wrote %s and %s\n", grids.size(),
                grids.size() == 1 ? "" : "s", calculationJsonPath.c_str(),
                calculationCsvPath.c_str());
  }
  if (render) {
    const ViewSummary rendered = renderFieldFile(scene, fieldPath, *scene.camera, view);
    std::printf("isolux solve: rendered %dx%d in %.3g s; wrote %s and %s\n", rendered.width,
                rendered.height, rendered.seconds, view.exr.c_str(), view.png->c_str());
  }
  return 0;
}

}  // namespace isolux
