#include "io/discontinuities_vtp.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <filesystem>

#include "core/error.h"
#include "io/polydata_file.h"

namespace isolux {

void writeDiscontinuitiesVtp(const std::string& path, const std::vector<DiscontinuityLine>& lines) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> type, emitter, surface;
  vtkNew<vtkUnsignedCharArray> extremal;
  type->SetName("event_type");
  emitter->SetName("emitter");
  surface->SetName("surface_id");
  extremal->SetName("extremal");
  for (const DiscontinuityLine& l : lines) {
    const vtkIdType a = points->InsertNextPoint(l.a.x, l.a.y, l.a.z);
    const vtkIdType b = points->InsertNextPoint(l.b.x, l.b.y, l.b.z);
    const vtkIdType ids[] = {a, b};
    cells->InsertNextCell(2, ids);
    type->InsertNextValue(l.eventType);
    emitter->InsertNextValue(l.emitter);
    surface->InsertNextValue(l.surface);
    extremal->InsertNextValue(l.extremal ? 1 : 0);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(cells);
  data->GetCellData()->AddArray(type);
  data->GetCellData()->AddArray(extremal);
  data->GetCellData()->AddArray(emitter);
  data->GetCellData()->AddArray(surface);
  vtkNew<vtkStringArray> names;
  names->SetName("event_type_names");
  for (const char* n : {"EV", "VE", "D0"})
    names->InsertNextValue(n);
  data->GetFieldData()->AddArray(names);

  polydata_file::write(data, path, "the discontinuity lines");
}

std::vector<DiscontinuityLine> readDiscontinuitiesVtp(const std::string& path) {
  const vtkSmartPointer<vtkXMLPolyDataReader> reader = polydata_file::read(path);
  vtkPolyData* data = reader->GetOutput();
  auto array = [&](const char* name) { return polydata_file::cellArray(data, name, path); };
  vtkDataArray* type = array("event_type");
  vtkDataArray* extremal = array("extremal");
  vtkDataArray* emitter = array("emitter");
  vtkDataArray* surface = array("surface_id");
  std::vector<DiscontinuityLine> out;
  vtkCellArray* cells = data->GetLines();
  vtkNew<vtkIdList> ids;
  cells->InitTraversal();
  for (vtkIdType c = 0; cells->GetNextCell(ids); ++c) {
    if (ids->GetNumberOfIds() != 2) throw InputError(path, "", "has a line that is not a segment");
    double a[3], b[3];
    data->GetPoint(ids->GetId(0), a);
    data->GetPoint(ids->GetId(1), b);
    out.push_back({{a[0], a[1], a[2]},
                   {b[0], b[1], b[2]},
                   static_cast<int>(type->GetTuple1(c)),
                   extremal->GetTuple1(c) != 0,
                   static_cast<int>(emitter->GetTuple1(c)),
                   static_cast<int>(surface->GetTuple1(c))});
  }
  return out;
}

}  // namespace isolux
