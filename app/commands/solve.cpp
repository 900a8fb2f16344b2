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
#include "app/commands/commands.h"
#include "app/launcher_environment.h"
#include "app/luminaires_pending.h"
#include "app/progress.h"
#include "core/cancellation.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/field_vtk.h"
#include "io/option_values.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "pipeline/element_solve.h"
#include "pipeline/occlusion.h"
#include "pipeline/render_view.h"
#include "pipeline/scene_solve.h"
#include "pipeline/shadows.h"
#include "pipeline/solve_files.h"
#include "pipeline/solve_report.h"
#include "pipeline/solve_request.h"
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
                    [--zones auto|one] [--isolux-levels V1,V2,...]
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
                    grid point) and a plan DIR/calculation-K.png of each;
                    DIR/isolux.vtp: the isolux lines (docs/outputs.md)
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
  --isolux-levels V1,V2,...
                    the levels of DIR/isolux.vtp's lines, in the scene's
                    unit (W/m^2 or lx): positive, increasing (default:
                    round values, multiples of 1, 2, 2.5 or 5 x 10^k, about
                    11 over the field's range)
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
                                   {"zones", true},
                                   {"isolux-levels", true}};

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("solve: " + problem);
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

// The output files of an element solve.
struct ElementFiles {
  std::string dir, field, report;
  const std::optional<std::string>& render;
  const ViewFiles& view;
};

// `--method elements`: the uniform element-meshing baseline
// (pipeline/element_solve.h), everything read and checked but the output
// directory; `phases.read` so far.
int solveWithElements(const ElementSolvePlan& plan, const Scene& scene, const ElementFiles& files,
                      Verbosity verbosity, Phases phases,
                      std::chrono::steady_clock::time_point readStart) {
  const ElementSolveOptions& options = plan.options;
  const std::vector<Receiver> receivers = receiversOf(scene);
  phases.read = secondsSince(readStart);
  printPhase(verbosity, "isolux solve", "read", phases.read);

  makeOutputDirectory(files.dir);
  AtomicFile report(files.report);
  auto start = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threadLimit;
  if (plan.threads)
    threadLimit.emplace(tbb::global_control::max_allowed_parallelism, *plan.threads);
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
  const FieldGrid grid(surfaces, irradianceUnit(scene.units));
  grid.write(files.field);
  writeIsoluxLines((std::filesystem::path(files.dir) / "isolux.vtp").string(), grid.contents(),
                   plan.isoluxLevels);
  // No events in this method: a file left by an earlier solve would not
  // belong to this field.
  std::error_code ignored;
  std::filesystem::remove(std::filesystem::path(files.dir) / "discontinuities.vtp", ignored);
  phases.write = secondsSince(start);
  printPhase(verbosity, "isolux solve", "write", phases.write);

  Json json = elementReportJson(scene, options, receivers, solved, phases, plan.visibilityName);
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

// The files `isolux solve` writes into DIR.
// The files of a solve, and the render's.
struct OutputPaths : SolvePaths {
  explicit OutputPaths(const std::string& directory)
      : SolvePaths(directory),
        view{(std::filesystem::path(directory) / "view.exr").string(),
             (std::filesystem::path(directory) / "view.png").string()} {}
  ViewFiles view;
};

// The scene, read and checked, none of its inputs (the scene file, the
// models it includes) among the outputs; with --render, its camera and the
// view's files (`paths.view`, VIEW.exr if given).
Scene readCheckedScene(const std::string& scenePath, const std::optional<std::string>& render,
                       OutputPaths& paths) {
  const std::string sceneInputs[] = {scenePath};
  checkNotAnInput(paths.field, sceneInputs);
  checkNotAnInput(paths.report, sceneInputs);
  Scene scene = readScene(scenePath);
  refuseLuminaires(scene, "solve");
  // The included models are inputs too.
  std::vector<std::string> modelFiles;
  for (const SceneObject& object : scene.objects)
    modelFiles.push_back(object.file);
  checkNotAnInput(paths.field, modelFiles);
  checkNotAnInput(paths.report, modelFiles);
  for (const std::string& path : {paths.calculationJson, paths.calculationCsv}) {
    checkNotAnInput(path, sceneInputs);
    checkNotAnInput(path, modelFiles);
  }
  if (render) {
    if (!scene.camera) usage("--render: the scene has no \"camera\" (docs/scene-format.md)");
    if (!render->empty()) paths.view.exr = *render;
    const std::string ours[] = {paths.field, paths.report};
    for (const std::string& path : {paths.view.exr, *paths.view.png}) {
      checkNotAnInput(path, sceneInputs);
      checkNotAnInput(path, modelFiles);
      checkNotAnInput(path, ours);
    }
  }
  return scene;
}

// solveScene with a progress bar per stage, each opened as the stage
// starts.
SceneSolution solveWithProgress(const Scene& scene, std::vector<Receiver> receivers,
                                SceneSolveOptions options, Verbosity verbosity) {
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
  SceneSolution solution = solveScene(scene, std::move(receivers), options);
  progress.reset();
  for (const SolvedZone& z : solution.solved)
    if (z.indirect) printPhase(verbosity, "isolux solve", "interreflection", z.indirect->seconds);
  return solution;
}

// The solve's options as the command line gives them, checked in one place
// (pipeline/solve_request.h) with the library's and the Python module's.
SolveRequest solveRequestOf(const Arguments& arguments) {
  SolveRequest request;
  request.method = arguments.value("method");
  request.tolerance = arguments.value("tolerance");
  request.budget = arguments.value("budget");
  request.threads = arguments.value("threads");
  request.elementSize = arguments.value("element-size");
  request.elementVisibility = arguments.value("element-visibility");
  request.unshot = arguments.value("unshot");
  request.clusters = arguments.value("clusters");
  request.events = arguments.value("events");
  request.zones = arguments.value("zones");
  request.isoluxLevels = arguments.value("isolux-levels");
  request.unoccluded = arguments.flag("unoccluded");
  request.interreflection = !arguments.flag("no-interreflection");
  if (!request.interreflection && arguments.flag("interreflection"))
    usage("--interreflection and --no-interreflection contradict each other");
  return request;
}

}  // namespace

// The stages: read and check everything (arguments, scene, options,
// receivers) before the output directory is touched, solve the scene
// (pipeline/scene_solve.h), write the field and the other files, then the
// report; see docs/architecture.md, "How a solve flows".
int runSolve(std::span<const std::string> args) {
  std::vector<std::string> rest;
  const std::optional<std::string> render = takeRender(args, rest);
  const Arguments arguments = parseArguments(rest, kOptions, "solve");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "solve", "SCENE.json");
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
  OutputPaths paths(*outDir);

  // Read and validate everything before touching the output directory.
  Phases phases;
  auto start = std::chrono::steady_clock::now();
  const Scene scene = readCheckedScene(arguments.positional[0], render, paths);
  const SolveRequest request = solveRequestOf(arguments);
  if (isElementSolve(request)) {
    return solveWithElements(elementSolvePlan(request, scene), scene,
                             {*outDir, paths.field, paths.report, render, paths.view}, verbosity,
                             phases, start);
  }
  const SolvePlan plan = solvePlan(request, scene);
  // Receivers are checked (a disc that does not emit cannot receive), and
  // the calculation surfaces' grids made, before anything is written. The
  // calculation surfaces are solved as receivers that block nothing, after
  // the scene's own.
  const SolveReceivers receivers = solveReceivers(scene);
  phases.read = secondsSince(start);
  printPhase(verbosity, "isolux solve", "read", phases.read);

  // The report's temporary first, so that an unwritable directory fails
  // before the computation.
  SolveFiles files(*outDir, !receivers.grids.empty());

  start = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> threadLimit;
  if (plan.threads)
    threadLimit.emplace(tbb::global_control::max_allowed_parallelism, *plan.threads);
  const SceneSolution solution =
      solveWithProgress(scene, receivers.receivers, plan.options, verbosity);
  phases.solve = secondsSince(start);
  printPhase(verbosity, "isolux solve", "solve", phases.solve);
  throwIfCancelled();  // a request during the last surfaces: still nothing written

  start = std::chrono::steady_clock::now();
  files.writeFields(scene, solution, receivers,
                    plan.options.direct.method == DirectOptions::kStructured, nullptr,
                    plan.isoluxLevels);
  phases.write = secondsSince(start);
  printPhase(verbosity, "isolux solve", "write", phases.write);
  printPhase(verbosity, "isolux solve", "isolux lines", files.isoluxSeconds());

  const Json json = sceneReportJson(scene, plan.options, solution, phases);
  files.commit(json.dump(2) + "\n");
  std::printf(
      "isolux solve: %zu surface%s, %llu cells, %llu evaluations in %.3g s; wrote %s and %s\n",
      solution.direct.size(), solution.direct.size() == 1 ? "" : "s",
      json["totals"]["cells"].get<unsigned long long>(),
      json["totals"]["evaluations"]["value"].get<unsigned long long>() +
          json["totals"]["evaluations"]["derivative"].get<unsigned long long>(),
      phases.solve, paths.field.c_str(), paths.report.c_str());
  if (!receivers.grids.empty()) {
    std::printf("isolux solve: %zu calculation surface%s; wrote %s and %s\n",
                receivers.grids.size(), receivers.grids.size() == 1 ? "" : "s",
                paths.calculationJson.c_str(), paths.calculationCsv.c_str());
  }
  if (render) {
    const ViewSummary rendered = renderFieldFile(scene, paths.field, *scene.camera, paths.view);
    std::printf("isolux solve: rendered %dx%d in %.3g s; wrote %s and %s\n", rendered.width,
                rendered.height, rendered.seconds, paths.view.exr.c_str(), paths.view.png->c_str());
  }
  return 0;
}

}  // namespace isolux
