// `isolux compare DIR REFERENCE.csv [--floor F] [--tolerance T] [--json]
//  [--out OUT]`: a solve's field (DIR/field.vtu) against a reference table
// (`isolux reference`), per surface: max and RMS relative error, and the
// points that differ by more than 3 standard errors plus the tolerance.
// See docs/cli.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/arguments.h"
#include "app/commands/commands.h"
#include "app/output.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/field_lookup.h"
#include "io/field_vtk.h"
#include "io/option_values.h"
#include "io/reference_csv.h"

namespace isolux {

namespace {

constexpr const char* kHelp =
    R"(Usage: isolux compare DIR REFERENCE.csv [--floor 0.01] [--tolerance 0.05]
                      [--part total|direct] [--json] [--out OUT]

A solve's irradiance (DIR/field.vtu, or a FIELD.vtu given directly)
against a reference table from 'isolux reference', surface by surface. Each
reference point is looked up on its own surface (surface_id) in the field,
as 'isolux render' does.

  DIR                  a directory written by 'isolux solve', or a .vtu file
  REFERENCE.csv        the reference table
  --floor F            relative errors are |E_solve - E_ref| / max(E_ref,
                       F x the mean E_ref of all points): points in the
                       dark do not dominate (default 0.01)
  --tolerance T        a point is 'beyond' when |E_solve - E_ref| >
                       3 SE + T x max(E_ref, floor) (default 0.05)
  --part direct        compare with the reference's direct part (E_direct)
                       instead of its total: for a solve without
                       --interreflection, to check the direct light alone
  --json               print JSON instead of the table
  --out OUT            write the result there (atomically) instead of to
                       standard output
  -h, --help           show this help

Per surface and for all points: the points, the mean reference and solved
E, the max and RMS relative error, the points beyond, the RMS of the
reference's own relative standard error (its noise is part of the RMS),
and the unlit points (reference exactly 0 with standard error 0: inside
closed geometry, or seeing only backs of surfaces), which are left out of
the other figures.
Exit status: 0 on success, 2 for bad input or usage, 1 for an internal
error.
)";

constexpr OptionSpec kOptions[] = {
    {"floor", true}, {"tolerance", true}, {"part", true}, {"json", false}, {"out", true}};

using Json = nlohmann::ordered_json;

struct Tally {
  std::size_t points = 0, missing = 0, beyond = 0, unlit = 0;
  double reference = 0, solved = 0;  // sums
  double maxRelative = 0, squaredRelative = 0, squaredNoise = 0;
  double unlitMaxSolve = 0;  // the largest solved value at an unlit point

  void add(double ref, double se, double value, double floor, double tolerance) {
    if (!std::isfinite(value)) {
      ++missing;
      return;
    }
    // No path brought any light (E = 0 with SE = 0): the point is inside
    // closed geometry (a floor under a box that has no bottom) or sees only
    // the backs of surfaces. Counted apart, so that a field that is
    // smooth across such a footprint does not dominate the figures.
    if (ref == 0 && se == 0) {
      ++unlit;
      unlitMaxSolve = std::max(unlitMaxSolve, value);
      return;
    }
    ++points;
    reference += ref;
    solved += value;
    const double scale = std::max(ref, floor), difference = std::abs(value - ref);
    const double relative = difference / scale;
    maxRelative = std::max(maxRelative, relative);
    squaredRelative += relative * relative;
    squaredNoise += (se / scale) * (se / scale);
    if (difference > 3 * se + tolerance * scale) ++beyond;
  }
  Json json() const {
    const double n = static_cast<double>(points);
    const auto mean = [&](double sum) { return points ? sum / n : 0.0; };
    return Json{{"points", points},
                {"missing", missing},
                {"reference_mean", mean(reference)},
                {"solve_mean", mean(solved)},
                {"max_relative_error", maxRelative},
                {"rms_relative_error", std::sqrt(mean(squaredRelative))},
                {"beyond", beyond},
                {"reference_rms_relative_se", std::sqrt(mean(squaredNoise))},
                {"unlit", unlit},
                {"unlit_max_solve", unlitMaxSolve}};
  }
};

// The table: one line per surface, then all points.
std::string formatTable(const Json& result) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "%s irradiance; floor %.6g %s, tolerance %.6g\n%8s  %-28s %6s %12s %12s %9s %9s "
                "%6s %8s %6s\n",
                result["part"].get<std::string>().c_str(), result["floor"].get<double>(),
                result["unit"].get<std::string>().c_str(), result["tolerance"].get<double>(),
                "surface", "name", "points", "reference", "solve", "max_rel", "rms_rel", "beyond",
                "ref_se", "unlit");
  out += line;
  const auto row = [&](const std::string& id, const std::string& name, const Json& t) {
    std::snprintf(
        line, sizeof line, "%8s  %-28.28s %6zu %12.6g %12.6g %8.2f%% %8.2f%% %6zu %7.2f%% %6zu\n",
        id.c_str(), name.c_str(), t["points"].get<std::size_t>(), t["reference_mean"].get<double>(),
        t["solve_mean"].get<double>(), 100 * t["max_relative_error"].get<double>(),
        100 * t["rms_relative_error"].get<double>(), t["beyond"].get<std::size_t>(),
        100 * t["reference_rms_relative_se"].get<double>(), t["unlit"].get<std::size_t>());
    out += line;
  };
  for (const Json& s : result["surfaces"])
    row(std::to_string(s["id"].get<int>()), s["name"].get<std::string>(), s);
  row("all", "", result["all"]);
  return out;
}

}  // namespace

int runCompare(std::span<const std::string> args) {
  const Arguments arguments = parseArguments(args, kOptions, "compare");
  if (printedHelp(arguments, kHelp)) return 0;
  if (arguments.positional.size() != 2) {
    throw UsageError("compare: expected DIR and REFERENCE.csv, got " +
                     std::to_string(arguments.positional.size()) +
                     " arguments (see 'isolux compare --help')");
  }
  double floorFraction = 0.01, tolerance = 0.05;
  if (const std::optional<std::string> text = arguments.value("floor")) {
    floorFraction = numberOption("compare", "floor", *text);
    if (!(floorFraction >= 0 && floorFraction < 1))
      throw UsageError("compare: --floor: expected a number in [0, 1), got " + *text);
  }
  if (const std::optional<std::string> text = arguments.value("tolerance")) {
    tolerance = numberOption("compare", "tolerance", *text);
    if (!(tolerance >= 0 && tolerance < 1))
      throw UsageError("compare: --tolerance: expected a number in [0, 1), got " + *text);
  }
  bool directPart = false;
  if (const std::optional<std::string> text = arguments.value("part")) {
    if (*text != "total" && *text != "direct")
      throw UsageError("compare: --part: expected 'total' or 'direct', got '" + *text + "'");
    directPart = *text == "direct";
  }
  std::string fieldPath = arguments.positional[0];
  if (fieldPath.size() < 4 || fieldPath.substr(fieldPath.size() - 4) != ".vtu")
    fieldPath += "/field.vtu";
  const std::string& referencePath = arguments.positional[1];
  const std::optional<std::string> outPath = arguments.value("out");
  if (outPath) {
    const std::string inputs[] = {fieldPath, referencePath};
    checkNotAnInput(*outPath, inputs);
  }
  ReferenceTable reference = readReferenceCsv(referencePath);
  if (reference.size() == 0) throw InputError(referencePath, "", "the table has no points");
  if (directPart) {
    if (reference.direct.empty())
      throw InputError(referencePath, "line 1",
                       "--part direct needs the columns E_direct and E_direct_standard_error");
    reference.irradiance = reference.direct;
    reference.standardError = reference.directStandardError;
  }
  const FieldFile field = readFieldVtu(fieldPath);
  const FieldLookup lookup(field, fieldPath);
  CommandOutput output(outPath);

  // The floor, from the mean reference value of all points.
  double mean = 0;
  for (double e : reference.irradiance)
    mean += e;
  mean /= static_cast<double>(reference.size());
  const double floor = floorFraction * mean;

  std::map<int, Tally> surfaces;
  Tally all;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const int id = reference.surfaceIds[i];
    const FieldSample sample = lookup.sample(id, reference.positions[i]);
    const double value =
        sample ? sample(field.irradiance) : std::numeric_limits<double>::quiet_NaN();
    surfaces[id].add(reference.irradiance[i], reference.standardError[i], value, floor, tolerance);
    all.add(reference.irradiance[i], reference.standardError[i], value, floor, tolerance);
  }
  Json result{{"field", fieldPath},
              {"reference", referencePath},
              {"unit", field.irradianceUnit},
              {"part", directPart ? "direct" : "total"},
              {"floor", floor},
              {"floor_fraction", floorFraction},
              {"tolerance", tolerance},
              {"surfaces", Json::array()}};
  for (const auto& [id, tally] : surfaces) {
    std::string name;
    for (std::size_t k = 0; k < field.surfaceIds.size(); ++k)
      if (field.surfaceIds[k] == id && k < field.surfaceNames.size()) name = field.surfaceNames[k];
    Json entry{{"id", id}, {"name", name}};
    entry.update(tally.json());
    result["surfaces"].push_back(entry);
  }
  result["all"] = all.json();
  output.write(arguments.flag("json") ? result.dump(2) + "\n" : formatTable(result));
  return 0;
}

}  // namespace isolux
