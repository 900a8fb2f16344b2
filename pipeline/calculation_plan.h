// The plan of a calculation surface, the way designers' reports show one
// (docs/outputs.md): the surface in false colour (viridis, io/colour_map.h)
// seen from its front with the grid's long edge across, its outline, the
// grid points with their values where the cells are large enough to print
// them, the isolux lines labelled with their levels, a legend in the
// scene's unit and the statistics in a box below.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/calculation.h"
#include "solver/isolines.h"

namespace isolux {

// The map's size in pixels for a grid: its frame's rectangle at most 640 x
// 480, the aspect ratio kept.
struct PlanSize {
  int width = 0, height = 0;
};
PlanSize planSize(const CalculationGrid& grid);

// Writes the PNG (io/image.h, atomically). `raster`: E at the map's pixel
// centres, planSize's width x height, NaN outside the polygon
// (receiverRaster over result.grid.frame). `isolines`: the surface's
// isolux lines (planIsolines), drawn inside the polygon, each long enough
// labelled with its level.
void writeCalculationPlan(const std::string& path, const CalculationResult& result,
                          std::span<const Vec3d> polygon, std::span<const double> raster,
                          std::string_view unit, std::span<const Isoline> isolines = {});

// The same plan as an SVG document (the false colour an embedded PNG of
// the map; the outline, grid values, isolux lines and their labels, legend
// and statistics as vector shapes and text), for reports that scale it.
std::string calculationPlanSvg(const CalculationResult& result, std::span<const Vec3d> polygon,
                               std::span<const double> raster, std::string_view unit,
                               std::span<const Isoline> isolines = {});

// The isolux lines of a plan: round levels over the grid's range
// (roundLevels(E_min, E_max)) traced exactly on the surface's own cells
// (solver/isolines.h), receiver k of `solution`, as isolux.vtp traces the
// scene's.
std::vector<Isoline> planIsolines(const SceneSolution& solution, std::size_t k,
                                  const CalculationResult& result, std::string_view unit);

}  // namespace isolux
