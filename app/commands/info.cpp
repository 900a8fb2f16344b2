// `isolux info SCENE.json [--json]`: reads and validates a scene (and the OBJ
// and MTL files it includes) and summarizes it without solving. See
// docs/cli.md.
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "core/polygon.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "pipeline/calculation.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux info SCENE.json [--json]

Reads and validates a scene and the OBJ and MTL files it includes, and
summarizes it without solving: surfaces, emitters, receivers after merging
(coplanar faces of one OBJ object and material form one region), area,
total emitted power per channel (pi L A for the Lambertian emitters),
bounding box, camera, settings, the calculation surfaces and their
EN 12464-1 grids, and the warnings of the reading (triangulated or
dropped OBJ faces).

  SCENE.json   the scene (see docs/scene-format.md)
  --json       print the summary as JSON (docs/cli.md gives its keys)
  -h, --help   show this help

Exit status: 0 for a valid scene, 2 for bad input or usage.
)";

constexpr OptionSpec kOptions[] = {{"json", false}};

using Json = nlohmann::ordered_json;

Json rgbJson(const Rgb& c) {
  return Json::array({c.r, c.g, c.b});
}
Json vecJson(const Vec3d& v) {
  return Json::array({v.x, v.y, v.z});
}

double surfaceArea(const Surface& s) {
  return s.disc ? std::numbers::pi * s.disc->radius * s.disc->radius : polygonArea(s.vertices);
}

// The summary as JSON; the text form is printed from it, so the two agree.
Json summary(const Scene& scene) {
  std::size_t emitters = 0, discs = 0;
  double emitterArea = 0, receiverArea = 0;
  Rgb power;
  Vec3d lo = Vec3d{1, 1, 1} * std::numeric_limits<double>::infinity(), hi = lo * -1.0;
  auto grow = [&](const Vec3d& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  };
  for (const Surface& s : scene.surfaces) {
    for (const Vec3d& p : s.vertices)
      grow(p);
    if (s.disc) {
      // The disc's extent along each axis: r sqrt(1 - n_k^2).
      for (int k = 0; k < 3; ++k) {
        Vec3d e;
        e[k] = s.disc->radius * std::sqrt(std::max(0.0, 1 - s.disc->normal[k] * s.disc->normal[k]));
        grow(s.disc->center + e);
        grow(s.disc->center - e);
      }
      ++discs;
    }
    if (s.isEmitter()) {
      ++emitters;
      const double a = surfaceArea(s);
      emitterArea += a;
      // A Lambertian emitter of radiance L and area A emits pi L A.
      power = power + s.emission * (std::numbers::pi * a);
    }
  }
  Json out;
  out["scene"] = scene.path;
  out["version"] = scene.version;
  out["units"] = scene.units == Units::kPhotometric ? "photometric" : "radiometric";
  out["surfaces"] = scene.surfaces.size();
  out["discs"] = discs;
  out["objects"] = scene.objects.size();
  out["emitters"] = emitters;
  out["emitter_area"] = emitterArea;
  out["emitted_power"] = rgbJson(power);
  out["emitted_power_unit"] = scene.units == Units::kPhotometric ? "lm" : "W";
  Json receivers = Json::array();
  if (scene.hasNonEmitters()) {
    for (const Receiver& r : receiversOf(scene)) {
      receiverArea += r.area();
      receivers.push_back({{"id", r.id},
                           {"name", r.name},
                           {"faces", r.faces.size()},
                           {"holes", r.holes.size()},
                           {"area", r.area()},
                           {"reflectance", rgbJson(r.reflectance)}});
    }
  }
  out["receiver_area"] = receiverArea;
  out["receivers"] = std::move(receivers);
  out["bounding_box"] =
      scene.surfaces.empty() ? Json(nullptr) : Json{{"min", vecJson(lo)}, {"max", vecJson(hi)}};
  if (scene.camera) {
    const Camera& c = *scene.camera;
    out["camera"] = {{"position", vecJson(c.position)},
                     {"look_at", vecJson(c.lookAt)},
                     {"up", vecJson(c.up)},
                     {"vertical_fov", c.verticalFovDegrees},
                     {"resolution", {c.width, c.height}}};
  } else {
    out["camera"] = nullptr;
  }
  Json settings = Json::object();
  const SceneSettings& s = scene.settings;
  if (s.method) settings["method"] = *s.method;
  if (s.tolerance) settings["tolerance"] = *s.tolerance;
  if (s.budget) settings["budget"] = *s.budget;
  if (s.threads) settings["threads"] = *s.threads;
  out["settings"] = std::move(settings);
  // Luminaires: placement, opening and the table's flux (sampling/photometry.h)
  // times multiplier and light loss factor.
  Json luminaires = Json::array();
  for (const SceneLuminaire& l : scene.luminaires) {
    const char* shapes[] = {"point", "rectangle", "disc"};
    luminaires.push_back({{"name", l.name},
                          {"photometry", l.photometryPath},
                          {"position", vecJson(l.position)},
                          {"aim", vecJson(l.aim)},
                          {"spin_degrees", l.spinDegrees},
                          {"opening", shapes[static_cast<int>(l.opening.shape)]},
                          {"opening_size", {l.opening.length, l.opening.width}},
                          {"lumens", l.distribution->lumens() * l.multiplier * l.lightLossFactor}});
  }
  out["luminaires"] = std::move(luminaires);
  // The calculation surfaces and their grids (refused as solve refuses
  // them: too many cells, no point inside).
  Json calculation = Json::array();
  const std::vector<CalculationGrid> grids = calculationGrids(scene);
  for (std::size_t c = 0; c < grids.size(); ++c) {
    const CalculationSurface& cs = scene.calculationSurfaces[c];
    calculation.push_back({{"name", cs.name},
                           {"area", polygonArea(cs.polygon)},
                           {"normal", vecJson(cs.normal)},
                           {"spacing", grids[c].spacing},
                           {"cells", {grids[c].cellsU, grids[c].cellsV}},
                           {"points", grids[c].points.size()}});
  }
  out["calculation_surfaces"] = std::move(calculation);
  out["warnings"] = scene.warnings;
  out["dropped_faces"] = scene.droppedFaces;
  return out;
}

std::string triple(const Json& a) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", a[0].get<double>(), a[1].get<double>(),
                a[2].get<double>());
  return buffer;
}

void printText(const Json& j) {
  std::printf("scene %s (format %d, %s)\n", j["scene"].get<std::string>().c_str(),
              j["version"].get<int>(), j["units"].get<std::string>().c_str());
  std::printf("surfaces: %zu (%zu discs), from %zu OBJ objects\n", j["surfaces"].get<std::size_t>(),
              j["discs"].get<std::size_t>(), j["objects"].get<std::size_t>());
  std::printf("emitters: %zu, area %.6g m^2, emitted power (r, g, b) %s %s\n",
              j["emitters"].get<std::size_t>(), j["emitter_area"].get<double>(),
              triple(j["emitted_power"]).c_str(),
              j["emitted_power_unit"].get<std::string>().c_str());
  std::printf("receivers: %zu, area %.6g m^2\n", j["receivers"].size(),
              j["receiver_area"].get<double>());
  for (const Json& r : j["receivers"]) {
    std::string name = "'";
    name += r["name"].get<std::string>();
    name += "'";
    std::printf("  %4d %-24s %5zu face%s %zu hole%s  %.6g m^2  reflectance %s\n",
                r["id"].get<int>(), name.c_str(), r["faces"].get<std::size_t>(),
                r["faces"].get<std::size_t>() == 1 ? " " : "s", r["holes"].get<std::size_t>(),
                r["holes"].get<std::size_t>() == 1 ? " " : "s", r["area"].get<double>(),
                triple(r["reflectance"]).c_str());
  }
  if (!j["bounding_box"].is_null())
    std::printf("bounding box: %s to %s m\n", triple(j["bounding_box"]["min"]).c_str(),
                triple(j["bounding_box"]["max"]).c_str());
  if (j["camera"].is_null()) {
    std::printf("camera: none\n");
  } else {
    const Json& c = j["camera"];
    std::printf("camera: at %s looking at %s, up %s, vertical fov %.6g deg, %d x %d pixels\n",
                triple(c["position"]).c_str(), triple(c["look_at"]).c_str(),
                triple(c["up"]).c_str(), c["vertical_fov"].get<double>(),
                c["resolution"][0].get<int>(), c["resolution"][1].get<int>());
  }
  std::printf("settings: %s\n", j["settings"].empty() ? "none" : j["settings"].dump().c_str());
  for (const Json& l : j["luminaires"])
    std::printf("luminaire '%s': %s, at %s aiming %s, %s opening, %.6g lm\n",
                l["name"].get<std::string>().c_str(), l["photometry"].get<std::string>().c_str(),
                triple(l["position"]).c_str(), triple(l["aim"]).c_str(),
                l["opening"].get<std::string>().c_str(), l["lumens"].get<double>());
  std::printf("calculation surfaces: %zu\n", j["calculation_surfaces"].size());
  for (const Json& c : j["calculation_surfaces"]) {
    std::string name = "'";
    name += c["name"].get<std::string>();
    name += "'";
    std::printf("  %-24s %.6g m^2  normal %s  grid %zu points (%d x %d cells, spacing %.4g m)\n",
                name.c_str(), c["area"].get<double>(), triple(c["normal"]).c_str(),
                c["points"].get<std::size_t>(), c["cells"][0].get<int>(), c["cells"][1].get<int>(),
                c["spacing"].get<double>());
  }
  std::printf("warnings: %zu (%zu degenerate faces dropped)\n", j["warnings"].size(),
              j["dropped_faces"].get<std::size_t>());
  for (const Json& w : j["warnings"])
    std::printf("  %s\n", w.get<std::string>().c_str());
}

}  // namespace

int runInfo(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "info");
  if (printedHelp(arguments, kHelp)) return 0;
  onePositional(arguments, "info", "SCENE.json");
  const Json j = summary(readScene(arguments.positional[0]));
  if (arguments.flag("json")) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    printText(j);
  }
  return 0;
}

}  // namespace isolux
