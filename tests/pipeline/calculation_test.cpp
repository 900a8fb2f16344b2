// Calculation surfaces through the scene-level solve, as `isolux solve`
// runs them: they block nothing (a floor under one is lit as without it,
// and the enclosure holding one needs no visibility), they get direct and
// reflected light, the energy balance does not count what they receive,
// and their statistics match the closed forms of a square source parallel
// over a plane.
#include "pipeline/calculation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/polygon.h"
#include "io/receivers.h"
#include "pipeline/calculation_plan.h"
#include "pipeline/occlusion.h"
#include "pipeline/scene_solve.h"
#include "sampling/irradiance.h"
#include "tests/pipeline/scene_surfaces.h"

namespace isolux {
namespace {

constexpr double kPi = std::numbers::pi;

using test::polygon;

std::vector<Vec3d> up(double x0, double y0, double x1, double y1, double z) {
  return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
}
std::vector<Vec3d> down(double x0, double y0, double x1, double y1, double z) {
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

void addCalculation(Scene& scene, std::string name, std::vector<Vec3d> polygon,
                    std::optional<double> spacing = std::nullopt) {
  CalculationSurface c;
  c.name = std::move(name);
  c.polygon = std::move(polygon);
  c.normal = normalize(newellNormal(c.polygon));
  c.spacing = spacing;
  c.place = "calculation surface '" + c.name + "'";
  scene.calculationSurfaces.push_back(std::move(c));
}

struct Solved {
  SceneSolution solution;
  std::size_t first = 0;  // the first calculation receiver
  std::vector<CalculationResult> results;
};

Solved solve(const Scene& scene, const SceneSolveOptions& options) {
  std::vector<Receiver> receivers = receiversOf(scene);
  Solved run;
  run.first = receivers.size();
  for (Receiver& r : calculationReceivers(scene))
    receivers.push_back(std::move(r));
  const std::vector<CalculationGrid> grids = calculationGrids(scene);
  run.solution = solveScene(scene, std::move(receivers), options);
  run.results = calculationResults(scene, run.solution, run.first, grids, true);
  return run;
}

// G = E / L under a corner of an a x b rectangle parallel at height h.
double cornerFactor(double a, double b, double h) {
  const double A = a / h, B = b / h;
  return 0.5 * (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B)));
}

// Directly opposed equal rectangles a x b at distance h: the form factor.
double opposedFactor(double a, double b, double h) {
  const double X = a / h, Y = b / h;
  const double x1 = std::sqrt(1 + X * X), y1 = std::sqrt(1 + Y * Y);
  return 2 / (kPi * X * Y) *
         (std::log(x1 * y1 / std::sqrt(1 + X * X + Y * Y)) + X * y1 * std::atan(X / y1) +
          Y * x1 * std::atan(Y / x1) - X * std::atan(X) - Y * std::atan(Y));
}

TEST(Calculation, SquareSourceOverAPlaneMatchesTheClosedForms) {
  // A 1 m square lamp of L = 100 W/(m^2 sr) at z = 2 over a black floor;
  // the calculation surface is the 1 m square 1 m under it, 5 cm cells.
  const double L = 100, tolerance = 0.05;
  Scene scene;
  scene.surfaces.push_back(polygon("lamp", down(0, 0, 1, 1, 2), 0, L));
  scene.surfaces.push_back(polygon("floor", up(-3, -3, 4, 4, 0), 0));
  addCalculation(scene, "under the lamp", up(0, 0, 1, 1, 1), 0.05);
  SceneSolveOptions options;
  options.direct.tolerance = tolerance;
  const Solved run = solve(scene, options);
  ASSERT_EQ(run.results.size(), 1u);
  const CalculationResult& r = run.results[0];
  EXPECT_EQ(r.name, "under the lamp");
  EXPECT_DOUBLE_EQ(r.area, 1);
  ASSERT_EQ(r.grid.points.size(), 400u);

  // E_avg: the flux over the area, pi L F of the opposed squares; the
  // grid's mean is the midpoint rule of that integral (within 0.1% at 5 cm
  // here) on a reconstruction within the tolerance.
  const double average = L * kPi * opposedFactor(1, 1, 1);
  EXPECT_NEAR(r.average, average, tolerance * average);
  EXPECT_NEAR(r.average, average, 0.01 * average);
  // E_min at the grid's corner points, the cells' centres nearest the
  // corners (2.5 cm in): the four corner rectangles of the source there.
  const double c = 0.025;
  const double cornerPoint = L * (cornerFactor(c, c, 1) + cornerFactor(1 - c, c, 1) +
                                  cornerFactor(c, 1 - c, 1) + cornerFactor(1 - c, 1 - c, 1));
  EXPECT_NEAR(r.minimum, cornerPoint, tolerance * cornerPoint);
  // E_max at the centre points (2.5 cm off the middle).
  const double centre = L * 4 * cornerFactor(0.5, 0.5, 1);
  EXPECT_NEAR(r.maximum, centre, tolerance * centre);
  EXPECT_LT(r.maximum, centre);
  EXPECT_DOUBLE_EQ(r.uniformity(), r.minimum / r.average);
  EXPECT_DOUBLE_EQ(r.minOverMax(), r.minimum / r.maximum);

  // The certified minimum holds the true one, at the corners, which no
  // grid point reaches, and is narrower than the tolerance.
  const double corner = L * cornerFactor(1, 1, 1);
  ASSERT_LT(corner, r.minimum * (1 - tolerance));
  ASSERT_TRUE(r.certified);
  EXPECT_LE(r.certified->lower, corner);
  EXPECT_GE(r.certified->upper, corner);
  EXPECT_LT(r.certified->upper - r.certified->lower, tolerance * corner);
}

// The plan's isolux lines: at most 8 round levels within the grid's range,
// each vertex on its level of the surface's own field (what the grid's
// values are read from), and so within the tolerance of the exact light.
TEST(Calculation, ThePlansIsoluxLinesLieOnTheirLevels) {
  const double L = 100, tolerance = 0.05;
  Scene scene;
  scene.surfaces.push_back(polygon("lamp", down(0, 0, 1, 1, 2), 0, L));
  scene.surfaces.push_back(polygon("floor", up(-3, -3, 4, 4, 0), 0));
  addCalculation(scene, "wide", up(-1.5, -1.5, 2.5, 2.5, 1));
  SceneSolveOptions options;
  options.direct.tolerance = tolerance;
  const Solved run = solve(scene, options);
  const CalculationResult& r = run.results[0];
  const std::vector<Isoline> lines = planIsolines(run.solution, run.first, r, "W/m^2");
  ASSERT_FALSE(lines.empty());
  std::vector<double> levels;
  for (const Isoline& line : lines)
    if (levels.empty() || line.level != levels.back()) levels.push_back(line.level);
  EXPECT_LE(levels.size(), 8u);
  EXPECT_GE(levels.size(), 4u);
  const double step = levels[1] - levels[0];
  for (double level : levels) {
    EXPECT_GT(level, r.minimum);
    EXPECT_LT(level, r.maximum);
    EXPECT_NEAR(level / step, std::round(level / step), 1e-9) << level;
  }
  const std::vector<Vec3d> lamp = down(0, 0, 1, 1, 2);
  for (const Isoline& line : lines) {
    const std::vector<double> field = receiverIlluminance(run.solution, run.first, line.points);
    for (std::size_t k = 0; k < line.points.size(); ++k) {
      ASSERT_NEAR(field[k], line.level, 1e-6 * line.level) << line.points[k].x;
      const double exact = L * polygonFactor(lamp, {0, 0, -1}, line.points[k], {0, 0, 1});
      ASSERT_NEAR(exact, line.level, tolerance * line.level) << line.points[k].x;
    }
  }
}

// An open room: a floor, a desk whose top shadows the floor (so the zone
// needs visibility) and a ceiling lamp; reflectances above zero.
Scene deskScene() {
  Scene scene;
  scene.surfaces.push_back(polygon("lamp", down(1.2, 1.2, 1.8, 1.8, 2.8), 0, 500));
  scene.surfaces.push_back(polygon("floor", up(0, 0, 3, 3, 0), 0.3));
  scene.surfaces.push_back(polygon("desk", up(0.9, 1.0, 2.1, 2.0, 0.75), 0.4));
  scene.surfaces.push_back(polygon("desk under", down(0.9, 1.0, 2.1, 2.0, 0.72), 0.4));
  return scene;
}

TEST(Calculation, APlaneBetweenLampAndFloorBlocksNothing) {
  const Scene without = deskScene();
  Scene with = deskScene();
  // At 1 m over the whole floor: between the lamp and everything else.
  addCalculation(with, "working plane", up(0, 0, 3, 3, 1.0));
  SceneSolveOptions options;
  options.direct.tolerance = 0.05;
  const Solved a = solve(without, options), b = solve(with, options);
  ASSERT_EQ(b.first, a.solution.receivers.size());
  ASSERT_TRUE(a.solution.shadows && b.solution.shadows);

  // The floor (receiver 0): the same direct light, the desk's shadow and
  // no other, and the same reflected light to the refinement's tolerance.
  std::vector<Vec3d> points;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j)
      points.push_back({0.1 + 0.2 * i, 0.1 + 0.2 * j, 0});
  const std::size_t floor = 0;
  ASSERT_EQ(a.solution.receivers[floor].name, "floor");
  ASSERT_TRUE(a.solution.shadows->meshes[floor] && b.solution.shadows->meshes[floor]);
  EXPECT_EQ(a.solution.shadows->meshes[floor]->irradiance,
            b.solution.shadows->meshes[floor]->irradiance);
  const std::vector<double> ea = receiverIlluminance(a.solution, floor, points);
  const std::vector<double> eb = receiverIlluminance(b.solution, floor, points);
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_NEAR(eb[i], ea[i], 0.01 * ea[i] + 1e-9) << points[i].x << ", " << points[i].y;

  // The plane itself: nothing between it and the lamp, nothing reflecting
  // in front of it (the lamp reflects nothing): the kernel's direct light.
  ASSERT_EQ(b.results.size(), 1u);
  const CalculationResult& r = b.results[0];
  const std::vector<Emitter> lamp = with.emitters();
  for (std::size_t i = 0; i < r.grid.points.size(); i += 7) {
    const double exact = irradiance(lamp, r.grid.points[i], {0, 0, 1});
    EXPECT_NEAR(r.values[i], exact, 0.05 * exact) << i;
  }
  ASSERT_TRUE(r.certified);
  EXPECT_LE(r.certified->lower, r.minimum);
}

TEST(Calculation, OnAReceiversPlaneItGetsTheReceiversLight) {
  // A calculation surface over the desk top, in its plane: the same
  // polygon, the same light from above (the desk is edge-on to it, no
  // blocker), the same reflected light: the same values as the desk's own
  // field, a metamorphic check of the whole path (reconstruction, shadows,
  // gather, lookup).
  Scene scene = deskScene();
  addCalculation(scene, "desk area", up(0.9, 1.0, 2.1, 2.0, 0.75), 0.1);
  SceneSolveOptions options;
  options.direct.tolerance = 0.05;
  const Solved run = solve(scene, options);
  std::size_t desk = 0;
  while (run.solution.receivers[desk].name != "desk")
    ++desk;
  const CalculationResult& r = run.results[0];
  ASSERT_EQ(r.grid.points.size(), 120u);
  const std::vector<double> own = receiverIlluminance(run.solution, desk, r.grid.points);
  for (std::size_t i = 0; i < own.size(); ++i)
    EXPECT_NEAR(r.values[i], own[i], 1e-6 * own[i]) << i;
}

TEST(Calculation, AShelfShadowsAPlaneUnderIt) {
  // A lamp and a shelf facing it form a convex enclosure (no visibility
  // needed for them), but the plane under the shelf lies behind the
  // shelf's plane: it must be solved with its shadow. The shelf (0.2 m at
  // 1.5 m) hides part of the lamp (0.6 m at 2.8 m) from the plane at 0:
  // penumbra only, the minimum in it, between grid points.
  const double L = 1000;
  Scene scene;
  scene.surfaces.push_back(polygon("lamp", down(1.2, 1.2, 1.8, 1.8, 2.8), 0, L));
  scene.surfaces.push_back(polygon("shelf", up(1.4, 1.4, 1.6, 1.6, 1.5), 0));
  addCalculation(scene, "floor area", up(1, 1, 2, 2, 0), 0.1);
  SceneSolveOptions options;
  options.direct.tolerance = 0.05;
  const Solved run = solve(scene, options);
  ASSERT_EQ(run.results.size(), 1u);
  ASSERT_TRUE(run.solution.shadows);
  ASSERT_TRUE(run.solution.shadows->meshes[run.first]);
  const CalculationResult& r = run.results[0];

  // The exact direct light past the shelf, densely: its minimum, and the
  // grid's values within the tolerance.
  const DirectLight light = directLightOf(scene);
  const auto exact = [&](const Vec3d& p) { return L * light.factor(0, p, {0, 0, 1}).factor; };
  double truth = 1e300;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j)
      truth = std::min(truth, exact({1 + i / 100.0, 1 + j / 100.0, 0}));
  const double unshadowed = irradiance(scene.emitters(), {1.5, 1.5, 0}, {0, 0, 1});
  ASSERT_LT(truth, 0.8 * unshadowed);  // the shadow is there
  for (std::size_t i = 0; i < r.grid.points.size(); i += 5) {
    const double e = exact(r.grid.points[i]);
    EXPECT_NEAR(r.values[i], e, 0.05 * e) << i;
  }
  EXPECT_GT(r.minimum, truth);
  ASSERT_TRUE(r.certified);
  EXPECT_LE(r.certified->lower, truth);
  EXPECT_GE(r.certified->upper, truth);
  EXPECT_LT(r.certified->upper, r.minimum);
  // `where` is a point of the plane whose light is within the interval of
  // the minimum (the shadow's bottom is flat: it need not be the centre).
  EXPECT_LE(exact(r.certified->where), r.certified->upper);
  EXPECT_LE(exact(r.certified->where) - truth, r.certified->upper - r.certified->lower);
}

TEST(Calculation, InsideAClosedBoxItIsLitByReflectionsAndAbsorbsNothing) {
  // A 2 m cube, its ceiling emitting, its walls and floor reflecting 0.5,
  // a 1.5 m square plane at 1 m in the middle facing up.
  Scene scene;
  scene.surfaces.push_back(polygon("ceiling", down(0, 0, 2, 2, 2), 0, 10));
  scene.surfaces.push_back(polygon("floor", up(0, 0, 2, 2, 0), 0.5));
  scene.surfaces.push_back(polygon("south", {{0, 0, 0}, {0, 0, 2}, {2, 0, 2}, {2, 0, 0}}, 0.5));
  scene.surfaces.push_back(polygon("north", {{0, 2, 0}, {2, 2, 0}, {2, 2, 2}, {0, 2, 2}}, 0.5));
  scene.surfaces.push_back(polygon("west", {{0, 0, 0}, {0, 2, 0}, {0, 2, 2}, {0, 0, 2}}, 0.5));
  scene.surfaces.push_back(polygon("east", {{2, 0, 0}, {2, 0, 2}, {2, 2, 2}, {2, 2, 0}}, 0.5));
  addCalculation(scene, "plane", up(0.25, 0.25, 1.75, 1.75, 1.0), 0.25);
  SceneSolveOptions options;
  options.elementSize = 0.5;
  const Solved run = solve(scene, options);
  ASSERT_EQ(run.solution.solved.size(), 1u);
  const SolvedZone& zone = run.solution.solved[0];
  ASSERT_TRUE(zone.indirect && !zone.indirect->skipped);
  // Still a convex enclosure: the plane blocks nothing.
  EXPECT_FALSE(zone.visibility);
  EXPECT_EQ(zone.indirect->visibility, "enclosure");
  // The balance: a closed box lets nothing escape but the discretization's
  // deficit; had the plane taken its flux, about half of it would be
  // missing (escaped far below zero).
  const EnergyBalance& balance = zone.indirect->balance;
  EXPECT_LT(balance.relativeResidual(), 1e-9);
  EXPECT_GT(luminance(balance.escaped), -0.01 * luminance(balance.injected));
  // Reflected light arrives: E above the direct light alone.
  ASSERT_EQ(run.results.size(), 1u);
  const CalculationResult& r = run.results[0];
  const std::vector<Emitter> ceiling = scene.emitters();
  double direct = 0;
  for (const Vec3d& p : r.grid.points)
    direct += irradiance(ceiling, p, {0, 0, 1});
  direct /= static_cast<double>(r.grid.points.size());
  EXPECT_GT(r.average, 1.05 * direct);
  ASSERT_NE(run.solution.reflected[run.first], nullptr);
}

}  // namespace
}  // namespace isolux
