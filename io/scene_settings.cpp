// A scene's camera and settings (io/scene_parts.h, docs/scene-format.md).
#include <charconv>
#include <cmath>

#include "core/error.h"
#include "io/scene_parts.h"
#include "io/solve_options.h"

namespace isolux::scene_parts {

using json_input::JsonObject;
using nlohmann::json;

std::string shortest(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string shortest(const Rgb& c) {
  if (isGrey(c)) return shortest(c.r);
  std::string out = "[";
  out += shortest(c.r);
  out += ", ";
  out += shortest(c.g);
  out += ", ";
  out += shortest(c.b);
  return out + "]";
}

namespace {

constexpr int kMaxResolution = 16384;  // pixels per side

// An integer in [least, most] under `key`.
long long integerIn(const JsonObject& object, std::string_view key, long long least,
                    long long most) {
  const json& v = object.required(key);
  if (!v.is_number_integer() || v.get<long long>() < least || v.get<long long>() > most) {
    object.fail(object.keyName(key) + " must be an integer from " + std::to_string(least) + " to " +
                std::to_string(most) + ", not " +
                (v.is_number() ? v.dump() : json_input::describeType(v)));
  }
  return v.get<long long>();
}

}  // namespace

Camera readCamera(const JsonObject& top) {
  const JsonObject object(top.required("camera"), top.file(), "camera",
                          {"position", "look_at", "up", "vertical_fov", "resolution"});
  Camera camera;
  camera.position = object.vec3("position");
  camera.lookAt = object.vec3("look_at");
  camera.up = object.has("up") ? object.vec3("up") : Vec3d{0, 0, 1};
  const Vec3d view = camera.lookAt - camera.position;
  const double viewScale = maxAbsComponent(view), upScale = maxAbsComponent(camera.up);
  if (!(viewScale > 0)) object.fail("look_at must differ from position (no view direction)");
  if (!(upScale > 0)) object.fail("up must not be zero");
  // Scaled first so that neither tiny nor huge coordinates over- or underflow.
  const Vec3d d = normalize(view / viewScale), u = normalize(camera.up / upScale);
  if (length(cross(d, u)) < 1e-6)
    object.fail("up must not be parallel to the view direction (look_at - position)");
  camera.verticalFovDegrees = object.number("vertical_fov");
  if (!(camera.verticalFovDegrees > 0 && camera.verticalFovDegrees < 180))
    object.fail("vertical_fov must be in (0, 180) degrees, not " +
                shortest(camera.verticalFovDegrees));
  const json& resolution = object.required("resolution");
  if (!resolution.is_array() || resolution.size() != 2)
    object.fail("resolution must be [width, height] in pixels, not " +
                (resolution.is_array() ? "an array of " + std::to_string(resolution.size())
                                       : json_input::describeType(resolution)));
  int size[2];
  for (std::size_t k = 0; k < 2; ++k) {
    const json& v = resolution[k];
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kMaxResolution)
      object.fail("resolution[" + std::to_string(k) + "] must be an integer from 1 to " +
                  std::to_string(kMaxResolution) + " pixels, not " +
                  (v.is_number() ? v.dump() : json_input::describeType(v)));
    size[k] = static_cast<int>(v.get<long long>());
  }
  camera.width = size[0];
  camera.height = size[1];
  return camera;
}

SceneSettings readSettings(const JsonObject& top) {
  const JsonObject object(top.required("settings"), top.file(), "settings",
                          {"tolerance", "method", "budget", "threads"});
  SceneSettings settings;
  if (object.has("tolerance")) {
    const double tolerance = object.number("tolerance");
    if (!solve_options::validTolerance(tolerance))
      object.fail("tolerance must be " + std::string(solve_options::kToleranceRule) + ", not " +
                  shortest(tolerance));
    settings.tolerance = tolerance;
  }
  if (object.has("method")) {
    const std::string method = object.string("method");
    if (!solve_options::method(method))
      object.fail("method must be one of " + std::string(solve_options::kMethods) + ", not \"" +
                  method + "\"");
    settings.method = method;
  }
  // A budget below a uniform method's least is refused where the method is
  // known: by the solve, which merges these settings with its options.
  if (object.has("budget"))
    settings.budget =
        integerIn(object, "budget", solve_options::leastBudget(DirectOptions::kUniformLinear),
                  solve_options::kMaxBudget);
  if (object.has("threads"))
    settings.threads =
        static_cast<int>(integerIn(object, "threads", 1, solve_options::kMaxThreads));
  return settings;
}

}  // namespace isolux::scene_parts
