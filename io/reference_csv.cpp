// Reference tables in (io/reference_csv.h).
#include "io/reference_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "io/csv_fields.h"
#include "io/read_file.h"

namespace isolux {

namespace {

constexpr std::array<std::string_view, 9> kRequired = {
    "surface_id", "x", "y", "z", "nx", "ny", "nz", "E", "E_standard_error"};

double parseNumber(std::string_view field, const std::string& path, const std::string& place) {
  double value = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || ec != std::errc() || end != field.data() + field.size() ||
      !std::isfinite(value))
    throw InputError(path, place, "'" + std::string(field) + "' is not a finite number");
  return value;
}

}  // namespace

ReferenceTable parseReferenceCsv(std::string_view text, const std::string& path) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
  ReferenceTable table;
  std::vector<std::string_view> header;
  std::array<std::size_t, kRequired.size()> columnOf{};
  std::optional<std::size_t> directColumn, directErrorColumn;
  csv::forEachRecord(text, [&](std::size_t lineNumber, std::string_view,
                               const std::vector<std::string_view>& fields) {
    const std::string place = "line " + std::to_string(lineNumber);
    if (header.empty()) {
      // The header: find each required column.
      header = fields;
      for (std::size_t k = 0; k < kRequired.size(); ++k) {
        const auto at = std::find(header.begin(), header.end(), kRequired[k]);
        if (at == header.end())
          throw InputError(path, place,
                           "the header has no column '" + std::string(kRequired[k]) +
                               "' (a reference table from 'isolux reference' has it)");
        columnOf[k] = static_cast<std::size_t>(at - header.begin());
      }
      const auto direct = std::find(header.begin(), header.end(), "E_direct");
      const auto directError = std::find(header.begin(), header.end(), "E_direct_standard_error");
      if (direct != header.end() && directError != header.end()) {
        directColumn = static_cast<std::size_t>(direct - header.begin());
        directErrorColumn = static_cast<std::size_t>(directError - header.begin());
      }
      return;
    }
    if (fields.size() != header.size())
      throw InputError(path, place,
                       "expected " + std::to_string(header.size()) +
                           " values, as the header, found " + std::to_string(fields.size()));
    std::array<double, kRequired.size()> v{};
    for (std::size_t k = 0; k < kRequired.size(); ++k)
      v[k] = parseNumber(fields[columnOf[k]], path,
                         place + ", column " + std::to_string(columnOf[k] + 1) + " (" +
                             std::string(kRequired[k]) + ")");
    if (!(v[0] >= 0 && v[0] <= 2147483647.0 && v[0] == std::floor(v[0])))
      throw InputError(path,
                       place + ", column " + std::to_string(columnOf[0] + 1) + " (surface_id)",
                       "expected a non-negative integer");
    const Vec3d normal{v[4], v[5], v[6]};
    const double scale = maxAbsComponent(normal);
    if (!(scale > 0)) throw InputError(path, place, "the normal (nx, ny, nz) is zero");
    if (v[8] < 0)
      throw InputError(
          path, place + ", column " + std::to_string(columnOf[8] + 1) + " (E_standard_error)",
          "a standard error cannot be negative");
    table.surfaceIds.push_back(static_cast<int>(v[0]));
    table.positions.push_back({v[1], v[2], v[3]});
    table.normals.push_back(normalize(normal / scale));
    table.irradiance.push_back(v[7]);
    table.standardError.push_back(v[8]);
    if (directColumn) {
      const auto column = [&](std::size_t c, const char* name) {
        return parseNumber(fields[c], path,
                           place + ", column " + std::to_string(c + 1) + " (" + name + ")");
      };
      table.direct.push_back(column(*directColumn, "E_direct"));
      table.directStandardError.push_back(column(*directErrorColumn, "E_direct_standard_error"));
    }
  });
  if (header.empty()) throw InputError(path, "", "no header line: not a reference table");
  return table;
}

ReferenceTable readReferenceCsv(const std::string& path) {
  return parseReferenceCsv(readTextFile(path), path);
}

}  // namespace isolux
