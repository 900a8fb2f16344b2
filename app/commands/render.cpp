// `isolux render FIELD.vtu --scene SCENE.json --out VIEW.exr [...]`: a
// camera view of a solved scene, shaded from the stored reconstruction (or
// from the exact kernel with --exact), as OpenEXR with a PNG preview
// (pipeline/render_view.h). See docs/cli.md and docs/outputs.md.
#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/luminaires_pending.h"
#include "core/camera.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/field_lookup.h"
#include "io/field_vtk.h"
#include "io/image.h"
#include "io/option_values.h"
#include "io/scene.h"
#include "pipeline/occlusion.h"
#include "pipeline/render_view.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux render FIELD.vtu --scene SCENE.json --out VIEW.exr
                     [--camera PX,PY,PZ,LX,LY,LZ,UX,UY,UZ,FOV,W,H]
                     [--png VIEW.png] [--exposure X] [--exact] [--half]

A camera view of the scene that FIELD.vtu was solved from: one ray per
pixel centre; a receiver shows the radiance B/pi of its stored field
(B = radiosity), an emitter its radiance L, the background and back faces 0.

  FIELD.vtu        the field file ('isolux solve' DIR/field.vtu)
  --scene FILE     the scene it was solved from (its geometry and emitters)
  --out VIEW.exr   the OpenEXR image: channels R, G, B (radiance),
                   irradiance, surface_id (-1: no surface); written atomically
  --camera ...     position, look-at point, up vector (m), vertical field of
                   view (degrees, in (0, 180)), width and height (pixels):
                   12 numbers separated by commas. Required until scenes
                   carry a camera.
  --png VIEW.png   also a PNG preview: radiance x exposure, clamped to
                   [0, 1], sRGB-encoded (docs/outputs.md)
  --exposure X     the preview's exposure, > 0; default 1 / the brightest
                   receiver pixel's radiance
  --exact          shade every hit with the exact kernel instead of the
                   field (for comparison)
  --half           16-bit half floats in the OpenEXR (default: 32-bit)
  -h, --help       show this help

Exit status: 0 on success, 2 for bad input or usage (no output written),
1 for an internal error.
)";

constexpr OptionSpec kOptions[] = {{"scene", true}, {"out", true},      {"camera", true},
                                   {"png", true},   {"exposure", true}, {"exact", false},
                                   {"half", false}};

[[noreturn]] void usage(const std::string& problem) {
  throw UsageError("render: " + problem);
}

// "PX,PY,PZ,LX,LY,LZ,UX,UY,UZ,FOV,W,H".
Camera parseCamera(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ','))
    parts.push_back(part);
  if (parts.size() != 12 || text.empty() || text.back() == ',')
    usage("--camera: expected 12 numbers PX,PY,PZ,LX,LY,LZ,UX,UY,UZ,FOV,W,H, got '" + text + "'");
  double v[10];
  for (int k = 0; k < 10; ++k)
    v[k] = numberOption("render", "camera", parts[static_cast<std::size_t>(k)]);
  const long long w = integerOption("render", "camera", parts[10]);
  const long long h = integerOption("render", "camera", parts[11]);
  Camera c{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[9], 0, 0};
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    usage("--camera: needs a width and height of 1 to " + std::to_string(kMaxImageSide) +
          " pixels");
  c.width = static_cast<int>(w);
  c.height = static_cast<int>(h);
  if (const std::string problem = cameraProblem(c); !problem.empty())
    usage("--camera: the camera " + problem);
  return c;
}

// The scene's own camera ("camera" in the scene file); --camera overrides it.
std::optional<Camera> sceneCamera(const Scene& scene) {
  return scene.camera;
}

}  // namespace

// Declared in pipeline/render_view.h; defined here, with the command it serves,
// so that the render benchmark (which compiles render_view.cpp in) needs
// neither the occlusion code nor the image writers.
ViewSummary renderFieldFile(const Scene& scene, const std::string& fieldPath, const Camera& camera,
                            const ViewFiles& files) {
  const FieldFile field = readFieldVtu(fieldPath);
  const ViewGeometry geometry = viewGeometry(scene);
  checkFieldMatches(scene, geometry, field, fieldPath);
  const FieldLookup lookup(field, fieldPath);
  AtomicFile guard(files.exr);  // an unwritable destination fails before the work

  const auto start = std::chrono::steady_clock::now();
  const RayScene rays = geometry.rays();
  // The exact reference sees the same shadows as the solve.
  std::optional<DirectLight> light;
  std::vector<int> emitterSurfaces;
  if (files.exact && !isConvexEnclosure(scene))
    light.emplace(directLightOf(scene, &emitterSurfaces));
  const RenderedView view = withSceneErrors(scene, emitterSurfaces, [&] {
    return renderView(scene, geometry, rays, camera, &field, &lookup, files.exact,
                      light ? &*light : nullptr);
  });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<ImageChannel> channels = {{"R", view.red},
                                              {"G", view.green},
                                              {"B", view.blue},
                                              {"irradiance", view.irradiance},
                                              {"surface_id", view.surfaceId}};
  std::vector<std::uint8_t> rgb8;
  if (files.png) toneMap(view, files.exposure, rgb8);
  writeExr(files.exr, view.width, view.height, channels, files.half);
  if (files.png) writePng(*files.png, view.width, view.height, rgb8);
  return {view.width, view.height, seconds};
}

int runRender(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "render");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "render", "FIELD.vtu");
  const std::optional<std::string> scenePath = arguments.value("scene");
  if (!scenePath) usage("missing --scene SCENE.json, the scene the field was solved from");
  const std::optional<std::string> outPath = arguments.value("out");
  if (!outPath) usage("missing --out VIEW.exr (see 'isolux render --help')");
  const std::optional<std::string> pngPath = arguments.value("png");
  if (pngPath && *pngPath == *outPath) usage("--png and --out name the same file");
  double exposure = 0;
  if (const auto e = arguments.value("exposure")) {
    exposure = numberOption("render", "exposure", *e);
    if (!(exposure > 0)) usage("--exposure: must be > 0, got " + *e);
  }
  const bool exact = arguments.flag("exact");
  std::optional<Camera> camera;
  if (const auto c = arguments.value("camera")) camera = parseCamera(*c);

  // Read and validate everything before touching the outputs.
  const std::string& fieldPath = arguments.positional[0];
  const std::string inputs[] = {fieldPath, *scenePath};
  checkNotAnInput(*outPath, inputs);
  if (pngPath) checkNotAnInput(*pngPath, inputs);
  const Scene scene = readScene(*scenePath);
  refuseLuminaires(scene, "render");
  if (!camera) camera = sceneCamera(scene);
  if (!camera) usage("no camera: give --camera (see 'isolux render --help')");
  const ViewSummary view = renderFieldFile(
      scene, fieldPath, *camera, {*outPath, pngPath, exposure, arguments.flag("half"), exact});
  std::printf("isolux render: %dx%d %s in %.3g s; wrote %s%s%s\n", view.width, view.height,
              exact ? "exact" : "from the field", view.seconds, outPath->c_str(),
              pngPath ? " and " : "", pngPath ? pngPath->c_str() : "");
  return 0;
}

}  // namespace isolux
