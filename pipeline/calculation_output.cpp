#include "pipeline/calculation_output.h"

#include <cmath>
#include <cstdio>

namespace isolux {

namespace {

using Json = nlohmann::json;

// A number, or null where it is not one (U0 of a dark surface: 0 / 0).
Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json point(const Vec3d& p) {
  return Json::array({p.x, p.y, p.z});
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

Json requirementJson(const std::optional<RequirementCheck>& c) {
  if (!c) return nullptr;
  return {{"required", c->required}, {"achieved", number(c->achieved)}, {"met", c->met}};
}

// {"met", "E_avg", "E_min", "U0"}: each {"required", "achieved", "met"} or
// null where not required; E_min also "everywhere".
Json requirementsJson(const CalculationResult& r) {
  const std::optional<RequirementsCheck> check = checkRequirements(r);
  if (!check) return nullptr;
  Json minimum = requirementJson(check->minimum);
  if (check->minimum) {
    using E = RequirementsCheck::Everywhere;
    minimum["everywhere"] = !check->minimumEverywhere                 ? Json(nullptr)
                            : *check->minimumEverywhere == E::kMet    ? Json("met")
                            : *check->minimumEverywhere == E::kNotMet ? Json("not met")
                                                                      : Json("undecided");
  }
  return {{"met", check->met()},
          {"E_avg", requirementJson(check->average)},
          {"E_min", std::move(minimum)},
          {"U0", requirementJson(check->uniformity)}};
}

}  // namespace

Json calculationJson(std::span<const CalculationResult> results, std::string_view unit,
                     std::span<const std::string> plans) {
  Json surfaces = Json::array();
  for (std::size_t c = 0; c < results.size(); ++c) {
    const CalculationResult& r = results[c];
    Json certified = nullptr;
    if (r.certified)
      certified = {{"lower", r.certified->lower},
                   {"upper", r.certified->upper},
                   {"where", point(r.certified->where)},
                   {"pieces", r.certified->pieces},
                   {"refined_cells", r.certified->refinedCells}};
    surfaces.push_back({{"name", r.name},
                        {"area", r.area},
                        {"grid",
                         {{"spacing", r.grid.spacing},
                          {"cells", Json::array({r.grid.cellsU, r.grid.cellsV})},
                          {"cell_size", Json::array({r.grid.cellU, r.grid.cellV})},
                          {"points", r.grid.points.size()}}},
                        {"E_avg", number(r.average)},
                        {"E_min", number(r.minimum)},
                        {"E_max", number(r.maximum)},
                        {"U0", number(r.uniformity())},
                        {"E_min_over_E_max", number(r.minOverMax())},
                        {"E_min_certified", std::move(certified)},
                        {"requirements", requirementsJson(r)},
                        {"plan", plans[c]},
                        {"plan_svg", plans[c].substr(0, plans[c].size() - 4) + ".svg"}});
  }
  return {{"unit", unit}, {"surfaces", std::move(surfaces)}};
}

std::string calculationCsv(std::span<const CalculationResult> results) {
  std::string out = "surface,x,y,z,E\n";
  char line[160];
  for (const CalculationResult& r : results) {
    const std::string name = csvField(r.name);
    for (std::size_t i = 0; i < r.values.size(); ++i) {
      const Vec3d& p = r.grid.points[i];
      std::snprintf(line, sizeof line, ",%.17g,%.17g,%.17g,%.17g\n", p.x, p.y, p.z, r.values[i]);
      out += name;
      out += line;
    }
  }
  return out;
}

}  // namespace isolux
