// Field files through VTK's XML writer and reader (io/field_vtk.h). The only
// file that includes VTK, so that nothing else pays for its headers.
#include "io/field_vtk.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkGenericCell.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkStringArray.h>
#include <vtkStringOutputWindow.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>

#include "core/cancellation.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "solver/face_mesh.h"
#include "solver/refined_mesh.h"

namespace isolux {

namespace {

// VTK reports problems as text on stderr; isolux reports each error in one
// line of its own. So VTK's output window is replaced, once, by one that
// keeps the text, and a failed call quotes the first line VTK wrote.
class VtkMessages {
 public:
  VtkMessages() : start_(window()->GetOutput().size()) {}
  // The first message VTK wrote since construction, or "". VTK writes
  // "ERROR: In FILE, line N" then "vtkClass (0x...): MESSAGE"; only MESSAGE
  // is kept.
  std::string first() const {
    const std::string all = window()->GetOutput();
    std::istringstream text(all.size() > start_ ? all.substr(start_) : std::string());
    std::string line;
    while (std::getline(text, line)) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
        line.pop_back();
      if (line.empty() || line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0)
        continue;
      const std::size_t colon = line.find("): ");
      return colon == std::string::npos ? line : line.substr(colon + 3);
    }
    return {};
  }

 private:
  static vtkStringOutputWindow* window() {
    static vtkStringOutputWindow* const instance = [] {
      vtkStringOutputWindow* w = vtkStringOutputWindow::New();
      vtkOutputWindow::SetInstance(w);
      vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
      return w;
    }();
    return instance;
  }
  std::size_t start_;
};

std::string withReason(const std::string& what, const VtkMessages& messages) {
  const std::string reason = messages.first();
  return reason.empty() ? what : what + " (VTK: " + reason + ")";
}

template <class Array>
vtkSmartPointer<Array> namedArray(const char* name, vtkIdType tuples, int components = 1) {
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

// Every surface's polygon as field data: the loops' points in one array of
// 3-vectors, and per loop (surface's index in the table, vertex count); a
// surface's first loop is its outer boundary, the others its holes.
void addPolygons(const std::vector<FieldSurface>& surfaces, vtkFieldData* field) {
  vtkNew<vtkDoubleArray> points;
  points->SetName("surface_polygon_points");
  points->SetNumberOfComponents(3);
  vtkNew<vtkIntArray> loops;
  loops->SetName("surface_polygon_loops");
  loops->SetNumberOfComponents(2);
  auto add = [&](int surface, std::span<const Vec3d> loop) {
    for (const Vec3d& p : loop)
      points->InsertNextTuple3(p.x, p.y, p.z);
    loops->InsertNextTuple2(surface, static_cast<double>(loop.size()));
  };
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    add(static_cast<int>(k), surfaces[k].polygon);
    for (const auto& hole : surfaces[k].holes)
      add(static_cast<int>(k), hole);
  }
  field->AddArray(points);
  field->AddArray(loops);
}

// The polygons stored by addPolygons, or none for an older file.
std::vector<FieldFile::Polygon> readPolygons(vtkFieldData* field, std::size_t surfaces,
                                             const std::string& path) {
  vtkDataArray* points = field->GetArray("surface_polygon_points");
  vtkDataArray* loops = field->GetArray("surface_polygon_loops");
  if (!points && !loops) return {};
  if (!points || !loops || points->GetNumberOfComponents() != 3 ||
      loops->GetNumberOfComponents() != 2)
    throw InputError(path, "", "has incomplete surface_polygon field data");
  std::vector<FieldFile::Polygon> out(surfaces);
  vtkIdType next = 0;
  for (vtkIdType l = 0; l < loops->GetNumberOfTuples(); ++l) {
    const auto k = static_cast<long long>(loops->GetComponent(l, 0));
    const auto n = static_cast<vtkIdType>(loops->GetComponent(l, 1));
    if (k < 0 || static_cast<std::size_t>(k) >= surfaces || n < 3 ||
        next + n > points->GetNumberOfTuples())
      throw InputError(path, "surface_polygon_loops[" + std::to_string(l) + "]",
                       "names no surface or more points than stored");
    std::vector<Vec3d> loop;
    for (vtkIdType i = next; i < next + n; ++i)
      loop.push_back(
          {points->GetComponent(i, 0), points->GetComponent(i, 1), points->GetComponent(i, 2)});
    next += n;
    FieldFile::Polygon& polygon = out[static_cast<std::size_t>(k)];
    (polygon.outer.empty() ? polygon.outer : polygon.holes.emplace_back()) = std::move(loop);
  }
  return out;
}

// A cell whose centre lies in a hole of the region describes no surface.
void markHoles(const FieldSurface& s, FaceMesh& mesh) {
  if (s.holes.empty()) return;
  const FaceFrame& frame = s.field.frame();
  for (FaceMeshCell& c : mesh.cells) {
    if (!c.inside) continue;
    // The centre: the mean of the corners (the cell is a rectangle).
    double s0 = 0, t0 = 0;
    for (int k = 0; k < 4; ++k) {
      s0 += 0.25 * mesh.s[c.nodes[k]];
      t0 += 0.25 * mesh.t[c.nodes[k]];
    }
    for (const std::vector<Vec3d>& hole : s.holes)
      if (insidePolygon(frame, hole, s0, t0)) c.inside = false;
  }
}

// Refinement for the reflected light (solver/refined_mesh.h): the written
// field follows it to 1% of the total there, and at least to 1% of 5% of
// the surface's largest total at its unrefined nodes (a fixed 1% of the
// largest let the written ceiling be 10% off inside the office's panel
// outlines, where 7-20 lx come through the slit beside 170 lx outside),
// with cells down to 1/512 of the face's longer side in tensor grids (a
// knot cuts a whole row or column; a coarser floor leaves the written
// field several percent off just inside a panel's outline, where the
// slit's light rises nearly tenfold within 10 cm) and 1/256 of the nodes'
// extent in triangles.
constexpr double kRefinementTolerance = 0.01;
constexpr double kRefinementFloor = 0.05;
constexpr double kRefinementMinEdge = 1.0 / 256;
constexpr double kGridMinEdge = 1.0 / 512;

AddedField indirectLuminance(const FieldSurface& s) {
  return [&s](const Vec3d& p) { return luminance(s.indirect(p)); };
}

// The tolerance (W/m^2) and the smallest cell (m, from the nodes' extent).
std::pair<AddedTolerance, double> indirectRefinement(const FieldSurface& s,
                                                     std::span<const Vec3d> positions,
                                                     std::span<const double> direct) {
  double largest = 0;
  Vec3d lo = positions.empty() ? Vec3d{} : positions[0], hi = lo;
  for (std::size_t n = 0; n < positions.size(); ++n) {
    largest = std::max(largest, direct[n] + luminance(s.indirect(positions[n])));
    lo = {std::min(lo.x, positions[n].x), std::min(lo.y, positions[n].y),
          std::min(lo.z, positions[n].z)};
    hi = {std::max(hi.x, positions[n].x), std::max(hi.y, positions[n].y),
          std::max(hi.z, positions[n].z)};
  }
  return {AddedTolerance{kRefinementTolerance * kRefinementFloor * largest, kRefinementTolerance},
          length(hi - lo) * kRefinementMinEdge};
}

// buildGrid, stage by stage: every surface meshed (its structured cells or
// its shadow triangles, refined for the reflected light), then the grid's
// points and cells with their arrays (docs/outputs.md), then the field data
// (the surfaces' table, polygons and the unit).
class GridBuilder {
 public:
  GridBuilder(const std::vector<FieldSurface>& surfaces, std::string_view irradianceUnit)
      : surfaces_(surfaces),
        irradianceUnit_(irradianceUnit),
        channelValues_(surfaces.size()),
        refined_(surfaces.size()) {}

  vtkSmartPointer<vtkUnstructuredGrid> build();

 private:
  void meshSurfaces();
  void meshTriangles(std::size_t k);
  void meshFace(std::size_t k);
  void makeArrays();
  void addTriangles(std::size_t k);
  void addFaceCells(std::size_t k);
  void setPoint(vtkIdType id, const Vec3d& p, const Rgb& direct, double directTotal,
                const Rgb& indirect, const FieldSurface& s, bool coloured);
  void setCell(vtkIdType cell, int surfaceId, int degreeU, int degreeV, bool inside,
               double errorBound, vtkTypeInt64 evaluations, int region, int emitter);
  void addData();
  void addFieldData();

  const std::vector<FieldSurface>& surfaces_;
  std::string_view irradianceUnit_;
  // Per surface: its structured cells (unused for shadow triangles), their
  // channels' node values, and its shadow triangles refined for the
  // reflected light (none when unrefined).
  std::vector<FaceMesh> meshes_;
  std::vector<std::array<std::vector<double>, 3>> channelValues_;
  std::vector<std::optional<TriangleMesh>> refined_;
  vtkIdType pointCount_ = 0, cellCount_ = 0;
  vtkIdType firstPoint_ = 0, cell_ = 0;  // the next surface's first point and cell
  bool anyIndirect_ = false;

  vtkSmartPointer<vtkUnstructuredGrid> grid_;
  vtkSmartPointer<vtkPoints> points_;
  vtkSmartPointer<vtkDoubleArray> irradiance_, radiosity_, irradianceRgb_, radiosityRgb_,
      indirectRgb_;
  vtkSmartPointer<vtkIntArray> surfaceId_, degreeU_, degreeV_, inside_;
  vtkSmartPointer<vtkDoubleArray> errorBound_;
  vtkSmartPointer<vtkTypeInt64Array> evaluations_;
  vtkSmartPointer<vtkIntArray> region_, emitter_;
};

vtkSmartPointer<vtkUnstructuredGrid> GridBuilder::build() {
  meshSurfaces();
  makeArrays();
  for (std::size_t k = 0; k < surfaces_.size(); ++k) {
    anyIndirect_ = anyIndirect_ || static_cast<bool>(surfaces_[k].indirect);
    if (surfaces_[k].triangles)
      addTriangles(k);
    else
      addFaceCells(k);
  }
  addData();
  addFieldData();
  return grid_;
}

// Every surface's mesh, and the grid's point and cell counts.
void GridBuilder::meshSurfaces() {
  meshes_.reserve(surfaces_.size());
  for (std::size_t k = 0; k < surfaces_.size(); ++k) {
    throwIfCancelled();  // the refinement for the reflected light takes seconds
    if (surfaces_[k].triangles)
      meshTriangles(k);
    else
      meshFace(k);
  }
}

// Shadowed receivers' triangles, refined for the reflected light.
void GridBuilder::meshTriangles(std::size_t k) {
  const FieldSurface& s = surfaces_[k];
  meshes_.emplace_back();  // unused: the triangles are written
  if (s.indirect) {
    const auto [tolerance, minEdge] =
        indirectRefinement(s, s.triangles->positions, s.triangles->irradiance);
    refined_[k] = refineTriangles(*s.triangles, indirectLuminance(s), tolerance, minEdge);
  }
  const TriangleMesh& t = refined_[k] ? *refined_[k] : *s.triangles;
  pointCount_ += static_cast<vtkIdType>(t.positions.size());
  cellCount_ += static_cast<vtkIdType>(t.cells.size());
}

// A structured reconstruction's cells, on a grid refined for the reflected
// light; the channels' values at its nodes.
void GridBuilder::meshFace(std::size_t k) {
  const FieldSurface& s = surfaces_[k];
  meshes_.push_back(faceMesh(s.field, s.polygon));
  std::optional<RefinedGrid> grid;
  if (s.indirect) {
    const FaceFrame& frame = s.field.frame();
    auto [tolerance, minEdge] =
        indirectRefinement(s, meshes_.back().positions, meshes_.back().irradiance);
    minEdge = std::max(frame.width, frame.height) * kGridMinEdge;
    grid = refineGrid(s.field, indirectLuminance(s), tolerance, minEdge);
    // No new knot: the plain mesh, bit for bit as without reflected light.
    if (grid->s.size() == s.field.knotsU().size() && grid->t.size() == s.field.knotsV().size())
      grid.reset();
    else
      meshes_.back() = faceMesh(s.field, s.polygon, *grid);
  }
  markHoles(s, meshes_.back());
  // The channels share the grid, so their meshes have the same nodes in
  // the same order; only their values are kept.
  for (int c = 0; c < 3; ++c) {
    channelValues_[k][c] = !s.channels ? meshes_.back().irradiance
                           : grid      ? faceMesh((*s.channels)[c], s.polygon, *grid).irradiance
                                       : faceMesh((*s.channels)[c], s.polygon).irradiance;
    ISOLUX_CHECK_EQ(channelValues_[k][c].size(), meshes_.back().irradiance.size());
  }
  pointCount_ += static_cast<vtkIdType>(meshes_.back().positions.size());
  cellCount_ += static_cast<vtkIdType>(meshes_.back().cells.size());
}

void GridBuilder::makeArrays() {
  points_ = vtkSmartPointer<vtkPoints>::New();
  points_->SetDataTypeToDouble();
  points_->SetNumberOfPoints(pointCount_);
  irradiance_ = namedArray<vtkDoubleArray>("irradiance", pointCount_);
  radiosity_ = namedArray<vtkDoubleArray>("radiosity", pointCount_);
  irradianceRgb_ = namedArray<vtkDoubleArray>("irradiance_rgb", pointCount_, 3);
  radiosityRgb_ = namedArray<vtkDoubleArray>("radiosity_rgb", pointCount_, 3);
  indirectRgb_ = namedArray<vtkDoubleArray>("irradiance_indirect", pointCount_, 3);
  surfaceId_ = namedArray<vtkIntArray>("surface_id", cellCount_);
  degreeU_ = namedArray<vtkIntArray>("degree_u", cellCount_);
  degreeV_ = namedArray<vtkIntArray>("degree_v", cellCount_);
  inside_ = namedArray<vtkIntArray>("inside", cellCount_);
  errorBound_ = namedArray<vtkDoubleArray>("error_bound", cellCount_);
  evaluations_ = namedArray<vtkTypeInt64Array>("face_evaluations", cellCount_);
  region_ = namedArray<vtkIntArray>("region", cellCount_);
  emitter_ = namedArray<vtkIntArray>("emitter", cellCount_);
  grid_ = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid_->Allocate(cellCount_);
}

// A point and its values: the direct light (channels and their total, as
// reconstructed) plus the reflected light. `coloured`: the radiosity is the
// luminance of the channels' radiosity, else the scalar reflectance times
// the total (grey surfaces, bit for bit as before colour).
void GridBuilder::setPoint(vtkIdType id, const Vec3d& p, const Rgb& direct, double directTotal,
                           const Rgb& indirect, const FieldSurface& s, bool coloured) {
  const Rgb rho = s.reflectanceRgb ? *s.reflectanceRgb : grey(s.reflectance);
  points_->SetPoint(id, p.x, p.y, p.z);
  const Rgb e = direct + indirect;
  const Rgb b = rho * e;
  const double total = directTotal + luminance(indirect);
  irradiance_->SetValue(id, total);
  radiosity_->SetValue(id, coloured ? luminance(b) : s.reflectance * total);
  const double iTuple[3] = {indirect.r, indirect.g, indirect.b};
  indirectRgb_->SetTypedTuple(id, iTuple);
  const double eTuple[3] = {e.r, e.g, e.b}, bTuple[3] = {b.r, b.g, b.b};
  irradianceRgb_->SetTypedTuple(id, eTuple);
  radiosityRgb_->SetTypedTuple(id, bTuple);
}

void GridBuilder::setCell(vtkIdType cell, int surfaceId, int degreeU, int degreeV, bool inside,
                          double errorBound, vtkTypeInt64 evaluations, int region, int emitter) {
  surfaceId_->SetValue(cell, surfaceId);
  degreeU_->SetValue(cell, degreeU);
  degreeV_->SetValue(cell, degreeV);
  inside_->SetValue(cell, inside ? 1 : 0);
  errorBound_->SetValue(cell, errorBound);
  evaluations_->SetValue(cell, evaluations);
  region_->SetValue(cell, region);
  emitter_->SetValue(cell, emitter);
}

// A shadowed receiver's triangles (linear or quadratic), the reflected
// light read a hair inside the cells (pointsInsideCells).
void GridBuilder::addTriangles(std::size_t k) {
  const FieldSurface& s = surfaces_[k];
  const TriangleMesh& t = refined_[k] ? *refined_[k] : *s.triangles;
  const std::vector<Vec3d> probes = s.indirect ? pointsInsideCells(t) : std::vector<Vec3d>{};
  for (std::size_t n = 0; n < t.positions.size(); ++n) {
    const Rgb ind = s.indirect ? s.indirect(probes[n]) : Rgb{};
    setPoint(firstPoint_ + static_cast<vtkIdType>(n), t.positions[n],
             Rgb{t.channels[0][n], t.channels[1][n], t.channels[2][n]}, t.irradiance[n], ind, s,
             static_cast<bool>(s.reflectanceRgb));
  }
  for (const TriangleMeshCell& c : t.cells) {
    vtkIdType ids[6];
    for (int n = 0; n < c.nodeCount; ++n)
      ids[n] = firstPoint_ + c.nodes[static_cast<std::size_t>(n)];
    grid_->InsertNextCell(c.nodeCount == 3 ? VTK_TRIANGLE : VTK_QUADRATIC_TRIANGLE, c.nodeCount,
                          ids);
    const int degree = c.nodeCount == 3 ? 1 : 2;
    setCell(cell_, s.id, degree, degree, true, c.errorEstimate,
            static_cast<vtkTypeInt64>(t.evaluations), c.region, c.emitter);
    ++cell_;
  }
  firstPoint_ += static_cast<vtkIdType>(t.positions.size());
}

// A structured reconstruction's points, then its cells, whose node indices
// are offset past earlier surfaces.
void GridBuilder::addFaceCells(std::size_t k) {
  const FieldSurface& s = surfaces_[k];
  const FaceMesh& mesh = meshes_[k];
  for (std::size_t n = 0; n < mesh.positions.size(); ++n) {
    const Vec3d& p = mesh.positions[n];
    const Rgb ind = s.indirect ? s.indirect(p) : Rgb{};
    setPoint(firstPoint_ + static_cast<vtkIdType>(n), p,
             Rgb{channelValues_[k][0][n], channelValues_[k][1][n], channelValues_[k][2][n]},
             mesh.irradiance[n], ind, s, s.reflectanceRgb || s.channels);
  }
  const auto faceTotal = static_cast<vtkTypeInt64>(s.field.evaluations().total());
  for (const FaceMeshCell& c : mesh.cells) {
    vtkIdType ids[9];
    for (int n = 0; n < c.nodeCount; ++n)
      ids[n] = firstPoint_ + c.nodes[n];
    grid_->InsertNextCell(c.nodeCount == 4 ? VTK_QUAD : VTK_BIQUADRATIC_QUAD, c.nodeCount, ids);
    // An unshadowed receiver is lit wherever it is lit: region 0, no emitter.
    setCell(cell_, s.id, c.degreeU, c.degreeV, c.inside, c.bound, faceTotal, 0, -1);
    ++cell_;
  }
  firstPoint_ += static_cast<vtkIdType>(mesh.positions.size());
}

void GridBuilder::addData() {
  grid_->SetPoints(points_);
  grid_->GetPointData()->AddArray(irradiance_);
  grid_->GetPointData()->AddArray(radiosity_);
  grid_->GetPointData()->AddArray(irradianceRgb_);
  grid_->GetPointData()->AddArray(radiosityRgb_);
  if (anyIndirect_) grid_->GetPointData()->AddArray(indirectRgb_);
  grid_->GetPointData()->SetActiveScalars("irradiance");
  for (vtkDataArray* a :
       {static_cast<vtkDataArray*>(surfaceId_), static_cast<vtkDataArray*>(degreeU_),
        static_cast<vtkDataArray*>(degreeV_), static_cast<vtkDataArray*>(inside_),
        static_cast<vtkDataArray*>(errorBound_), static_cast<vtkDataArray*>(evaluations_),
        static_cast<vtkDataArray*>(region_), static_cast<vtkDataArray*>(emitter_)})
    grid_->GetCellData()->AddArray(a);
}

// Field data: a table of the surfaces, their polygons, and the unit.
void GridBuilder::addFieldData() {
  const auto n = static_cast<vtkIdType>(surfaces_.size());
  auto ids = namedArray<vtkIntArray>("surface_ids", n);
  auto reflectances = namedArray<vtkDoubleArray>("surface_reflectance", n);
  vtkNew<vtkStringArray> names;
  names->SetName("surface_name");
  names->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k) {
    ids->SetValue(k, surfaces_[k].id);
    reflectances->SetValue(k, surfaces_[k].reflectance);
    names->SetValue(k, surfaces_[k].name);
  }
  vtkNew<vtkStringArray> unit;
  unit->SetName("irradiance_unit");
  unit->InsertNextValue(std::string(irradianceUnit_));
  vtkFieldData* field = grid_->GetFieldData();
  field->AddArray(ids);
  field->AddArray(names);
  field->AddArray(reflectances);
  field->AddArray(unit);
  addPolygons(surfaces_, field);
}

// The grid of every surface's cells, with the documented arrays (docs/outputs.md).
vtkSmartPointer<vtkUnstructuredGrid> buildGrid(const std::vector<FieldSurface>& surfaces,
                                               std::string_view irradianceUnit) {
  return GridBuilder(surfaces, irradianceUnit).build();
}

vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory");
  if (!std::ifstream(path, std::ios::binary)) throw InputError(path, "", "cannot be read");
  const VtkMessages messages;
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  if (!reader->CanReadFile(path.c_str())) {
    throw InputError(path, "", "is not a VTK unstructured grid (.vtu) file");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  if (!messages.first().empty() || reader->GetErrorCode() != 0 || !grid) {
    throw InputError(path, "", withReason("cannot be read as a VTK unstructured grid", messages));
  }
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const int type = grid->GetCellType(c);
    if (type != VTK_QUAD && type != VTK_BIQUADRATIC_QUAD && type != VTK_TRIANGLE &&
        type != VTK_QUADRATIC_TRIANGLE) {
      throw InputError(path, "cell " + std::to_string(c),
                       "has VTK cell type " + std::to_string(type) +
                           "; isolux fields hold only quads (9), biquadratic quads (28), "
                           "triangles (5) and quadratic triangles (22)");
    }
  }
  return grid;
}

// A one-component array of the grid's point, cell or field data.
vtkDataArray* requireArray(vtkFieldData* data, const char* name, vtkIdType tuples,
                           const std::string& path, const char* kind) {
  vtkDataArray* a = data->GetArray(name);
  if (!a || a->GetNumberOfComponents() != 1 || (tuples >= 0 && a->GetNumberOfTuples() != tuples)) {
    throw InputError(path, "",
                     std::string("has no ") + kind + " array '" + name + "' of one value per " +
                         (tuples >= 0 ? kind : "surface") + ": not an isolux field file");
  }
  return a;
}

// `grid` into `file`'s temporary (binary, appended, zlib-compressed), then
// committed into place.
void writeGrid(vtkUnstructuredGrid* grid, AtomicFile& file) {
  const VtkMessages messages;
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(file.temporaryPath().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary after the XML header
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    throw InputError(file.destination(), "", withReason("cannot be written", messages));
  // VTK wrote through its own stream to the temporary's path (the same
  // file); commit flushes it to disk and renames it into place.
  file.commit();
}

// The grid's contents as plain arrays; `path` names it in messages.
FieldFile fieldFileOf(vtkUnstructuredGrid* grid, const std::string& path) {
  const vtkIdType points = grid->GetNumberOfPoints(), cells = grid->GetNumberOfCells();
  vtkDataArray* irradiance =
      requireArray(grid->GetPointData(), "irradiance", points, path, "point");
  vtkDataArray* radiosity = requireArray(grid->GetPointData(), "radiosity", points, path, "point");
  vtkCellData* cd = grid->GetCellData();
  vtkDataArray* surfaceId = requireArray(cd, "surface_id", cells, path, "cell");
  vtkDataArray* degreeU = requireArray(cd, "degree_u", cells, path, "cell");
  vtkDataArray* degreeV = requireArray(cd, "degree_v", cells, path, "cell");
  vtkDataArray* inside = requireArray(cd, "inside", cells, path, "cell");
  vtkDataArray* errorBound = requireArray(cd, "error_bound", cells, path, "cell");
  vtkDataArray* evaluations = requireArray(cd, "face_evaluations", cells, path, "cell");
  // Regions are optional: files from before occlusion lack them.
  vtkDataArray* region = cd->GetArray("region");
  vtkDataArray* emitter = cd->GetArray("emitter");

  // Colour arrays are optional: files from before colour lack them.
  vtkDataArray* irradianceRgb = grid->GetPointData()->GetArray("irradiance_rgb");
  vtkDataArray* radiosityRgb = grid->GetPointData()->GetArray("radiosity_rgb");
  const bool colour = irradianceRgb && radiosityRgb;
  if (colour &&
      (irradianceRgb->GetNumberOfComponents() != 3 || radiosityRgb->GetNumberOfComponents() != 3 ||
       irradianceRgb->GetNumberOfTuples() != points || radiosityRgb->GetNumberOfTuples() != points))
    throw InputError(path, "",
                     "has irradiance_rgb or radiosity_rgb arrays that are not 3 values per point");

  FieldFile out;
  out.points.reserve(points);
  for (vtkIdType p = 0; p < points; ++p) {
    double x[3];
    grid->GetPoint(p, x);
    out.points.push_back({x[0], x[1], x[2]});
    out.irradiance.push_back(irradiance->GetTuple1(p));
    out.radiosity.push_back(radiosity->GetTuple1(p));
    if (colour) {
      const double* e = irradianceRgb->GetTuple3(p);
      out.irradianceRgb.push_back({e[0], e[1], e[2]});
      const double* b = radiosityRgb->GetTuple3(p);
      out.radiosityRgb.push_back({b[0], b[1], b[2]});
    }
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c) {
    FieldFile::Cell cell;
    cell.type = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      cell.nodes.push_back(ids->GetId(k));
    cell.surfaceId = static_cast<int>(surfaceId->GetTuple1(c));
    cell.degreeU = static_cast<int>(degreeU->GetTuple1(c));
    cell.degreeV = static_cast<int>(degreeV->GetTuple1(c));
    cell.inside = static_cast<int>(inside->GetTuple1(c));
    cell.errorBound = errorBound->GetTuple1(c);
    auto* evaluations64 = vtkTypeInt64Array::SafeDownCast(evaluations);
    cell.faceEvaluations = evaluations64 ? evaluations64->GetValue(c)
                                         : static_cast<long long>(evaluations->GetTuple1(c));
    if (region && region->GetNumberOfTuples() == cells)
      cell.region = static_cast<int>(region->GetTuple1(c));
    if (emitter && emitter->GetNumberOfTuples() == cells)
      cell.emitter = static_cast<int>(emitter->GetTuple1(c));
    out.cells.push_back(std::move(cell));
  }

  vtkFieldData* field = grid->GetFieldData();
  vtkDataArray* surfaceIds = requireArray(field, "surface_ids", -1, path, "field");
  vtkDataArray* reflectances = requireArray(field, "surface_reflectance", -1, path, "field");
  auto* names = vtkStringArray::SafeDownCast(field->GetAbstractArray("surface_name"));
  auto* unit = vtkStringArray::SafeDownCast(field->GetAbstractArray("irradiance_unit"));
  const vtkIdType surfaces = surfaceIds->GetNumberOfTuples();
  if (!names || names->GetNumberOfValues() != surfaces ||
      reflectances->GetNumberOfTuples() != surfaces || !unit || unit->GetNumberOfValues() != 1)
    throw InputError(path, "", "has incomplete surface field data: not an isolux field file");
  for (vtkIdType k = 0; k < surfaces; ++k) {
    out.surfaceIds.push_back(static_cast<int>(surfaceIds->GetTuple1(k)));
    out.surfaceNames.push_back(names->GetValue(k));
    out.surfaceReflectances.push_back(reflectances->GetTuple1(k));
  }
  out.irradianceUnit = unit->GetValue(0);
  out.surfacePolygons = readPolygons(field, out.surfaceIds.size(), path);
  return out;
}

}  // namespace

void writeFieldVtu(const std::string& path, const std::vector<FieldSurface>& surfaces,
                   std::string_view irradianceUnit) {
  // The temporary first: a path that cannot be written fails before any work.
  AtomicFile file(path);
  writeGrid(buildGrid(surfaces, irradianceUnit), file);
}

FieldFile readFieldVtu(const std::string& path) {
  return fieldFileOf(readGrid(path), path);
}

namespace {

// The values of a point array (`components` per point) at each point, as
// probeFieldVtu documents; NaN off the field.
// `path` names the grid in messages; `cells`, if given, receives each
// point's cell (-1 off the field).
std::vector<double> probeArray(vtkUnstructuredGrid* grid, const std::string& path,
                               std::span<const Vec3d> points, std::span<const Vec3d> normals,
                               const char* arrayName, int components,
                               std::vector<long long>* cells = nullptr,
                               vtkSmartPointer<vtkStaticCellLocator>* cached = nullptr) {
  ISOLUX_CHECK(normals.empty() || normals.size() == points.size());
  if (cells) cells->assign(points.size(), -1);
  vtkDataArray* array = grid->GetPointData()->GetArray(arrayName);
  if (!array || array->GetNumberOfComponents() != components ||
      array->GetNumberOfTuples() != grid->GetNumberOfPoints()) {
    throw InputError(path, "",
                     std::string("has no point array '") + arrayName + "' of " +
                         std::to_string(components) + (components == 1 ? " value" : " values") +
                         " per point: not an isolux field file" +
                         (components == 3 ? " (or one written before colour)" : ""));
  }
  const std::size_t width = static_cast<std::size_t>(components);
  std::vector<double> out(points.size() * width, std::numeric_limits<double>::quiet_NaN());
  if (grid->GetNumberOfCells() == 0) return out;

  const double tolerance = 1e-6 * grid->GetLength();  // m: the bounding box's diagonal
  // The cell locator, built once per grid when the caller keeps it.
  vtkSmartPointer<vtkStaticCellLocator> built;
  vtkSmartPointer<vtkStaticCellLocator>& locator = cached ? *cached : built;
  if (!locator) {
    locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(grid);
    locator->BuildLocator();
  }
  vtkNew<vtkIdList> candidates;
  vtkNew<vtkGenericCell> cell;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double x[3] = {points[i].x, points[i].y, points[i].z};
    double box[6] = {x[0] - tolerance, x[0] + tolerance, x[1] - tolerance,
                     x[1] + tolerance, x[2] - tolerance, x[2] + tolerance};
    locator->FindCellsWithinBounds(box, candidates);
    double nearest = std::numeric_limits<double>::infinity();
    for (vtkIdType k = 0; k < candidates->GetNumberOfIds(); ++k) {
      grid->GetCell(candidates->GetId(k), cell);
      if (!normals.empty()) {
        // The cell's front normal from its corners (counter-clockwise from
        // the front): 0, 1 and the last corner (3 for quads, 2 for triangles).
        const int type = cell->GetCellType();
        const int last = type == VTK_TRIANGLE || type == VTK_QUADRATIC_TRIANGLE ? 2 : 3;
        double p0[3], p1[3], p3[3];
        cell->GetPoints()->GetPoint(0, p0);
        cell->GetPoints()->GetPoint(1, p1);
        cell->GetPoints()->GetPoint(last, p3);
        const Vec3d n = normalize(cross(Vec3d{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]},
                                        Vec3d{p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]}));
        if (dot(n, normals[i]) < 1 - 1e-6) continue;
      }
      // VTK's parametric coordinates of the point, kept within the cell, and
      // its shape functions there.
      double closest[3], pcoords[3], dist2, weights[9], at[3];
      int subId = 0;
      if (cell->EvaluatePosition(x, closest, subId, pcoords, dist2, weights) < 0) continue;
      pcoords[0] = std::clamp(pcoords[0], 0.0, 1.0);
      pcoords[1] = std::clamp(pcoords[1], 0.0, 1.0);
      pcoords[2] = 0;
      const int cellType = cell->GetCellType();
      if ((cellType == VTK_TRIANGLE || cellType == VTK_QUADRATIC_TRIANGLE) &&
          pcoords[0] + pcoords[1] > 1) {
        // A triangle's parameters also need r + s <= 1: the nearest such
        // point along the hypotenuse's normal.
        const double excess = 0.5 * (pcoords[0] + pcoords[1] - 1);
        pcoords[0] = std::clamp(pcoords[0] - excess, 0.0, 1.0);
        pcoords[1] = std::clamp(pcoords[1] - excess, 0.0, 1.0);
      }
      cell->EvaluateLocation(subId, pcoords, at, weights);
      const double d = std::hypot(x[0] - at[0], x[1] - at[1], x[2] - at[2]);
      if (d > tolerance || d >= nearest) continue;
      nearest = d;
      if (cells) (*cells)[i] = candidates->GetId(k);
      for (int c = 0; c < components; ++c) {
        double value = 0;
        for (int n = 0; n < static_cast<int>(cell->GetNumberOfPoints()); ++n)
          value += weights[n] * array->GetComponent(cell->GetPointId(n), c);
        out[i * width + static_cast<std::size_t>(c)] = value;
      }
    }
  }
  return out;
}

std::vector<Rgb> asRgb(const std::vector<double>& flat) {
  std::vector<Rgb> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

}  // namespace

std::vector<double> probeFieldVtu(const std::string& path, std::span<const Vec3d> points,
                                  std::span<const Vec3d> normals) {
  return probeArray(readGrid(path), path, points, normals, "irradiance", 1);
}

std::vector<Rgb> probeFieldVtuRgb(const std::string& path, std::span<const Vec3d> points,
                                  std::span<const Vec3d> normals) {
  return asRgb(probeArray(readGrid(path), path, points, normals, "irradiance_rgb", 3));
}

struct FieldGrid::Impl {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  vtkSmartPointer<vtkStaticCellLocator> locator;  // built by the first probe
  // VTK caches the grid's bounds and cell links on first use: one probe at
  // a time.
  std::mutex mutex;
};

FieldGrid::FieldGrid(const std::vector<FieldSurface>& surfaces, std::string_view irradianceUnit)
    : impl_(std::make_unique<Impl>()) {
  impl_->grid = buildGrid(surfaces, irradianceUnit);
}

FieldGrid::~FieldGrid() = default;
FieldGrid::FieldGrid(FieldGrid&&) noexcept = default;
FieldGrid& FieldGrid::operator=(FieldGrid&&) noexcept = default;

void FieldGrid::write(const std::string& path) const {
  AtomicFile file(path);
  writeGrid(impl_->grid, file);
}

FieldFile FieldGrid::contents() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return fieldFileOf(impl_->grid, "the field");
}

std::vector<double> FieldGrid::probe(std::span<const Vec3d> points, std::span<const Vec3d> normals,
                                     std::vector<long long>* cells) const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return probeArray(impl_->grid, "the field", points, normals, "irradiance", 1, cells,
                    &impl_->locator);
}

std::vector<Rgb> FieldGrid::probeRgb(std::span<const Vec3d> points,
                                     std::span<const Vec3d> normals) const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return asRgb(probeArray(impl_->grid, "the field", points, normals, "irradiance_rgb", 3, nullptr,
                          &impl_->locator));
}

}  // namespace isolux
