// The batch manifest reader (io/manifest.h, docs/batch.md).
#include "io/manifest.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "core/error.h"
#include "io/json_input.h"
#include "io/json_position.h"
#include "io/read_file.h"
#include "io/solve_options.h"

namespace isolux {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kMaxFrames = 100000;
constexpr std::size_t kMaxNameLength = 100;

std::string shortest(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

using Path = std::vector<JsonStep>;

// A value of the document and the path that reaches it.
struct Node {
  const json& value;
  Path path;
  std::string name() const { return path.empty() ? "the manifest" : jsonPathName(path); }
};

// Reads values and raises errors at their line and column.
class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : text_(text), file_(file) {}
  const std::string& file() const { return file_; }

  // "line L, column C" of the value.
  std::string where(const Node& node) const {
    const std::optional<std::size_t> at = jsonValueOffset(text_, node.path);
    // lineColumn counts nlohmann's way: the offset just past the byte.
    return at ? json_input::lineColumn(text_, *at + 1) : "";
  }
  [[noreturn]] void fail(const Node& node, const std::string& what) const {
    throw InputError(file_, where(node), what);
  }

  Node child(const Node& parent, std::string_view key) const {
    Path path = parent.path;
    path.emplace_back(std::string(key));
    return {parent.value.at(std::string(key)), std::move(path)};
  }
  Node element(const Node& parent, std::size_t index) const {
    Path path = parent.path;
    path.emplace_back(index);
    return {parent.value.at(index), std::move(path)};
  }

  // An object whose keys are all allowed; the first unknown one is an error
  // at its value.
  void object(const Node& node, std::initializer_list<std::string_view> allowed) const {
    if (!node.value.is_object())
      fail(node, node.name() + " must be an object, not " + json_input::describeType(node.value));
    for (const auto& entry : node.value.items()) {
      bool known = false;
      std::string expected;
      for (std::string_view k : allowed) {
        known = known || k == entry.key();
        expected += (expected.empty() ? "" : ", ") + std::string(k);
      }
      if (!known) {
        fail(child(node, entry.key()), "unknown key \"" + entry.key() + "\" in " + node.name() +
                                           " (expected one of: " + expected + ")");
      }
    }
  }
  Node required(const Node& node, std::string_view key) const {
    if (!node.value.contains(key)) fail(node, node.name() + " needs \"" + std::string(key) + "\"");
    return child(node, key);
  }
  Node array(const Node& node) const {
    if (!node.value.is_array())
      fail(node, node.name() + " must be an array, not " + json_input::describeType(node.value));
    if (node.value.empty()) fail(node, node.name() + " must not be empty");
    return node;
  }
  std::string string(const Node& node) const {
    if (!node.value.is_string())
      fail(node, node.name() + " must be a string, not " + json_input::describeType(node.value));
    std::string s = node.value.get<std::string>();
    if (s.empty()) fail(node, node.name() + " must not be empty");
    return s;
  }
  double number(const Node& node) const {
    if (!node.value.is_number())
      fail(node, node.name() + " must be a number, not " + json_input::describeType(node.value));
    const double v = node.value.get<double>();
    if (!std::isfinite(v)) fail(node, node.name() + " must be finite");
    return v;
  }
  long long integer(const Node& node, long long least, long long most) const {
    if (!node.value.is_number_integer()) {
      fail(node,
           node.name() + " must be an integer, not " +
               (node.value.is_number() ? node.value.dump() : json_input::describeType(node.value)));
    }
    // Unsigned values beyond the signed range are out of range too.
    const bool huge = node.value.is_number_unsigned() &&
                      node.value.get<std::uint64_t>() > static_cast<std::uint64_t>(most);
    const long long v = huge ? most + 1 : node.value.get<long long>();
    if (v < least || v > most) {
      fail(node, node.name() + " must be in [" + std::to_string(least) + ", " +
                     std::to_string(most) + "], not " + node.value.dump());
    }
    return v;
  }
  bool boolean(const Node& node) const {
    if (!node.value.is_boolean())
      fail(node,
           node.name() + " must be true or false, not " + json_input::describeType(node.value));
    return node.value.get<bool>();
  }
  Vec3d vec3(const Node& node) const {
    if (!node.value.is_array() || node.value.size() != 3)
      fail(node, node.name() + " must be an array of 3 numbers [x, y, z]");
    Vec3d v;
    for (int i = 0; i < 3; ++i)
      v[i] = number(element(node, static_cast<std::size_t>(i)));
    return v;
  }

 private:
  std::string_view text_;
  const std::string& file_;
};

// Settings from a "solve" object, over `base` (the defaults): each key given
// replaces the default's. The rules are `isolux solve`'s
// (io/solve_options.h).
SolveSettings readSolve(const Reader& r, const Node& node, SolveSettings base) {
  r.object(node, {"method", "tolerance", "budget", "unoccluded"});
  if (node.value.contains("method")) {
    const Node method = r.child(node, "method");
    base.method = r.string(method);
    if (!solve_options::method(*base.method)) {
      r.fail(method, method.name() + " must be one of " + std::string(solve_options::kMethods) +
                         ", not \"" + *base.method + "\"");
    }
  }
  if (node.value.contains("tolerance")) {
    const Node tolerance = r.child(node, "tolerance");
    base.tolerance = r.number(tolerance);
    if (!solve_options::validTolerance(*base.tolerance)) {
      r.fail(tolerance, tolerance.name() + " must be " +
                            std::string(solve_options::kToleranceRule) + ", not " +
                            shortest(*base.tolerance));
    }
  }
  if (node.value.contains("budget")) {
    base.budget = r.integer(r.child(node, "budget"),
                            solve_options::leastBudget(DirectOptions::kUniformLinear),
                            solve_options::kMaxBudget);
  }
  if (node.value.contains("unoccluded")) base.unoccluded = r.boolean(r.child(node, "unoccluded"));
  return base;
}

// The rules tying the method to its parameters, as `isolux solve` applies
// them, where the manifest decides them: an item that names its method
// (here or in the defaults). Without one the method is the scene's
// settings' (or structured), which the solve checks, as it checks a
// uniform method's budget that the scene's settings may give.
void checkSolve(const Reader& r, const Node& item, const SolveSettings& s) {
  if (!s.method) return;
  solve_options::MethodParameters given;
  given.tolerance = s.tolerance.has_value();
  given.budget = s.budget.has_value();
  given.budgetValue = s.budget;
  given.budgetComplete = false;
  const auto quoted = [](std::string_view key) {
    std::string q(1, '"');  // (GCC 12 warns falsely of "\"" + a temporary string)
    q += key;
    return q + '"';
  };
  if (auto problem = solve_options::methodProblem(*solve_options::method(*s.method), given, quoted))
    r.fail(item, item.name() + " (with the defaults): " + *problem);
}

RigidKey readKey(const Reader& r, const Node& node, int frames) {
  r.object(node, {"frame", "translate", "rotate"});
  RigidKey key;
  key.frame = static_cast<int>(r.integer(r.required(node, "frame"), 0, frames - 1));
  if (node.value.contains("translate")) key.translation = r.vec3(r.child(node, "translate"));
  if (node.value.contains("rotate")) {
    const Node rotate = r.child(node, "rotate");
    r.object(rotate, {"axis", "degrees"});
    const Node axisNode = r.required(rotate, "axis");
    const Vec3d axis = r.vec3(axisNode);
    const double scale = maxAbsComponent(axis);
    if (!(scale > 0)) r.fail(axisNode, axisNode.name() + " must not be zero");
    key.axis = normalize(axis / scale);
    key.angle = r.number(r.required(rotate, "degrees")) * std::numbers::pi / 180;
  }
  return key;
}

Animation readAnimation(const Reader& r, const Node& node) {
  r.object(node, {"frames", "tracks"});
  Animation animation;
  animation.frames = static_cast<int>(r.integer(r.required(node, "frames"), 1, kMaxFrames));
  const Node tracks = r.array(r.required(node, "tracks"));
  std::set<std::string> moved;
  for (std::size_t t = 0; t < tracks.value.size(); ++t) {
    const Node trackNode = r.element(tracks, t);
    r.object(trackNode, {"surfaces", "pivot", "keys"});
    SurfaceTrack track;
    const Node surfaces = r.array(r.required(trackNode, "surfaces"));
    for (std::size_t k = 0; k < surfaces.value.size(); ++k) {
      const Node surface = r.element(surfaces, k);
      track.surfaces.push_back(r.string(surface));
      if (!moved.insert(track.surfaces.back()).second) {
        r.fail(surface, surface.name() + ": surface '" + track.surfaces.back() +
                            "' is moved by another track already");
      }
    }
    if (trackNode.value.contains("pivot")) track.pivot = r.vec3(r.child(trackNode, "pivot"));
    const Node keys = r.array(r.required(trackNode, "keys"));
    for (std::size_t k = 0; k < keys.value.size(); ++k) {
      const Node keyNode = r.element(keys, k);
      track.keys.push_back(readKey(r, keyNode, animation.frames));
      if (k > 0 && track.keys[k].frame <= track.keys[k - 1].frame)
        r.fail(keyNode, keyNode.name() + ": key frames must increase");
    }
    // A scene without one of the surfaces is reported here (io/animation.h).
    track.place = r.where(surfaces);
    animation.tracks.push_back(std::move(track));
  }
  return animation;
}

// A name that is safe as one folder name everywhere and cannot collide with
// batch's own files: letters, digits, '_', '-', '.', not starting with '.'
// (temporaries are hidden).
bool isFolderName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name[0] == '.') return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return name != "batch.json";
}

}  // namespace

std::vector<std::string> solveArguments(const SolveSettings& settings) {
  std::vector<std::string> out;
  if (settings.method) out.insert(out.end(), {"--method", *settings.method});
  if (settings.tolerance) out.insert(out.end(), {"--tolerance", shortest(*settings.tolerance)});
  if (settings.budget) out.insert(out.end(), {"--budget", std::to_string(*settings.budget)});
  if (settings.unoccluded) out.emplace_back("--unoccluded");
  return out;
}

Manifest parseManifest(std::string_view text, const std::string& path, bool checkScenesExist) {
  const json document = json_input::parse(text, path);
  const Reader r(text, path);
  const Node root{document, {}};
  if (!document.is_object())
    r.fail(root, "a manifest must be a JSON object, not " + json_input::describeType(document));
  if (!document.contains("isolux_batch")) {
    r.fail(root, "missing \"isolux_batch\": " + std::to_string(kManifestFormatVersion) +
                     " (the manifest format version); is this an isolux batch manifest?");
  }
  const Node version = r.child(root, "isolux_batch");
  if (!version.value.is_number_integer() ||
      version.value.get<long long>() != kManifestFormatVersion) {
    r.fail(version, "unsupported \"isolux_batch\" format version " + version.value.dump() +
                        "; this isolux reads " + std::to_string(kManifestFormatVersion));
  }
  r.object(root, {"isolux_batch", "defaults", "items"});

  SolveSettings defaults;
  if (document.contains("defaults")) {
    const Node node = r.child(root, "defaults");
    r.object(node, {"solve"});
    if (node.value.contains("solve")) defaults = readSolve(r, r.child(node, "solve"), defaults);
  }

  Manifest manifest;
  manifest.path = path;
  const fs::path base = fs::path(path).parent_path();
  const Node items = r.array(r.required(root, "items"));
  std::set<std::string> names;
  for (std::size_t i = 0; i < items.value.size(); ++i) {
    const Node node = r.element(items, i);
    r.object(node, {"name", "scene", "solve", "animation"});
    BatchItem item;
    const Node scene = r.required(node, "scene");
    const fs::path scenePath(r.string(scene));
    item.scene =
        (scenePath.is_absolute() ? scenePath : base / scenePath).lexically_normal().string();
    if (node.value.contains("name")) {
      const Node name = r.child(node, "name");
      item.name = r.string(name);
      if (!isFolderName(item.name)) {
        r.fail(name, name.name() + " '" + item.name +
                         "' is not a folder name (letters, digits, '_', '-', '.'; not starting "
                         "with '.'; at most 100 characters; not batch.json)");
      }
    } else {
      item.name = scenePath.stem().string();
      if (!isFolderName(item.name))
        r.fail(scene, node.name() + " needs a \"name\": the scene's file name does not make one");
    }
    if (!names.insert(item.name).second)
      r.fail(node, node.name() + ": another item is named '" + item.name + "'");
    item.solve =
        node.value.contains("solve") ? readSolve(r, r.child(node, "solve"), defaults) : defaults;
    checkSolve(r, node, item.solve);
    if (node.value.contains("animation"))
      item.animation = readAnimation(r, r.child(node, "animation"));
    if (checkScenesExist) {
      std::error_code ec;
      if (!fs::is_regular_file(item.scene, ec))
        r.fail(scene,
               "scene '" + item.scene + "' is not a file (paths are relative to the manifest)");
    }
    item.place = r.where(node);
    manifest.items.push_back(std::move(item));
  }
  return manifest;
}

Manifest readManifest(const std::string& path) {
  return parseManifest(readTextFile(path), path);
}

}  // namespace isolux
