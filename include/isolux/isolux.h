// isolux as a library: the public facade (docs/api.md).
//
// A small, stable interface over what `isolux solve`, `isolux irradiance`
// and `isolux probe` compute, for programs that embed isolux: build or read
// a scene, evaluate exact direct irradiance at points, solve a scene into a
// field with error bounds, query it in memory, write it as the command
// does. Element-meshing pipelines take the field's cells (a shadowed
// receiver's are its discontinuity mesh: triangles classed lit, penumbra
// or umbra) and sample it at their own vertices with the bound that holds
// there.
//
// This header includes only the C++ standard library: nothing of CGAL,
// Embree, VTK, OpenEXR or TBB, which libisolux links privately. Every
// function is safe to call from several threads at once (a Scene and a
// Field are immutable once made); solves from different threads run
// concurrently. Errors are thrown as isolux::api::Error with the one-line
// message the command prints (without its "isolux: " prefix).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace isolux::api {

// The library's version, "MAJOR.MINOR.PATCH" (the CMake package's).
const char* version();

using Vec3 = std::array<double, 3>;  // m
using Rgb = std::array<double, 3>;   // per channel: red, green, blue

class Error : public std::runtime_error {
 public:
  enum class Kind {
    kInput,      // bad input: a file, a scene's content, a point
    kUsage,      // a bad option or combination of options
    kCancelled,  // the solve was asked to stop (cancel())
  };
  Error(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

enum class Units {
  kRadiometric,  // W/(m^2 sr) radiance, W/m^2 irradiance
  kPhotometric,  // cd/m^2 luminance, lx illuminance
};

// A surface of an in-memory scene, as a scene file's "surfaces" entry
// (docs/scene-format.md): a planar simple polygon, counter-clockwise seen
// from its front; an emitter (some emission above zero) must be convex.
struct Polygon {
  std::string name;  // may be empty; unique among the scene's when not
  std::vector<Vec3> vertices;
  Rgb emission{0, 0, 0};     // radiance per channel (Units), >= 0
  Rgb reflectance{0, 0, 0};  // diffuse reflectance per channel, in [0, 1)
};

// One receiving surface of a scene, as solved (a region of the scene's
// non-emitting polygons: coplanar faces of one OBJ object and material
// are merged into one).
struct Receiver {
  int id = 0;  // the field's surface_id
  std::string name;
};

class Field;
struct SolveOptions;

class Scene {
 public:
  // Reads and validates a scene file (and the OBJ, MTL and photometric
  // files it includes). Throws Error(kInput) naming the file and place.
  static Scene read(const std::string& path);
  // A scene of `polygons`, validated as a scene file with those surfaces
  // would be (messages name "surfaces[i]").
  static Scene fromPolygons(std::span<const Polygon> polygons, Units units = Units::kRadiometric);

  std::size_t surfaces() const;
  std::size_t emitters() const;
  Units units() const;
  const std::string& path() const;  // the file read, or "<memory>"
  // The receivers a solve reconstructs, in the field's order.
  std::vector<Receiver> receivers() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  friend Field solve(const Scene& scene, const SolveOptions& options);
  explicit Scene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

// The direct irradiance at each point (front normals, normalized here), the
// sum over the scene's emitters, exactly as `isolux irradiance` computes
// it: with `unoccluded`, each emitter's closed form, no visibility (the
// caller's word that nothing blocks light); else each point sees exactly
// the visible part of each emitter; plus the light of the scene's
// luminaires (tabulated photometry, docs/luminaires.md), each within
// max(tolerance E, floor) of its table's exact field, with exact shadows
// unless `unoccluded`. Throws Error(kInput) for a point or normal that is
// not finite, or a zero normal, naming its index, and for a point where a
// luminaire's bound does not converge; Error(kUsage) for a tolerance
// outside (0, 1) or a negative floor (`isolux irradiance`'s --tolerance and
// --floor; here they are not refused for a scene without luminaires).
struct IrradianceOptions {
  bool unoccluded = false;
  double tolerance = 0.01;  // relative, of the luminaires' light
  double floor = 0.001;     // lx, the absolute allowance of that bound
};
std::vector<double> irradiance(const Scene& scene, std::span<const Vec3> points,
                               std::span<const Vec3> normals,
                               const IrradianceOptions& options = {});

// The cylindrical irradiance about each point's axis (unit; 0, 0, 1 for
// EN 12464-1's cylindrical illuminance), as `isolux irradiance
// --cylindrical` computes it: the mean of the exact direct irradiance on
// the planes that contain the axis, by a composite Gauss-Legendre rule over
// their directions; `estimatedError` is its difference from a rule of half
// as many panels. A scene with luminaires is refused (Error(kInput)), as
// the command refuses it; `tolerance` and `floor` are not used.
struct CylindricalValue {
  double value = 0;
  double estimatedError = 0;
};
std::vector<CylindricalValue> cylindricalIrradiance(const Scene& scene,
                                                    std::span<const Vec3> points,
                                                    std::span<const Vec3> axes,
                                                    const IrradianceOptions& options = {});

// The semi-cylindrical irradiance about each point's axis facing `facing`
// (its part along each axis dropped), as `isolux irradiance
// --semi-cylindrical` computes it: the mean over the planes containing the
// axis whose normals lie within 90 degrees of the facing direction (axes
// 0, 0, 1: EN 12464-1 and EN 13201's E_sc). A facing parallel to some
// point's axis is refused (Error(kInput) naming the point), as is a scene
// with luminaires.
std::vector<CylindricalValue> semiCylindricalIrradiance(const Scene& scene,
                                                        std::span<const Vec3> points,
                                                        std::span<const Vec3> axes,
                                                        const Vec3& facing,
                                                        const IrradianceOptions& options = {});

// The options of `isolux solve` (docs/cli.md), the same names and the same
// checks (Error(kUsage) with the command's message). Unset: the scene's
// "settings", else the command's default.
struct SolveOptions {
  std::optional<std::string> method;  // structured, uniform-linear, uniform-quadratic
  std::optional<double> tolerance;    // structured: relative error, in (0, 1)
  std::optional<int> budget;          // uniform methods: samples per face
  std::optional<int> threads;         // worker threads; unset: every core
  bool unoccluded = false;            // nothing blocks light: no visibility
  bool interreflection = true;
  std::optional<double> elementSize;  // m
  std::optional<double> unshot;
  std::optional<double> clusters;
  std::optional<std::string> events;  // extremal, all
  std::optional<std::string> zones;   // auto, one
  // The isolux lines' levels (DIR/isolux.vtp), increasing, positive;
  // empty: round levels from the field's range.
  std::vector<double> isoluxLevels;
};

// The field at a point with the bound that applies there.
struct Sample {
  double value = 0;  // the irradiance (for colour its luminance), as probe
  // The estimated bound on |value - exact| of the direct light's cell that
  // holds the point (0 for the uniform methods, which claim none; NaN off
  // the field). The reflected light is not in it.
  double bound = 0;
  long long cell = -1;  // index into Field::mesh().cells; -1: on no cell
};

// A field's cells as plain arrays, as field.vtu holds them
// (docs/outputs.md): VTK cell types and node order.
struct Mesh {
  enum Region { kLit = 0, kPenumbra = 1, kUmbra = 2 };
  struct Cell {
    // 9 quad, 28 biquadratic quad (structured cells), 5 triangle, 22
    // quadratic triangle (a shadowed receiver's discontinuity mesh).
    int type = 0;
    std::vector<long long> nodes;  // indices into points
    int surface = 0;               // the receiver's id
    bool inside = true;            // false: a cell of the bounding rectangle outside the polygon
    double errorBound = 0;         // of the direct light, as Sample::bound
    int region = kLit;
    int emitter = -1;  // the first emitter not fully visible there, or -1
  };
  std::vector<Vec3> points;
  std::vector<double> irradiance;  // per point: direct plus reflected (luminance for colour)
  std::vector<Rgb> irradianceRgb;  // per point
  std::vector<Cell> cells;
};

// A discontinuity segment of a shadowed receiver (DIR/discontinuities.vtp).
struct Event {
  Vec3 a, b;
  enum Type { kEV = 0, kVE = 1, kD0 = 2 } type = kEV;
  bool extremal = false;  // an umbra or penumbra boundary
  int emitter = -1;       // -1 for D0 lines
  int surface = -1;       // the receiver's id
};

class Field {
 public:
  // The field at each point (as `isolux probe` on its field.vtu, bit for
  // bit): with normals, only cells facing the same way count; NaN on no
  // cell.
  std::vector<double> probe(std::span<const Vec3> points, std::span<const Vec3> normals = {}) const;
  std::vector<Rgb> probeRgb(std::span<const Vec3> points, std::span<const Vec3> normals = {}) const;
  // The same with the bound of the cell that holds each point: for an
  // element-meshing pipeline's own vertices.
  std::vector<Sample> sample(std::span<const Vec3> points,
                             std::span<const Vec3> normals = {}) const;
  // Every cell; or one receiver's (surface id), points renumbered.
  Mesh mesh() const;
  Mesh mesh(int surface) const;
  // The shadowed receivers' discontinuity segments; or one receiver's.
  std::vector<Event> events() const;
  std::vector<Event> events(int surface) const;
  std::vector<Receiver> receivers() const;
  // report.json as `isolux solve` writes it (the phases' times are this
  // solve's; "write" is 0 until written).
  std::string report() const;
  // DIR/field.vtu, DIR/report.json and the rest of what `isolux solve`
  // writes into DIR, the same way (atomically; stale files of an earlier
  // solve removed).
  void write(const std::string& directory) const;

  struct Impl;

 private:
  friend Field solve(const Scene& scene, const SolveOptions& options);
  explicit Field(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

// The scene solved as `isolux solve` does. Throws Error(kUsage) for bad
// options, Error(kInput) for bad scene content, Error(kCancelled) after
// cancel().
Field solve(const Scene& scene, const SolveOptions& options = {});

// Asks every running solve to stop (the Python module's Ctrl-C);
// resetCancel() lets solves run again.
void cancel();
void resetCancel();

}  // namespace isolux::api
