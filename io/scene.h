// Scenes: the surfaces of a room, read from a versioned JSON file.
//
// The format, its units and every validation rule are documented in
// docs/scene-format.md; keep the two in step. In short:
//   {"isolux": 1, "units": "radiometric",
//    "surfaces": [{"name": "lamp", "vertices": [[x, y, z], ...], "emission": 10},
//                 {"name": "floor", "vertices": [...], "reflectance": 0.3},
//                 {"name": "spot", "disc": {"center": [...], "normal": [...],
//                                           "radius": 0.1}, "emission": 50}]}
// Lengths in metres; emission is the radiance L, W/(m^2 sr) (cd/m^2 when
// "units" is "photometric": the numbers are the same, only labels change).
// Polygon vertices are counter-clockwise seen from the front (right-hand
// rule): the side that emits and receives.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"

namespace isolux {

inline constexpr int kSceneFormatVersion = 1;

enum class Units { kRadiometric, kPhotometric };

// Unit labels: radiance and irradiance.
std::string_view radianceUnit(Units units);    // "W/(m^2 sr)" or "cd/m^2"
std::string_view irradianceUnit(Units units);  // "W/m^2" or "lx"

struct Disc {
  Vec3d center;
  Vec3d normal;       // unit front normal
  double radius = 0;  // m
};

// A polygon (vertices) or a disc (disc), never both.
struct Surface {
  std::string name;             // may be empty; unique when not
  std::vector<Vec3d> vertices;  // a valid simple planar polygon, repeated vertices removed
  std::optional<Disc> disc;
  double emission = 0;     // radiance L, W/(m^2 sr); > 0 makes it an emitter
  double reflectance = 0;  // diffuse reflectance in [0, 1)

  bool isEmitter() const { return emission > 0; }
};

struct Scene {
  int version = kSceneFormatVersion;
  Units units = Units::kRadiometric;
  std::vector<Surface> surfaces;
  std::string path;  // the file it was read from, for messages

  // The emitting surfaces, in file order.
  std::vector<Emitter> emitters() const;
  // True if some surface does not emit (and so could block light).
  bool hasNonEmitters() const;
};

// "surface 'lamp' (surfaces[0])", or "surfaces[3]" for an unnamed surface:
// how messages name a surface.
std::string surfacePlace(const Surface& surface, std::size_t index);

// Reads and validates a scene file. Every problem throws InputError naming
// the file and the place (line and column, or the surface and key).
Scene readScene(const std::string& path);
// The same from text already in memory; `path` is used in messages.
Scene parseScene(std::string_view text, const std::string& path);

}  // namespace isolux
