// The results of a scene's calculation surfaces after solveScene, the way
// lighting designers read them (EN 12464-1): the illuminance at the grid's
// points (solver/calculation_grid.h), its average, minimum and maximum
// there, the uniformities, and the certified minimum over the whole
// surface (solver/certified_minimum.h). Written by `isolux solve` as
// DIR/calculation.json and DIR/calculation.csv (docs/outputs.md).
//
// E is the total irradiance's Rec. 709 luminance (lux when the scene's
// units are photometric): the direct field (the shadowed receiver's
// triangles where it has them, else its structured reconstruction) plus
// the reflected light's field, as field.vtu holds for the scene's own
// receivers.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/scene.h"
#include "pipeline/scene_solve.h"
#include "solver/calculation_grid.h"
#include "solver/certified_minimum.h"

namespace isolux {

struct CalculationResult {
  std::string name;
  double area = 0;  // m^2
  CalculationGrid grid;
  std::vector<double> values;  // E at grid.points, W/m^2 (luminance)
  // Over the grid's points (NaN for a grid with no point):
  double average = 0, minimum = 0, maximum = 0;
  double uniformity() const { return minimum / average; }  // U0 = E_min / E_avg
  double minOverMax() const { return minimum / maximum; }  // E_min / E_max
  // Over the whole polygon; none where the cells carry no bound (the
  // uniform baselines).
  std::optional<CertifiedMinimum> certified;
  std::optional<CalculationRequirements> requirements;  // the scene's, if any
};

// A requirement against what the solve achieved on the grid (EN 12464-1's
// reading: the statistics over the grid's points).
struct RequirementCheck {
  double required = 0, achieved = 0;
  bool met = false;  // achieved >= required
};

struct RequirementsCheck {
  std::optional<RequirementCheck> average, minimum, uniformity;
  // The required minimum against the certified one over the whole polygon
  // (none without a requirement on E_min or a certified interval): met
  // everywhere when the interval's lower end reaches it, not met somewhere
  // when its upper end falls below it, else undecided at this tolerance.
  enum class Everywhere { kMet, kNotMet, kUndecided };
  std::optional<Everywhere> minimumEverywhere;
  bool met() const;  // every requirement given is met on the grid
};

// The result's requirements checked; none without requirements.
std::optional<RequirementsCheck> checkRequirements(const CalculationResult& result);

// The grid of each of scene.calculationSurfaces, in order; throws InputError
// naming the surface when its grid would have too many cells or no point.
std::vector<CalculationGrid> calculationGrids(const Scene& scene);

// The results of scene.calculationSurfaces[c] for every c, which were solved
// as solution.receivers[first + c] (calculationReceivers appended to the
// scene's receivers), on `grids` (calculationGrids). `certify`: the cells
// carry error bounds (the structured method; the uniform baselines' cells
// claim none), so the certified minimum is computed.
std::vector<CalculationResult> calculationResults(const Scene& scene, const SceneSolution& solution,
                                                  std::size_t first,
                                                  std::span<const CalculationGrid> grids,
                                                  bool certify);

// E at `points` of solution.receivers[k] (its direct and reflected fields).
std::vector<double> receiverIlluminance(const SceneSolution& solution, std::size_t k,
                                        std::span<const Vec3d> points);

// E at the pixel centres of a width x height raster over `frame`'s
// rectangle, for plans: pixel (x, y) at s = (x + 0.5) / width, t = 1 - (y +
// 0.5) / height (row 0 along the rectangle's far side, t = 1); NaN outside
// `polygon`. Receiver k's fields as receiverIlluminance, a shadowed one's
// triangles rasterized.
std::vector<double> receiverRaster(const SceneSolution& solution, std::size_t k,
                                   const FaceFrame& frame, std::span<const Vec3d> polygon,
                                   int width, int height);

}  // namespace isolux
