// A scene's calculation surfaces (io/scene_parts.h, docs/scene-format.md).
#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/polygon.h"
#include "io/scene_parts.h"

namespace isolux::scene_parts {

using json_input::JsonObject;
using nlohmann::json;

namespace {

// At most this many grid cells over a surface's bounding square.
constexpr double kMaxCells = 4e6;

// The polygon: [x, y] points in plan on the plane through (0, 0, height)
// with the given normal, or [x, y, z] points as they are (then no height).
std::vector<Vec3d> readPolygon(const JsonObject& object, const Vec3d& normal) {
  const json& list = object.required("polygon");
  if (!list.is_array() || list.size() < 3)
    object.fail("polygon must be an array of at least 3 points [x, y] (or [x, y, z]), not " +
                (list.is_array() ? "one of " + std::to_string(list.size())
                                 : json_input::describeType(list)));
  const std::size_t dimension = list[0].is_array() ? list[0].size() : 0;
  if (dimension != 2 && dimension != 3)
    object.fail("polygon[0] must be a point [x, y] or [x, y, z]");
  const bool plan = dimension == 2;
  if (plan && !object.has("height"))
    object.fail("polygon of [x, y] points needs \"height\", the plane's height in m");
  if (!plan && object.has("height"))
    object.fail("height applies only to a polygon of [x, y] points (this one has [x, y, z])");
  if (plan && !(std::abs(normal.z) > 1e-9))
    object.fail(
        "a vertical calculation surface (normal with no z part) needs its polygon as "
        "[x, y, z] points");
  const double height = plan ? object.number("height") : 0;
  std::vector<Vec3d> raw;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string name = "polygon[" + std::to_string(k) + "]";
    const json& point = list[k];
    if (!point.is_array() || point.size() != dimension)
      object.fail(name + " must be a point of " + std::to_string(dimension) +
                  " numbers, like polygon[0]");
    Vec3d p;
    p.x = json_input::toNumber(point[0], object.file(), object.place(), name + "[0]");
    p.y = json_input::toNumber(point[1], object.file(), object.place(), name + "[1]");
    // In plan: the plane n . (p - (0, 0, height)) = 0 solved for z.
    p.z = plan ? height - (normal.x * p.x + normal.y * p.y) / normal.z
               : json_input::toNumber(point[2], object.file(), object.place(), name + "[2]");
    raw.push_back(p);
  }
  std::vector<Vec3d> polygon = withoutRepeatedVertices(raw);
  if (const PolygonCheck check = checkPolygon(polygon); !check)
    object.fail("polygon " + check.detail);
  // Facing the normal, whichever way the points run.
  const Vec3d own = normalize(newellNormal(polygon));
  if (std::abs(std::abs(dot(own, normal)) - 1) > 1e-6)
    object.fail("normal is not perpendicular to the polygon's plane");
  if (dot(own, normal) < 0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

// "requirements": {"E_avg": 500, "E_min": 300, "U0": 0.6}, any of them.
CalculationRequirements readRequirements(const JsonObject& surface) {
  const JsonObject object(surface.required("requirements"), surface.file(), surface.place(),
                          {"E_avg", "E_min", "U0"}, "requirements.");
  CalculationRequirements r;
  for (const auto& [key, value] :
       {std::pair{"E_avg", &r.averageAtLeast}, std::pair{"E_min", &r.minimumAtLeast}}) {
    if (!object.has(key)) continue;
    const double v = object.number(key);
    if (!(v > 0))
      object.fail(object.keyName(key) + " must be positive (in the scene's unit), not " +
                  shortest(v));
    *value = v;
  }
  if (object.has("U0")) {
    const double u0 = object.number("U0");
    if (!(u0 > 0 && u0 <= 1))
      object.fail(object.keyName("U0") + " must be in (0, 1] (E_min / E_avg), not " + shortest(u0));
    r.uniformityAtLeast = u0;
  }
  if (!r.averageAtLeast && !r.minimumAtLeast && !r.uniformityAtLeast)
    object.fail("requirements must give at least one of E_avg, E_min, U0");
  return r;
}

CalculationSurface readCalculationSurface(const json& value, const std::string& file,
                                          std::size_t index) {
  const std::string at = "calculation_surfaces[" + std::to_string(index) + "]";
  // Named by its name when it has one, so that every later message does.
  CalculationSurface surface;
  surface.place = at;
  if (value.is_object() && value.contains("name") && value["name"].is_string() &&
      !value["name"].get<std::string>().empty())
    surface.place = "calculation surface '" + value["name"].get<std::string>() + "' (" + at + ")";
  const JsonObject object(value, file, surface.place,
                          {"name", "polygon", "height", "normal", "spacing", "requirements"});
  surface.name = object.string("name");
  if (surface.name.empty()) object.fail("name must not be empty");
  surface.normal = Vec3d{0, 0, 1};
  if (object.has("normal")) {
    const Vec3d normal = object.vec3("normal");
    const double scale = maxAbsComponent(normal);
    if (!(scale > 0)) object.fail("normal must not be zero");
    surface.normal = normalize(normal / scale);
  }
  surface.polygon = readPolygon(object, surface.normal);
  if (object.has("spacing") && !object.at("spacing").is_null()) {
    const double spacing = object.number("spacing");
    if (!(spacing > 0))
      object.fail("spacing must be positive (m) or null, not " + shortest(spacing));
    const double cells = std::pow(polygonDiameter(surface.polygon) / spacing + 1, 2);
    if (cells > kMaxCells)
      object.fail("spacing " + shortest(spacing) + " m gives more than " + shortest(kMaxCells) +
                  " grid cells; use a larger one");
    surface.spacing = spacing;
  }
  if (object.has("requirements")) surface.requirements = readRequirements(object);
  return surface;
}

}  // namespace

std::vector<CalculationSurface> readCalculationSurfaces(const JsonObject& top) {
  const json& list = top.required("calculation_surfaces");
  if (!list.is_array())
    top.fail("calculation_surfaces must be an array, not " + json_input::describeType(list));
  std::vector<CalculationSurface> out;
  std::map<std::string, std::size_t> indexByName;
  for (std::size_t i = 0; i < list.size(); ++i) {
    CalculationSurface surface = readCalculationSurface(list[i], top.file(), i);
    const auto [it, inserted] = indexByName.emplace(surface.name, i);
    if (!inserted)
      throw InputError(
          top.file(), surface.place,
          "duplicate name (also calculation_surfaces[" + std::to_string(it->second) + "])");
    out.push_back(std::move(surface));
  }
  return out;
}

}  // namespace isolux::scene_parts
