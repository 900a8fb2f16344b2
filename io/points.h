// Receiver points (CSV in) and irradiance results (CSV out).
//
// Input, POINTS.csv: a header line that is exactly `x,y,z,nx,ny,nz` (spaces
// around names allowed), then one point per line: its position (m) and its
// front normal (any nonzero length; normalized on input). Blank lines and
// lines starting with `#` are skipped; a trailing CR (Windows line ends) and
// a UTF-8 byte-order mark are accepted. Numbers are decimal (std::from_chars:
// no NaN, no infinity, no trailing characters).
//
// Output: the same six columns plus `E`, the irradiance (W/m^2, or lx in
// photometric scenes), every number printed with %.17g so that it reads back
// as the same double.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vecmath.h"

namespace isolux {

struct ReceiverPoints {
  std::vector<Vec3d> positions;  // m
  std::vector<Vec3d> normals;    // unit, one per position
  std::size_t size() const { return positions.size(); }
};

// Reads POINTS.csv. Errors throw InputError(path, "line L, column C (nx)", ...)
// where the column is the 1-based field number.
ReceiverPoints readPoints(const std::string& path);
// The same from text in memory; `path` is used in messages.
ReceiverPoints parsePoints(std::string_view text, const std::string& path);

// The output CSV: header `x,y,z,nx,ny,nz,E` and one line per point.
// irradiance.size() must equal points.size().
std::string formatIrradianceCsv(const ReceiverPoints& points, std::span<const double> irradiance);

}  // namespace isolux
