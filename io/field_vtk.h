// Reconstructed irradiance fields as VTK unstructured grids (.vtu, VTK's
// XML format, read by ParaView and VisIt): written from face
// reconstructions, read back, and probed at points with VTK's own shape
// functions. The file's layout, arrays and units are documented in
// docs/outputs.md; keep the two in step.
//
// Each cell of a reconstruction is one VTK cell whose own interpolation is
// the reconstruction (solver/face_mesh.h): bilinear cells are VTK_QUAD,
// biquadratic and mixed cells VTK_BIQUADRATIC_QUAD.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/colour.h"
#include "core/vecmath.h"
#include "sampling/face_reconstruction.h"

namespace isolux {

struct TriangleMesh;  // solver/face_mesh.h

// One receiving surface's reconstruction, and what the file says about it.
struct FieldSurface {
  int id = 0;                       // cell data surface_id (io/receivers.h: the receiver's id)
  std::string name;                 // field data surface_name
  double reflectance = 0;           // grey surfaces: radiosity = reflectance x irradiance
  std::span<const Vec3d> polygon;   // the surface's outer loop: decides each cell's `inside`
  const FaceReconstruction& field;  // the irradiance (its luminance, for colour)
  // Colour, optional: E_r, E_g, E_b on field's grid (solver/direct.h) and
  // the reflectance per channel. Without them the surface is grey:
  // irradiance_rgb repeats field, reflectance applies to every channel.
  const std::array<FaceReconstruction, 3>* channels = nullptr;
  std::optional<Rgb> reflectanceRgb = std::nullopt;
  // Holes of the region (io/receivers.h): a cell whose centre lies in one
  // is not `inside`. Stored with `polygon` as field data
  // (surface_polygon_*), so that element export needs only the field file.
  std::span<const std::vector<Vec3d>> holes = {};
  // A shadowed receiver (solver/shadowed_direct.h): its triangles are
  // written instead of field's cells (VTK_TRIANGLE, VTK_QUADRATIC_TRIANGLE),
  // with their regions; `field` then only names the surface's frame.
  const TriangleMesh* triangles = nullptr;
  // Reflected light (solver/indirect_field.h), added at every node when
  // given: the point arrays then hold direct plus indirect, and
  // irradiance_indirect the indirect part alone (W/m^2 per channel).
  std::function<Rgb(const Vec3d&)> indirect = {};
};

// Writes every surface's cells into one .vtu file (binary, appended,
// zlib-compressed), atomically (io/atomic_file.h): an earlier file at
// `path` is replaced only by a complete new one. `irradianceUnit` ("W/m^2",
// or "lx" for a photometric scene) is stored as field data. Throws
// InputError(path, ...) if the file cannot be written.
void writeFieldVtu(const std::string& path, const std::vector<FieldSurface>& surfaces,
                   std::string_view irradianceUnit = "W/m^2");

// A field file's contents as plain arrays (the inverse of writeFieldVtu).
struct FieldFile {
  struct Cell {
    // The VTK cell type: 9 (VTK_QUAD), 28 (VTK_BIQUADRATIC_QUAD), 5
    // (VTK_TRIANGLE) or 22 (VTK_QUADRATIC_TRIANGLE, on shadowed receivers).
    int type = 0;
    std::vector<long long> nodes;  // point indices, in VTK's order
    int surfaceId = 0, degreeU = 0, degreeV = 0, inside = 0;
    double errorBound = 0;  // W/m^2
    long long faceEvaluations = 0;
    int region = 0;    // 0 lit, 1 penumbra, 2 umbra (docs/occlusion.md)
    int emitter = -1;  // the first emitter not fully visible there, or -1
  };
  std::vector<Vec3d> points;                  // m
  std::vector<double> irradiance, radiosity;  // per point (luminance, for colour)
  // Per point, when the file has them (files from before colour do not).
  std::vector<Rgb> irradianceRgb, radiosityRgb;
  std::vector<Cell> cells;
  // Field data, one entry per surface, in the order written.
  std::vector<int> surfaceIds;
  std::vector<std::string> surfaceNames;
  std::vector<double> surfaceReflectances;
  std::string irradianceUnit;
  // Each surface's polygon (field data surface_polygon_points and
  // surface_polygon_loops), in the order of surfaceIds; empty for a file
  // written before they were stored.
  struct Polygon {
    std::vector<Vec3d> outer;  // counter-clockwise seen from the front
    std::vector<std::vector<Vec3d>> holes;
  };
  std::vector<Polygon> surfacePolygons;
};

// Reads a file written by writeFieldVtu. Throws InputError(path, "", ...) if
// it is missing, is not a VTK unstructured grid, or lacks an array.
FieldFile readFieldVtu(const std::string& path);

// The irradiance stored in the field file at each point, interpolated with
// VTK's own shape functions (vtkCell::EvaluatePosition / EvaluateLocation)
// in the cell that holds the point. A point is on a cell when it lies within
// 1e-6 of the field's bounding-box diagonal of it (off its plane or beyond
// its edges); of several such cells the nearest wins. With normals (one per
// point, unit), only cells facing the same way count (cosine at least
// 1 - 1e-6), so that a point on an edge shared by two surfaces takes the
// value of the surface it faces with. A point on no cell gets NaN.
// Throws as readFieldVtu.
std::vector<double> probeFieldVtu(const std::string& path, std::span<const Vec3d> points,
                                  std::span<const Vec3d> normals = {});
// The same for the colour array irradiance_rgb (NaN channels off the field).
// Throws also for a file without it.
std::vector<Rgb> probeFieldVtuRgb(const std::string& path, std::span<const Vec3d> points,
                                  std::span<const Vec3d> normals = {});

// A field file's grid in memory, exactly what writeFieldVtu writes: for a
// solved field that is probed without a file (the library's Field,
// api/), and may then be written. Building it is the writer's work (the
// refinement for reflected light included). Thread-safe.
class FieldGrid {
 public:
  FieldGrid(const std::vector<FieldSurface>& surfaces, std::string_view irradianceUnit = "W/m^2");
  ~FieldGrid();
  FieldGrid(FieldGrid&&) noexcept;
  FieldGrid& operator=(FieldGrid&&) noexcept;

  // The same bytes as writeFieldVtu(path, surfaces, irradianceUnit), as
  // atomically.
  void write(const std::string& path) const;
  // What readFieldVtu would read back from it.
  FieldFile contents() const;
  // As probeFieldVtu and probeFieldVtuRgb on the written file, bit for bit;
  // `cells`, if given, receives the index of each point's cell (into
  // contents().cells; -1 where the point is on no cell).
  std::vector<double> probe(std::span<const Vec3d> points, std::span<const Vec3d> normals = {},
                            std::vector<long long>* cells = nullptr) const;
  std::vector<Rgb> probeRgb(std::span<const Vec3d> points,
                            std::span<const Vec3d> normals = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isolux
