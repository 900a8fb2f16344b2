// The public facade (include/isolux/isolux.h) over pipeline/ and io/: each
// call is the code path of the command it mirrors, so that the library and
// `isolux` give the same numbers. The internal errors (InputError,
// UsageError, Cancelled) become api::Error with the same message.
#include "isolux/isolux.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "core/cancellation.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/discontinuities_vtp.h"
#include "io/field_vtk.h"
#include "io/scene.h"
#include "pipeline/occlusion.h"
#include "pipeline/scene_solve.h"
#include "pipeline/solve_files.h"
#include "pipeline/solve_report.h"
#include "pipeline/solve_request.h"

#ifndef ISOLUX_VERSION
#error "ISOLUX_VERSION must be defined by the build"
#endif

namespace isolux::api {

struct Scene::Impl {
  isolux::Scene scene;
};

struct Field::Impl {
  std::shared_ptr<const Scene::Impl> scene;  // the solution points into it
  SceneSolveOptions options;
  std::vector<double> isoluxLevels;
  SolveReceivers receivers;
  SceneSolution solution;
  std::optional<FieldGrid> grid;
  std::vector<double> cellBounds;  // per cell of the grid, its error_bound
  Phases phases;
};

namespace {

// Runs `body`, turning isolux's errors into api::Error.
template <class Body>
auto translated(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Cancelled& e) {
    throw Error(Error::Kind::kCancelled, e.what());
  } catch (const InputError& e) {
    throw Error(Error::Kind::kInput, e.what());
  } catch (const UsageError& e) {
    throw Error(Error::Kind::kUsage, e.what());
  }
}

Vec3d vec(const Vec3& v) {
  return {v[0], v[1], v[2]};
}
Vec3 vec(const Vec3d& v) {
  return {v.x, v.y, v.z};
}

std::vector<Vec3d> points(std::span<const Vec3> in, const char* what) {
  std::vector<Vec3d> out;
  out.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    for (double x : in[i])
      if (!std::isfinite(x))
        throw InputError("", std::string(what) + "[" + std::to_string(i) + "]", "is not finite");
    out.push_back(vec(in[i]));
  }
  return out;
}

std::vector<Vec3d> unitNormals(std::span<const Vec3> in, std::size_t count) {
  if (in.size() != count)
    throw UsageError("normals: " + std::to_string(in.size()) + " normals for " +
                     std::to_string(count) + " points");
  std::vector<Vec3d> out = points(in, "normals");
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double n = length(out[i]);
    if (!(n > 0)) throw InputError("", "normals[" + std::to_string(i) + "]", "is zero");
    out[i] = out[i] / n;
  }
  return out;
}

// The shortest text that reads back as exactly `x`.
std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04x", c);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string rgbJson(const Rgb& c, const std::string& place) {
  for (double x : c)
    if (!std::isfinite(x)) throw InputError("<memory>", place, "is not finite");
  // Appended, not concatenated: GCC 12 warns falsely (-Wrestrict) about
  // "[" + std::string.
  std::string out = "[";
  out += number(c[0]);
  out += ", ";
  out += number(c[1]);
  out += ", ";
  out += number(c[2]);
  out += "]";
  return out;
}

// The scene file that `polygons` describe, for parseScene: the same
// validation and messages as a file.
std::string sceneText(std::span<const Polygon> polygons, Units units) {
  std::string text = "{\"isolux\": 2, \"units\": ";
  text += units == Units::kPhotometric ? "\"photometric\"" : "\"radiometric\"";
  text += ", \"surfaces\": [";
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const Polygon& p = polygons[k];
    const std::string place = "surfaces[" + std::to_string(k) + "]";
    if (k) text += ", ";
    text += "{";
    if (!p.name.empty()) text += "\"name\": " + jsonString(p.name) + ", ";
    text += "\"vertices\": [";
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
      if (i) text += ", ";
      text += rgbJson(p.vertices[i], place + ": vertices[" + std::to_string(i) + "]");
    }
    text += "], \"emission\": " + rgbJson(p.emission, place + ": emission");
    text += ", \"reflectance\": " + rgbJson(p.reflectance, place + ": reflectance") + "}";
  }
  return text + "]}";
}

std::vector<Receiver> receiversOfScene(const isolux::Scene& scene) {
  std::vector<Receiver> out;
  for (const isolux::Receiver& r : receiversOf(scene))
    out.push_back({r.id, r.name});
  return out;
}

Mesh meshOf(const FieldFile& file, std::optional<int> surface) {
  Mesh mesh;
  std::vector<long long> renumbered(file.points.size(), -1);
  const bool colour = file.irradianceRgb.size() == file.points.size();
  for (const FieldFile::Cell& c : file.cells) {
    if (surface && c.surfaceId != *surface) continue;
    Mesh::Cell cell{c.type, {}, c.surfaceId, c.inside != 0, c.errorBound, c.region, c.emitter};
    for (long long node : c.nodes) {
      long long& index = renumbered[static_cast<std::size_t>(node)];
      if (index < 0) {
        const std::size_t p = static_cast<std::size_t>(node);
        index = static_cast<long long>(mesh.points.size());
        mesh.points.push_back(vec(file.points[p]));
        mesh.irradiance.push_back(file.irradiance[p]);
        const isolux::Rgb e =
            colour ? file.irradianceRgb[p]
                   : isolux::Rgb{file.irradiance[p], file.irradiance[p], file.irradiance[p]};
        mesh.irradianceRgb.push_back({e.r, e.g, e.b});
      }
      cell.nodes.push_back(index);
    }
    mesh.cells.push_back(std::move(cell));
  }
  return mesh;
}

}  // namespace

const char* version() {
  return ISOLUX_VERSION;
}

Scene Scene::read(const std::string& path) {
  return translated([&] {
    auto impl = std::make_shared<Impl>();
    impl->scene = readScene(path);
    return Scene(std::move(impl));
  });
}

Scene Scene::fromPolygons(std::span<const Polygon> polygons, Units units) {
  return translated([&] {
    auto impl = std::make_shared<Impl>();
    impl->scene = parseScene(sceneText(polygons, units), "<memory>");
    return Scene(std::move(impl));
  });
}

std::size_t Scene::surfaces() const {
  return impl_->scene.surfaces.size();
}
std::size_t Scene::emitters() const {
  return impl_->scene.emitters().size();
}
Units Scene::units() const {
  return impl_->scene.units == isolux::Units::kPhotometric ? Units::kPhotometric
                                                           : Units::kRadiometric;
}
const std::string& Scene::path() const {
  return impl_->scene.path;
}
std::vector<Receiver> Scene::receivers() const {
  return translated([&] { return receiversOfScene(impl_->scene); });
}

std::vector<double> irradiance(const Scene& scene, std::span<const Vec3> positions,
                               std::span<const Vec3> normals, const IrradianceOptions& options) {
  return translated([&] {
    const std::vector<Vec3d> p = points(positions, "points");
    const std::vector<Vec3d> n = unitNormals(normals, p.size());
    if (!(options.tolerance > 0 && options.tolerance < 1))
      throw UsageError("irradiance: tolerance: must be in (0, 1) (0.001 is 0.1%), got " +
                       number(options.tolerance));
    if (!(options.floor >= 0))
      throw UsageError("irradiance: floor: must be >= 0 (lx), got " + number(options.floor));
    const isolux::Scene& s = scene.impl().scene;
    const PointIrradiance e =
        pointIrradiance(s, p, n, options.unoccluded, options.tolerance, options.floor);
    if (e.unbounded)
      throw InputError("", "points[" + std::to_string(e.unbounded->point) + "]",
                       "the light of " + s.luminaires[e.unbounded->luminaire].place + " (" +
                           s.path + ") is not bounded within tolerance " +
                           number(options.tolerance) + " after " +
                           std::to_string(e.unbounded->cells) + " cells of its opening");
    return e.values;
  });
}

namespace {

// The mean over planes about each axis (`mean` given the scene, the points
// and the unit axes), after the command's refusal of luminaires.
template <typename Mean>
std::vector<CylindricalValue> aboutAxes(const Scene& scene, std::span<const Vec3> positions,
                                        std::span<const Vec3> axes, const char* what,
                                        const Mean& mean) {
  return translated([&] {
    const std::vector<Vec3d> p = points(positions, "points");
    const std::vector<Vec3d> a = unitNormals(axes, p.size());
    const isolux::Scene& s = scene.impl().scene;
    if (!s.luminaires.empty())
      throw InputError(s.path, s.luminaires.front().place,
                       std::string("luminaires are not included in the ") + what + " yet");
    std::vector<CylindricalValue> out;
    for (const CylindricalIrradiance& e : mean(s, p, a))
      out.push_back({e.value, e.estimatedError});
    return out;
  });
}

}  // namespace

std::vector<CylindricalValue> cylindricalIrradiance(const Scene& scene,
                                                    std::span<const Vec3> positions,
                                                    std::span<const Vec3> axes,
                                                    const IrradianceOptions& options) {
  return aboutAxes(scene, positions, axes, "cylindrical irradiance",
                   [&](const isolux::Scene& s, std::span<const Vec3d> p, std::span<const Vec3d> a) {
                     return isolux::cylindricalIrradiance(s, p, a, options.unoccluded);
                   });
}

std::vector<CylindricalValue> semiCylindricalIrradiance(const Scene& scene,
                                                        std::span<const Vec3> positions,
                                                        std::span<const Vec3> axes,
                                                        const Vec3& facing,
                                                        const IrradianceOptions& options) {
  const Vec3d f{facing[0], facing[1], facing[2]};
  return aboutAxes(scene, positions, axes, "semi-cylindrical irradiance",
                   [&](const isolux::Scene& s, std::span<const Vec3d> p, std::span<const Vec3d> a) {
                     for (std::size_t i = 0; i < a.size(); ++i)
                       if (!semiCylinderFacing(a[i], f))
                         throw InputError("<memory>", "point " + std::to_string(i + 1),
                                          "the axis is parallel to the facing direction, which "
                                          "must lie across it");
                     return isolux::semiCylindricalIrradiance(s, p, a, f, options.unoccluded);
                   });
}

Field solve(const Scene& scene, const SolveOptions& options) {
  return translated([&] {
    const isolux::Scene& s = scene.impl().scene;
    SolveRequest request;
    request.method = options.method;
    if (options.tolerance) request.tolerance = number(*options.tolerance);
    if (options.budget) request.budget = std::to_string(*options.budget);
    if (options.threads) request.threads = std::to_string(*options.threads);
    if (options.elementSize) request.elementSize = number(*options.elementSize);
    if (options.unshot) request.unshot = number(*options.unshot);
    if (options.clusters) request.clusters = number(*options.clusters);
    request.events = options.events;
    request.zones = options.zones;
    if (!options.isoluxLevels.empty()) {
      std::string levels;
      for (double level : options.isoluxLevels) {
        if (!levels.empty()) levels += ",";
        levels += number(level);
      }
      request.isoluxLevels = levels;
    }
    request.unoccluded = options.unoccluded;
    request.interreflection = options.interreflection;
    SolvePlan plan = solvePlan(request, s);
    if (!s.luminaires.empty())
      throw InputError(s.path, s.luminaires.front().place,
                       "luminaires are not solved yet (`isolux irradiance` evaluates them at "
                       "points, `isolux reference` path-traces them)");

    auto impl = std::make_shared<Field::Impl>();
    impl->scene = std::shared_ptr<const Scene::Impl>(scene.impl_);
    impl->options = plan.options;
    impl->isoluxLevels = plan.isoluxLevels;
    const auto start = std::chrono::steady_clock::now();
    impl->receivers = solveReceivers(s);
    const int threads = plan.threads.value_or(tbb::task_arena::automatic);
    tbb::task_arena arena(threads);
    arena.execute([&] {
      impl->solution = solveScene(s, impl->receivers.receivers, impl->options);
      throwIfCancelled();
      impl->grid.emplace(fieldSurfaces(impl->solution, impl->receivers.own),
                         irradianceUnit(s.units));
      for (const FieldFile::Cell& cell : impl->grid->contents().cells)
        impl->cellBounds.push_back(cell.errorBound);
    });
    impl->phases.solve =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return Field(std::move(impl));
  });
}

namespace {

// A field query's points and (optional) normals, checked and normalized.
struct Query {
  Query(std::span<const Vec3> positions, std::span<const Vec3> normalsIn)
      : points(isolux::api::points(positions, "points")),
        normals(normalsIn.empty() ? std::vector<Vec3d>{} : unitNormals(normalsIn, points.size())) {}
  std::vector<Vec3d> points, normals;
};

}  // namespace

std::vector<double> Field::probe(std::span<const Vec3> positions,
                                 std::span<const Vec3> normals) const {
  return translated([&] {
    const Query q(positions, normals);
    return impl_->grid->probe(q.points, q.normals);
  });
}

std::vector<Rgb> Field::probeRgb(std::span<const Vec3> positions,
                                 std::span<const Vec3> normals) const {
  return translated([&] {
    const Query q(positions, normals);
    std::vector<Rgb> out;
    for (const isolux::Rgb& c : impl_->grid->probeRgb(q.points, q.normals))
      out.push_back({c.r, c.g, c.b});
    return out;
  });
}

std::vector<Sample> Field::sample(std::span<const Vec3> positions,
                                  std::span<const Vec3> normals) const {
  return translated([&] {
    const Query q(positions, normals);
    std::vector<long long> cells;
    const std::vector<double> values = impl_->grid->probe(q.points, q.normals, &cells);
    std::vector<Sample> out(values.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].value = values[i];
      out[i].cell = cells[i];
      out[i].bound = cells[i] < 0 ? std::numeric_limits<double>::quiet_NaN()
                                  : impl_->cellBounds[static_cast<std::size_t>(cells[i])];
    }
    return out;
  });
}

Mesh Field::mesh() const {
  return meshOf(impl_->grid->contents(), std::nullopt);
}

Mesh Field::mesh(int surface) const {
  return meshOf(impl_->grid->contents(), surface);
}

std::vector<Event> Field::events() const {
  std::vector<Event> out;
  const isolux::Scene& scene = impl_->scene->scene;
  if (!impl_->solution.shadows) return out;
  for (const DiscontinuityLine& line : impl_->solution.shadows->lines)
    if (line.surface < static_cast<int>(scene.surfaces.size()))
      out.push_back({vec(line.a), vec(line.b), static_cast<Event::Type>(line.eventType),
                     line.extremal, line.emitter, line.surface});
  return out;
}

std::vector<Event> Field::events(int surface) const {
  std::vector<Event> out = events();
  std::erase_if(out, [surface](const Event& e) { return e.surface != surface; });
  return out;
}

std::vector<Receiver> Field::receivers() const {
  std::vector<Receiver> out;
  for (std::size_t k = 0; k < impl_->receivers.own; ++k)
    out.push_back({impl_->solution.receivers[k].id, impl_->solution.receivers[k].name});
  return out;
}

std::string Field::report() const {
  return sceneReportJson(impl_->scene->scene, impl_->options, impl_->solution, impl_->phases)
             .dump(2) +
         "\n";
}

void Field::write(const std::string& directory) const {
  translated([&] {
    const isolux::Scene& scene = impl_->scene->scene;
    SolveFiles files(directory, !impl_->receivers.grids.empty());
    const auto start = std::chrono::steady_clock::now();
    files.writeFields(scene, impl_->solution, impl_->receivers,
                      impl_->options.direct.method == DirectOptions::kStructured, &*impl_->grid,
                      impl_->isoluxLevels);
    Phases phases = impl_->phases;
    phases.write = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    files.commit(sceneReportJson(scene, impl_->options, impl_->solution, phases).dump(2) + "\n");
  });
}

void cancel() {
  requestCancellation();
}

void resetCancel() {
  resetCancellation();
}

}  // namespace isolux::api
