// Reference tables (`isolux reference`, read by `isolux compare`): CSV with
// a header of named columns, then one point per line. Lines that are blank
// or start with `#` are skipped (the writer puts how the table was made in
// such lines). The columns surface_id, x, y, z, nx, ny, nz, E and
// E_standard_error are required, in any order; E_direct and
// E_direct_standard_error are read when both are there; others (the RGB
// channels, ...) are allowed and not read. Numbers are finite decimals;
// surface_id a non-negative integer; the normal nonzero (normalized on
// input).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/vecmath.h"

namespace isolux {

struct ReferenceTable {
  std::vector<int> surfaceIds;     // the receiver of each point (field.vtu's surface_id)
  std::vector<Vec3d> positions;    // m
  std::vector<Vec3d> normals;      // unit
  std::vector<double> irradiance;  // E: the total irradiance's luminance, W/m^2 (lx)
  std::vector<double> standardError;
  // E_direct and its standard error, when the table has them (else empty).
  std::vector<double> direct, directStandardError;
  std::size_t size() const { return positions.size(); }
};

// Reads a reference table. Errors throw InputError(path, "line L, column C
// (name)", ...), or (path, "line L", ...) for a bad header or field count.
ReferenceTable readReferenceCsv(const std::string& path);
// The same from text in memory; `path` is used in messages.
ReferenceTable parseReferenceCsv(std::string_view text, const std::string& path);

}  // namespace isolux
