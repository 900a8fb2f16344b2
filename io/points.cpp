// Receiver points CSV in, irradiance CSV out (io/points.h).
#include "io/points.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "io/csv_fields.h"
#include "io/read_file.h"

namespace isolux {

namespace {

constexpr std::array<std::string_view, 6> kColumns = {"x", "y", "z", "nx", "ny", "nz"};

std::string lineName(std::size_t line) {
  return "line " + std::to_string(line);
}

// One field, strictly: the whole field must be a finite decimal number.
double parseNumber(std::string_view field, const std::string& path, std::size_t line,
                   std::size_t column) {
  const std::string place = lineName(line) + ", column " + std::to_string(column + 1) + " (" +
                            std::string(kColumns[column]) + ")";
  if (field.empty()) throw InputError(path, place, "empty value; expected a number");
  double value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec == std::errc::invalid_argument || end != field.data() + field.size())
    throw InputError(path, place, "'" + std::string(field) + "' is not a number");
  if (ec == std::errc::result_out_of_range) {
    // from_chars reports underflow and overflow alike and leaves `value`
    // unset; strtod tells them apart (tiny values round to 0 or a subnormal,
    // which is what the user wrote, to the precision of a double).
    value = std::strtod(std::string(field).c_str(), nullptr);
  }
  if (!std::isfinite(value)) {
    throw InputError(path, place,
                     "'" + std::string(field) +
                         "' is not a finite number (NaN, infinity or "
                         "beyond the range of a double)");
  }
  return value;
}

}  // namespace

ReceiverPoints parsePoints(std::string_view text, const std::string& path) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
  ReceiverPoints points;
  bool sawHeader = false;
  csv::forEachRecord(text, [&](std::size_t lineNumber, std::string_view content,
                               const std::vector<std::string_view>& fields) {
    if (!sawHeader) {
      bool matches = fields.size() == kColumns.size();
      for (std::size_t i = 0; matches && i < fields.size(); ++i)
        matches = fields[i] == kColumns[i];
      if (!matches) {
        throw InputError(
            path, lineName(lineNumber),
            "the header must be exactly x,y,z,nx,ny,nz, not '" + std::string(content) + "'");
      }
      sawHeader = true;
      return;
    }
    if (fields.size() != kColumns.size()) {
      throw InputError(
          path, lineName(lineNumber),
          "expected 6 values (x,y,z,nx,ny,nz), found " + std::to_string(fields.size()));
    }
    std::array<double, 6> v;
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = parseNumber(fields[i], path, lineNumber, i);

    // Scale before normalizing so that tiny normals do not underflow.
    const Vec3d normal{v[3], v[4], v[5]};
    const double scale = maxAbsComponent(normal);
    if (!(scale > 0))
      throw InputError(path, lineName(lineNumber) + ", columns 4-6 (nx, ny, nz)",
                       "the normal is zero");
    points.positions.push_back({v[0], v[1], v[2]});
    points.normals.push_back(normalize(normal / scale));
  });
  if (!sawHeader) throw InputError(path, "", "no header line; expected x,y,z,nx,ny,nz");
  return points;
}

ReceiverPoints readPoints(const std::string& path) {
  return parsePoints(readTextFile(path), path);
}

std::string formatIrradianceCsv(const ReceiverPoints& points, std::span<const double> irradiance) {
  ISOLUX_CHECK_EQ(points.size(), irradiance.size());
  std::string out = "x,y,z,nx,ny,nz,E\n";
  out.reserve(out.size() + points.size() * 7 * 25);
  char buffer[7 * 32];
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d& p = points.positions[i];
    const Vec3d& n = points.normals[i];
    const int length =
        std::snprintf(buffer, sizeof buffer, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p.x,
                      p.y, p.z, n.x, n.y, n.z, irradiance[i]);
    ISOLUX_CHECK(length > 0 && static_cast<std::size_t>(length) < sizeof buffer);
    out.append(buffer, static_cast<std::size_t>(length));
  }
  return out;
}

}  // namespace isolux
