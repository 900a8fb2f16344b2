// Isolux lines of a field file (DIR/isolux.vtp, docs/outputs.md): the level
// sets of the field's own cell interpolants (solver/isolines.h) as VTK
// polydata polylines, for ParaView, whose own contours of higher-order cells
// are jagged.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "io/field_vtk.h"
#include "solver/isolines.h"

namespace isolux {

// The levels `isolux solve` draws by default: roundLevels over the range of
// `irradiance` on the cells inside their surfaces.
std::vector<double> defaultIsoluxLevels(const FieldFile& field);

// The lines of `levels` on the field's cells inside their surfaces (cells
// with inside = 0 are skipped), on its point array `irradiance` (direct
// plus reflected; luminance for colour).
std::vector<Isoline> fieldIsolines(const FieldFile& field, std::span<const double> levels,
                                   IsolineStats* stats = nullptr);

// Writes the lines atomically (io/atomic_file.h), binary, zlib-compressed:
// one polyline cell per line, cell data `level` (in `unit`), `surface_id`
// and `closed` (1 when the line's last point is its first); field data
// `irradiance_unit`. Throws InputError(path, ...) if it cannot be written.
void writeIsoluxVtp(const std::string& path, const std::vector<Isoline>& lines,
                    const std::string& unit);

struct IsoluxFile {
  std::vector<Isoline> lines;
  std::string unit;
};
// Reads such a file back (for tests and tools).
IsoluxFile readIsoluxVtp(const std::string& path);

}  // namespace isolux
