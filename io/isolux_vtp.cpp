// Isolux lines as VTK polydata (io/isolux_vtp.h).
#include "io/isolux_vtp.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>

#include "core/error.h"
#include "io/polydata_file.h"

namespace isolux {

namespace {

std::optional<IsolineCellType> isolineType(int vtkType) {
  switch (vtkType) {
    case 9:
      return IsolineCellType::kBilinearQuad;
    case 28:
      return IsolineCellType::kBiquadraticQuad;
    case 5:
      return IsolineCellType::kLinearTriangle;
    case 22:
      return IsolineCellType::kQuadraticTriangle;
    default:
      return std::nullopt;
  }
}

}  // namespace

std::vector<double> defaultIsoluxLevels(const FieldFile& field) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const FieldFile::Cell& cell : field.cells) {
    if (!cell.inside) continue;
    for (long long node : cell.nodes) {
      const double v = field.irradiance[static_cast<std::size_t>(node)];
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  return roundLevels(low, high);
}

std::vector<Isoline> fieldIsolines(const FieldFile& field, std::span<const double> levels,
                                   IsolineStats* stats) {
  std::vector<IsolineCell> cells;
  cells.reserve(field.cells.size());
  for (const FieldFile::Cell& cell : field.cells) {
    if (!cell.inside) continue;
    const std::optional<IsolineCellType> type = isolineType(cell.type);
    ISOLUX_CHECK(type && static_cast<int>(cell.nodes.size()) == nodeCount(*type));
    IsolineCell c;
    c.type = *type;
    c.surfaceId = cell.surfaceId;
    std::copy(cell.nodes.begin(), cell.nodes.end(), c.nodes.begin());
    cells.push_back(c);
  }
  return traceIsolines(field.points, field.irradiance, cells, levels, 1e-3, stats);
}

void writeIsoluxVtp(const std::string& path, const std::vector<Isoline>& lines,
                    const std::string& unit) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> level;
  vtkNew<vtkIntArray> surface;
  vtkNew<vtkUnsignedCharArray> closed;
  level->SetName("level");
  surface->SetName("surface_id");
  closed->SetName("closed");
  vtkNew<vtkIdList> ids;
  for (const Isoline& line : lines) {
    ids->Reset();
    for (const Vec3d& p : line.points)
      ids->InsertNextId(points->InsertNextPoint(p.x, p.y, p.z));
    cells->InsertNextCell(ids);
    level->InsertNextValue(line.level);
    surface->InsertNextValue(line.surfaceId);
    closed->InsertNextValue(line.closed ? 1 : 0);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(cells);
  data->GetCellData()->AddArray(level);
  data->GetCellData()->AddArray(surface);
  data->GetCellData()->AddArray(closed);
  data->GetCellData()->SetActiveScalars("level");
  vtkNew<vtkStringArray> unitArray;
  unitArray->SetName("irradiance_unit");
  unitArray->InsertNextValue(unit);
  data->GetFieldData()->AddArray(unitArray);

  polydata_file::write(data, path, "the isolux lines");
}

IsoluxFile readIsoluxVtp(const std::string& path) {
  const vtkSmartPointer<vtkXMLPolyDataReader> reader = polydata_file::read(path);
  vtkPolyData* data = reader->GetOutput();
  auto array = [&](const char* name) { return polydata_file::cellArray(data, name, path); };
  vtkDataArray* level = array("level");
  vtkDataArray* surface = array("surface_id");
  vtkDataArray* closed = array("closed");
  IsoluxFile out;
  auto* unit =
      vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("irradiance_unit"));
  if (!unit || unit->GetNumberOfValues() != 1)
    throw InputError(path, "", "has no field data 'irradiance_unit'");
  out.unit = unit->GetValue(0);
  vtkCellArray* cells = data->GetLines();
  vtkNew<vtkIdList> ids;
  cells->InitTraversal();
  for (vtkIdType c = 0; cells->GetNextCell(ids); ++c) {
    Isoline line;
    line.level = level->GetTuple1(c);
    line.surfaceId = static_cast<int>(surface->GetTuple1(c));
    line.closed = closed->GetTuple1(c) != 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double p[3];
      data->GetPoint(ids->GetId(k), p);
      line.points.push_back({p[0], p[1], p[2]});
    }
    out.lines.push_back(std::move(line));
  }
  return out;
}

}  // namespace isolux
