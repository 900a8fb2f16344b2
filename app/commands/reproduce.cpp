// `isolux reproduce --out DIR [...]`: the seed's Table 1 (Sec. 6) on our
// suites of scenes (data/reproduce/suiteK/configNN.json, written by
// scripts/make_reproduce_scenes.py): on each configuration's receiver, the
// structured reconstruction against uniform bilinear, uniform biquadratic
// and radiosity-gradient baselines at equal cost (sampling/
// face_comparison.h), written as DIR/table1.md and DIR/table1.json
// (app/reproduce_tables.h); with --images, colour plates of the first,
// middle and last configuration of each suite (app/reproduce_images.h);
// with --animation, the frame-consistency experiment (app/
// reproduce_animation.h). See docs/cli.md.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/output.h"
#include "app/reproduce_animation.h"
#include "app/reproduce_images.h"
#include "app/reproduce_tables.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/option_values.h"
#include "io/scene.h"
#include "io/solve_options.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux reproduce --out DIR [--data DATA_DIR] [--tolerance 0.05]
                        [--suites 1,2,3,4,5] [--configs N] [--raster 512]
                        [--images] [--animation [--frames 60]] [--quiet]

The seed's Table 1: on each configuration of each suite, the percentage of
the receiver's pixels off by more than 10% for uniform bilinear cells and
for the structured method given the same number of evaluations, with each
suite's average, standard deviation and Lin/Struct ratio; and the max and
RMS relative errors of every method (uniform biquadratic and the radiosity
gradient too).

  --out DIR         the output directory, created if needed. Writes
                    DIR/table1.md and DIR/table1.json, each atomically.
  --data DATA_DIR   the suites' scenes, DATA_DIR/suiteK/configNN.json;
                    default data/reproduce, relative to the current
                    directory (run from the source tree, or give --data)
  --tolerance TOL   the structured method's relative error, in (0, 1);
                    default 0.05
  --suites LIST     the suites, from 1 to 5, comma separated, each once;
                    default 1,2,3,4,5
  --configs N       the first N configurations of each suite, 1 to 15;
                    default 15
  --raster N        pixels per side of the error raster, 8 to 4096;
                    default 512
  --images          also write images of the first, middle and last
                    configuration of each suite into DIR/images: exact,
                    structured, linear, error_structured, error_linear and
                    samples, each as .exr (data) and .png (false colour)
  --animation       also run the frame-consistency experiment: a source
                    moving across a floor, reconstructed frame by frame;
                    writes DIR/animation/animation.json, strip.png,
                    frame_NNN.vtu (structured) and structured.pvd
  --frames N        the animation's frames, 2 to 1000; default 60
                    (needs --animation)
  --quiet           print only the output paths, not a line per suite
  -h, --help        show this help

Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {
    {"out", true},    {"data", true},    {"tolerance", true},  {"suites", true}, {"configs", true},
    {"raster", true}, {"images", false}, {"animation", false}, {"frames", true}, {"quiet", false}};

constexpr int kSuites = 5, kConfigurations = 15;
constexpr int kMinRaster = 8, kMaxRaster = 4096;
// frame_NNN.vtu: three digits.
constexpr int kMinFrames = 2, kMaxFrames = 1000;

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("reproduce: " + problem);
}

struct Request {
  std::string out, data = "data/reproduce";
  double tolerance = 0.05;
  std::vector<int> suites = {1, 2, 3, 4, 5};
  int configurations = kConfigurations;
  int raster = 512;
  bool images = false;
  bool animation = false;
  int frames = 60;
  bool quiet = false;
};

// "1,3": suite numbers in the order given, each from 1 to 5, each once.
std::vector<int> parseSuites(const std::string& text) {
  std::vector<int> suites;
  std::set<int> seen;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    const long long suite = integerOption("reproduce", "suites", item);
    if (suite < 1 || suite > kSuites)
      usage("--suites: unknown suite " + item + " (the suites are 1 to 5)");
    if (!seen.insert(static_cast<int>(suite)).second)
      usage("--suites: suite " + item + " given twice");
    suites.push_back(static_cast<int>(suite));
    if (comma == std::string::npos) return suites;
    start = comma + 1;
  }
}

Request parseRequest(const Arguments& arguments) {
  if (!arguments.positional.empty()) {
    usage("unexpected argument '" + arguments.positional[0] + "' (see 'isolux reproduce --help')");
  }
  Request r;
  const std::optional<std::string> out = arguments.value("out");
  if (!out) usage("missing --out DIR, the output directory (see 'isolux reproduce --help')");
  r.out = *out;
  if (const auto data = arguments.value("data")) r.data = *data;
  if (const auto tolerance = arguments.value("tolerance")) {
    r.tolerance = numberOption("reproduce", "tolerance", *tolerance);
    if (!solve_options::validTolerance(r.tolerance))
      usage("--tolerance: must be " + std::string(solve_options::kToleranceRule) + ", got " +
            *tolerance);
  }
  if (const auto suites = arguments.value("suites")) r.suites = parseSuites(*suites);
  if (const auto configs = arguments.value("configs")) {
    const long long n = integerOption("reproduce", "configs", *configs);
    if (n < 1 || n > kConfigurations)
      usage("--configs: must be from 1 to 15 (configurations per suite), got " + *configs);
    r.configurations = static_cast<int>(n);
  }
  if (const auto raster = arguments.value("raster")) {
    const long long n = integerOption("reproduce", "raster", *raster);
    if (n < kMinRaster || n > kMaxRaster) {
      usage("--raster: must be from " + std::to_string(kMinRaster) + " to " +
            std::to_string(kMaxRaster) + " pixels per side, got " + *raster);
    }
    r.raster = static_cast<int>(n);
  }
  r.images = arguments.flag("images");
  r.animation = arguments.flag("animation");
  if (const auto frames = arguments.value("frames")) {
    if (!r.animation) usage("--frames: needs --animation");
    const long long n = integerOption("reproduce", "frames", *frames);
    if (n < kMinFrames || n > kMaxFrames) {
      usage("--frames: must be from " + std::to_string(kMinFrames) + " to " +
            std::to_string(kMaxFrames) + ", got " + *frames);
    }
    r.frames = static_cast<int>(n);
  }
  r.quiet = arguments.flag("quiet");
  return r;
}

std::string scenePath(const std::string& data, int suite, int config) {
  char name[32];
  std::snprintf(name, sizeof name, "config%02d.json", config);
  return (std::filesystem::path(data) / ("suite" + std::to_string(suite)) / name).string();
}

// A configuration: its emitters (the sources) and its one receiver, a
// non-emitting polygon.
struct Configuration {
  std::string path;
  std::vector<Emitter> emitters;
  std::vector<Vec3d> receiver;
};

Configuration readConfiguration(const std::string& path) {
  const Scene scene = readScene(path);
  Configuration c{path, scene.emitters(), {}};
  if (c.emitters.empty()) throw InputError(path, "", "has no emitting surface (the source)");
  int receivers = 0;
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const Surface& s = scene.surfaces[i];
    if (s.isEmitter()) continue;
    if (s.disc)
      throw InputError(path, surfacePlace(s, i), "is a disc: the receiver must be a polygon");
    c.receiver = s.vertices;
    ++receivers;
  }
  if (receivers != 1) {
    throw InputError(path, "",
                     "has " + std::to_string(receivers) +
                         " non-emitting surfaces: a configuration has exactly one, the receiver");
  }
  return c;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runReproduce(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "reproduce");
  if (printedHelp(arguments, kHelp)) return 0;
  const Request request = parseRequest(arguments);
  const std::string markdownPath = (std::filesystem::path(request.out) / "table1.md").string();
  const std::string jsonPath = (std::filesystem::path(request.out) / "table1.json").string();

  // Read every scene before touching the output directory.
  std::error_code ec;
  if (!std::filesystem::is_directory(request.data, ec)) {
    throw InputError(request.data, "",
                     "is not a directory of suites (the default, data/reproduce, is relative to "
                     "the current directory: run from the source tree or give --data DATA_DIR)");
  }
  std::vector<std::vector<Configuration>> suites;
  std::vector<std::string> inputs;
  for (int suite : request.suites) {
    std::vector<Configuration>& configurations = suites.emplace_back();
    for (int k = 1; k <= request.configurations; ++k) {
      configurations.push_back(readConfiguration(scenePath(request.data, suite, k)));
      inputs.push_back(configurations.back().path);
    }
  }
  checkNotAnInput(markdownPath, inputs);
  checkNotAnInput(jsonPath, inputs);

  // Both temporaries first, so that an unwritable directory fails before
  // the computation.
  makeOutputDirectory(request.out);
  AtomicFile markdown(markdownPath), json(jsonPath);
  const std::string imageDirectory = (std::filesystem::path(request.out) / "images").string();
  if (request.images) makeOutputDirectory(imageDirectory);
  const std::string animationDirectory =
      (std::filesystem::path(request.out) / "animation").string();
  if (request.animation) makeOutputDirectory(animationDirectory);
  const std::vector<int> imageConfigs = imageConfigurations(request.configurations);
  std::size_t images = 0;

  // Every configuration, suite by suite.
  LineOptions options;
  options.tolerance = request.tolerance;
  ReproducedTable table{request.tolerance, request.raster, {}};
  for (std::size_t i = 0; i < suites.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    ReproducedSuite& suite = table.suites.emplace_back();
    suite.suite = request.suites[i];
    for (std::size_t k = 0; k < suites[i].size(); ++k) {
      const Configuration& c = suites[i][k];
      suite.configurations.push_back(
          {static_cast<int>(k) + 1, c.path,
           compareOnFace(c.emitters, c.receiver, options, request.raster)});
      const int config = static_cast<int>(k) + 1;
      if (request.images && std::ranges::find(imageConfigs, config) != imageConfigs.end()) {
        images += writeConfigurationImages(imageDirectory, suite.suite, config, c.emitters,
                                           c.receiver, options, request.raster)
                      .size();
      }
    }
    if (!request.quiet) {
      const SuiteSummary s = summarize(suite);
      std::printf(
          "isolux reproduce: suite %d, %zu configuration%s: >10%% pixels Linear %.2f, Struct "
          "%.2f, Lin/Struct %s (%.3g s)\n",
          suite.suite, suite.configurations.size(), suite.configurations.size() == 1 ? "" : "s",
          s.linearMean, s.structuredMean, ratioText(s).c_str(), secondsSince(start));
    }
  }

  // The animation (seed Sec. 6's frame consistency), before the tables are
  // committed, so that its failure leaves no table behind.
  std::optional<AnimationSummary> animation;
  if (request.animation) {
    const auto start = std::chrono::steady_clock::now();
    animation = writeAnimation(animationDirectory, options, request.raster, request.frames);
    if (!request.quiet) {
      const AnimationSummary& a = *animation;
      std::printf(
          "isolux reproduce: animation, %d frames: temporal error Struct %.4g, Linear %.4g; max "
          "relative Struct %.4g, Linear %.4g; peak position (m) Struct %.3g, Linear %.3g (%.3g "
          "s)\n",
          request.frames, a.structured.temporalError, a.linear.temporalError,
          a.structured.maxRelative, a.linear.maxRelative, a.structured.peakPositionError,
          a.linear.peakPositionError, secondsSince(start));
    }
  }

  markdown.write(table1Markdown(table));
  json.write(table1Json(table));
  markdown.commit();
  json.commit();
  if (request.images)
    std::printf("isolux reproduce: wrote %zu images in %s\n", images, imageDirectory.c_str());
  if (animation) {
    std::printf("isolux reproduce: wrote %zu animation files in %s\n", animation->paths.size(),
                animationDirectory.c_str());
  }
  std::printf("isolux reproduce: wrote %s and %s\n", markdownPath.c_str(), jsonPath.c_str());
  return 0;
}

}  // namespace isolux
