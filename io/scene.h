// Scenes: the surfaces of a room, read from a versioned JSON file that may
// include Wavefront OBJ models.
//
// The format, its units and every validation rule are documented in
// docs/scene-format.md; keep the two in step. In short (version 2):
//   {"isolux": 2, "units": "radiometric",
//    "surfaces": [{"name": "lamp", "vertices": [[x, y, z], ...], "emission": 10},
//                 {"name": "floor", "vertices": [...], "reflectance": [0.6, 0.5, 0.4]},
//                 {"name": "spot", "disc": {"center": [...], "normal": [...],
//                                           "radius": 0.1}, "emission": 50}],
//    "include": [{"obj": "room.obj", "transform": {...}, "materials": {...}}],
//    "camera": {...}, "settings": {...},
//    "calculation_surfaces": [{"name": "desk area", "polygon": [[x, y], ...],
//                              "height": 0.8}]}
// Version 1 files (no include, camera, settings nor colours) are read
// unchanged. Lengths in metres; emission is the radiance L per channel,
// W/(m^2 sr) (cd/m^2 when "units" is "photometric": the numbers are the
// same, only labels change). Polygon vertices are counter-clockwise seen from
// the front (right-hand rule): the side that emits and receives.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/camera.h"
#include "core/colour.h"
#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/luminaire.h"

namespace isolux {

// The newest format version; every version from kOldestSceneFormatVersion on
// is read.
inline constexpr int kSceneFormatVersion = 2;
inline constexpr int kOldestSceneFormatVersion = 1;

enum class Units { kRadiometric, kPhotometric };

// Unit labels: radiance and irradiance.
std::string_view radianceUnit(Units units);    // "W/(m^2 sr)" or "cd/m^2"
std::string_view irradianceUnit(Units units);  // "W/m^2" or "lx"

struct Disc {
  Vec3d center;
  Vec3d normal;       // unit front normal
  double radius = 0;  // m
};

// A polygon (vertices) or a disc (disc), never both. JSON surfaces come
// first in a scene, in file order (their index is their id), then the faces
// of each included OBJ model, in include order and file order.
struct Surface {
  std::string name;             // may be empty; unique among JSON surfaces when not
  std::vector<Vec3d> vertices;  // a valid simple planar polygon, repeated vertices removed
  std::optional<Disc> disc;
  Rgb emission;     // radiance L per channel, W/(m^2 sr); any channel > 0 makes it an emitter
  Rgb reflectance;  // diffuse reflectance per channel, each in [0, 1)
  // OBJ faces only: the model object it belongs to (an index into
  // Scene::objects; -1 for a JSON surface) and its material's name. Faces
  // of one object and one material may be merged into one receiver
  // (io/receivers.h); JSON surfaces never are.
  int object = -1;
  std::string material;
  // How messages name it: "surface 'lamp' (surfaces[0])", or
  // "room.obj: line 12 (object 'floor', face 3)".
  std::string place;

  bool isEmitter() const { return maxChannel(emission) > 0; }
};

// An object (`o` or `g` group) of an included OBJ model.
struct SceneObject {
  std::string name;  // the OBJ's object or group name ("" if it has none)
  std::string file;  // the OBJ file, as resolved from the scene file
};

// A luminaire placed by the scene's "luminaires" (version 2, photometric
// units only): its candela table read from its photometric file, its place
// and its opening (docs/scene-format.md, sampling/luminaire.h).
struct SceneLuminaire {
  std::string name;            // unique among the luminaires
  std::string photometryPath;  // the .ies or .ldt file, as resolved from the scene file
  Vec3d position;              // the photometric centre, m
  Vec3d aim{0, 0, -1};         // unit: the direction of gamma = 0 (nadir)
  double spinDegrees = 0;      // about the aim, counterclockwise seen from above
  double multiplier = 1, lightLossFactor = 1;
  LuminousOpening opening;  // the scene's, else the file's luminous dimensions
  std::shared_ptr<const PhotometricDistribution> distribution;
  std::string place;  // "luminaire 'L1' (luminaires[0])"

  // The emitter sampling/luminaire.h integrates.
  LuminaireEmitter emitter() const;
};

// Defaults for `isolux solve` (its command-line options override them).
struct SceneSettings {
  std::optional<double> tolerance;    // structured method's relative tolerance, in (0, 1)
  std::optional<std::string> method;  // "structured", "uniform-linear" or "uniform-quadratic"
  std::optional<long long> budget;    // uniform methods: samples per face
  std::optional<int> threads;         // worker threads, >= 1
};

// A calculation surface (docs/scene-format.md, "calculation_surfaces"): a
// planar area on which `isolux solve` reports the illuminance the way EN
// 12464-1 asks for it (DIR/calculation.json). It receives light but is not
// part of the scene's geometry: it blocks and reflects nothing.
// What a design must achieve on a calculation surface (EN 12464-1's
// maintained values for the task area), in the scene's irradiance unit.
struct CalculationRequirements {
  std::optional<double> averageAtLeast;     // "E_avg": positive
  std::optional<double> minimumAtLeast;     // "E_min": positive
  std::optional<double> uniformityAtLeast;  // "U0" (E_min / E_avg): in (0, 1]
};

struct CalculationSurface {
  std::string name;               // unique among calculation surfaces
  std::vector<Vec3d> polygon;     // a valid simple planar polygon, counter-clockwise seen from
                                  // the front (the side `normal` points to), m
  Vec3d normal;                   // unit front normal
  std::optional<double> spacing;  // the grid's largest cell size, m; none: EN 12464-1's rule
  std::optional<CalculationRequirements> requirements;  // none: nothing required
  // How messages name it: "calculation surface 'desk' (calculation_surfaces[0])".
  std::string place;
};

struct Scene {
  int version = kSceneFormatVersion;
  Units units = Units::kRadiometric;
  std::vector<Surface> surfaces;
  std::vector<SceneObject> objects;
  std::vector<SceneLuminaire> luminaires;  // version 2, photometric units
  std::optional<Camera> camera;
  SceneSettings settings;
  std::vector<CalculationSurface> calculationSurfaces;
  // Problems that did not stop the reading (a non-planar OBJ face
  // triangulated, a degenerate one dropped), one line each, naming the face.
  std::vector<std::string> warnings;
  std::size_t droppedFaces = 0;  // degenerate OBJ faces left out
  std::string path;              // the file it was read from, for messages

  // The emitting surfaces, in order, each with the Rec. 709 luminance of its
  // emission as its radiance (the scalar that grey scenes hold exactly).
  std::vector<Emitter> emitters() const;
  // The emission of each of emitters(), in the same order.
  std::vector<Rgb> emitterRadiances() const;
  // True if some surface does not emit (and so could block light).
  bool hasNonEmitters() const;
};

// How messages name scene.surfaces[index] (its `place`).
std::string surfacePlace(const Surface& surface, std::size_t index);

// Reads and validates a scene file, and the OBJ and MTL files it includes.
// Every problem throws InputError naming the file and the place (line and
// column, or the surface and key).
Scene readScene(const std::string& path);
// The same from text already in memory; `path` is used in messages and to
// resolve included files.
Scene parseScene(std::string_view text, const std::string& path);

}  // namespace isolux
