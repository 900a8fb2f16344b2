// Polydata files of lines (discontinuities.vtp, isolux.vtp): the writing
// and reading both share. Internal to io/: it includes VTK, so only the
// .cpp files that write such files include it.
#pragma once

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "io/atomic_file.h"

namespace isolux::polydata_file {

// `data` into `path` atomically: binary, appended, zlib-compressed. `what`
// names the contents in the error ("the isolux lines").
inline void write(vtkPolyData* data, const std::string& path, const char* what) {
  AtomicFile file(path);
  vtkSmartPointer<vtkXMLPolyDataWriter> writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(file.temporaryPath().c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw InputError(path, "", std::string("cannot write ") + what);
  file.commit();
}

// A file written by write(): the reader holds the data.
inline vtkSmartPointer<vtkXMLPolyDataReader> read(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "cannot open: no such file");
  vtkSmartPointer<vtkXMLPolyDataReader> reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader;
}

// The cell array `name` of `data`; an InputError naming `path` without it.
inline vtkDataArray* cellArray(vtkPolyData* data, const char* name, const std::string& path) {
  auto* a = vtkArrayDownCast<vtkDataArray>(data->GetCellData()->GetArray(name));
  if (!a) throw InputError(path, "", std::string("has no cell array '") + name + "'");
  return a;
}

}  // namespace isolux::polydata_file
