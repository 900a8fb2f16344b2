// `isolux solve`'s results on the scene's calculation surfaces
// (pipeline/calculation.h) as DIR/calculation.json and DIR/calculation.csv
// (docs/outputs.md).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

#include "pipeline/calculation.h"

namespace isolux {

// {"unit", "surfaces": [{"name", "area", "grid", "E_avg", "E_min", "E_max",
// "U0", "E_min_over_E_max", "E_min_certified", "requirements", "plan"}]};
// `plans[c]` the file name of surface c's plan (pipeline/calculation_plan.h).
nlohmann::json calculationJson(std::span<const CalculationResult> results, std::string_view unit,
                               std::span<const std::string> plans);

// One line per grid point: surface,x,y,z,E (the name quoted as CSV needs).
std::string calculationCsv(std::span<const CalculationResult> results);

}  // namespace isolux
