// Shadows of luminaires (solver/luminaire_light.h) against oracles: a
// Lambertian table past occluders is the uniform emitter's exact
// backprojection; tabulated openings half covered by a plate agree with the
// path tracer's direct light (solver/path_tracer.h) within 4 standard
// errors plus the kernel's bound, in front of the opening and behind it;
// nothing in the shaft gives the unoccluded kernel bit for bit; a point
// opening's hard shadow is the path tracer's, point by point.
#include "solver/luminaire_light.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "sampling/irradiance.h"
#include "solver/direct_light.h"
#include "solver/path_tracer.h"
#include "tests/support/photometry_tables.h"

namespace isolux {
namespace {

using testing::angleRange;
using testing::asymmetricTable;
using testing::distributionOf;
using testing::downlightTable;
using testing::floodlightTable;
using testing::kDeg;
using testing::tabulate;

// The plates of these tests: horizontal at height z, x in [x0, x1], y in
// [y0, y1], facing up.
std::vector<Vec3d> plate(double x0, double x1, double y0, double y1, double z) {
  return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
}

OccluderSet occludersOf(const std::vector<std::vector<Vec3d>>& polygons) {
  std::vector<Occluder> occluders;
  for (std::size_t i = 0; i < polygons.size(); ++i)
    occluders.push_back({polygons[i], static_cast<int>(i)});
  return OccluderSet(std::move(occluders));
}

Vec3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return normalize(Vec3d{g(rng), g(rng), g(rng)});
}

// A Lambertian table, I0 cos gamma, has the uniform radiance I0 / A: past
// the same occluders the luminaire is the uniform rectangle of
// backprojection (solver/direct_light.h), to the table's interpolation.
TEST(LuminaireLight, LambertianTableIsTheUniformEmittersBackprojection) {
  const double i0 = 1200;
  const auto lambert =
      distributionOf(tabulate(PhotometricType::kC, {0}, angleRange(0, 90, 0.0025),
                              [=](double, double g) { return i0 * std::cos(g * kDeg); }));
  const LuminaireEmitter luminaire{lambert,
                                   luminaireFrame({0.1, 0.2, 2.5}, {0, 0, -1}, 20),
                                   {LuminousOpening::Shape::kRectangle, 0.6, 0.3},
                                   1};
  const std::vector<std::vector<Vec3d>> blockers = {plate(-1, 0.1, -1, 1, 2.2),
                                                    plate(0.3, 0.5, 0.1, 0.4, 2.0)};
  const OccluderSet occluders = occludersOf(blockers);
  // The opening as a uniform emitter facing down.
  std::vector<Vec3d> corners;
  for (const auto& [u, v] : {std::pair{-0.3, -0.15}, {-0.3, 0.15}, {0.3, 0.15}, {0.3, -0.15}})
    corners.push_back(luminaire.frame.toWorld({u, v, 0}));
  const DirectLight uniform({PolygonEmitter::fromVertices(corners, i0 / 0.18)}, {-1},
                            occludersOf(blockers));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  int partial = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3d x{-0.6 + 1.4 * unit(rng), -0.5 + 1.2 * unit(rng), 1.2 + 0.7 * unit(rng)};
    Vec3d n = randomUnit(rng);
    if (n.z < 0) n.z = -n.z;
    const OccludedLuminaireIrradiance e =
        occludedLuminaireIrradiance(luminaire, x, n, occluders, {1e-6, 100000, 0, false});
    const double expected = uniform.irradiance(x, n);
    SCOPED_TRACE(::testing::Message() << trial << " at " << x);
    ASSERT_TRUE(e.light.converged);
    EXPECT_NEAR(e.light.value, expected, 1e-8 * i0);
    EXPECT_LE(e.light.lower, expected + 1e-8 * i0);
    EXPECT_GE(e.light.upper, expected - 1e-8 * i0);
    partial += e.visibility == Visibility::kPartial;
  }
  EXPECT_GT(partial, 10);
}

// A plate half covering the opening, in front of it (and behind it, for the
// table's upward light): the bounded value against the path tracer's direct
// light past the same plate.
TEST(LuminaireLight, HalfCoveredOpeningAgreesWithThePathTracer) {
  struct Case {
    const char* name;
    CandelaTable table;
    LuminousOpening opening;
    bool above;  // points and plate above the luminaire (its back face)
  };
  const Case cases[] = {
      {"type C rectangle",
       asymmetricTable(),
       {LuminousOpening::Shape::kRectangle, 0.6, 0.3},
       false},
      {"type C rectangle, back",
       asymmetricTable(),
       {LuminousOpening::Shape::kRectangle, 0.6, 0.3},
       true},
      {"type C disc", asymmetricTable(), {LuminousOpening::Shape::kDisc, 0.4, 0}, false},
      {"type C disc, back", asymmetricTable(), {LuminousOpening::Shape::kDisc, 0.4, 0}, true},
      {"type B rectangle",
       floodlightTable(),
       {LuminousOpening::Shape::kRectangle, 0.5, 0.4},
       false},
      {"type B disc", floodlightTable(), {LuminousOpening::Shape::kDisc, 0.3, 0}, false},
  };
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const LuminaireEmitter luminaire{distributionOf(c.table),
                                     luminaireFrame({0, 0, 2.5}, {0, 0, -1}, 15), c.opening, 0.9};
    const double side = c.above ? 1 : -1;
    // The plate's edge x = 0 crosses the opening's middle.
    const std::vector<Vec3d> blocker = plate(-2, 0, -2, 2, 2.5 + side * 0.2);
    const OccluderSet occluders = occludersOf({blocker});
    const std::vector<PathSurface> surfaces = {{blocker, grey(0)}};
    const PathTracer tracer({}, surfaces, {luminaire});
    std::vector<Vec3d> points, normals;
    for (int k = 0; k < 12; ++k) {
      points.push_back(
          {-0.3 + 0.6 * unit(rng), -0.3 + 0.6 * unit(rng), 2.5 + side * (0.5 + 0.8 * unit(rng))});
      Vec3d n = randomUnit(rng);
      if (side * n.z > 0) n.z = -n.z;
      normals.push_back(n);
    }
    PathTracerSettings settings{40000, 9};
    settings.maxBounces = 0;
    const std::vector<PathEstimate> traced = tracer.irradiance(points, normals, settings);
    int partial = 0;
    double worst = 0;  // the largest |traced - bounded value| / SE
    for (std::size_t i = 0; i < points.size(); ++i) {
      SCOPED_TRACE(::testing::Message() << i << " at " << points[i]);
      const OccludedLuminaireIrradiance e = occludedLuminaireIrradiance(
          luminaire, points[i], normals[i], occluders, {0.02, 2000000, 1e-9, true});
      ASSERT_TRUE(e.light.converged);
      partial += e.visibility == Visibility::kPartial;
      const PathPart& direct = traced[i].direct;
      if (direct.luminanceError > 0)
        worst = std::max(worst, std::abs(direct.luminance - e.light.value) / direct.luminanceError);
      EXPECT_LE(std::abs(direct.luminance - e.light.value),
                4 * direct.luminanceError + (e.light.upper - e.light.lower))
          << direct.luminance << " +- " << direct.luminanceError << ", bounded " << e.light.value
          << " in [" << e.light.lower << ", " << e.light.upper << "]";
    }
    EXPECT_GE(partial, 6);
    std::cout << "[ info ] " << c.name << ": " << partial << " of " << points.size()
              << " partly hidden, largest |traced - value| " << worst << " SE\n";
  }
}

// Nothing in the shaft (a plate beside the opening, out of the way): the
// unoccluded kernel, bit for bit; a plate covering the whole opening: 0.
TEST(LuminaireLight, UnblockedIsTheKernelAndCoveredIsDark) {
  const LuminaireEmitter luminaire{distributionOf(asymmetricTable()),
                                   luminaireFrame({0, 0, 2.5}, {0.1, 0, -1}, 0),
                                   {LuminousOpening::Shape::kRectangle, 0.6, 0.3},
                                   1};
  const OccluderSet aside = occludersOf({plate(3, 4, 3, 4, 2)});
  const OccluderSet covering = occludersOf({plate(-3, 3, -3, 3, 2.3)});
  std::mt19937_64 rng(4);
  for (int k = 0; k < 20; ++k) {
    const Vec3d x = Vec3d{0, 0, 1.5} + 0.5 * randomUnit(rng);
    const Vec3d n = normalize(Vec3d{0, 0, 1} + 0.5 * randomUnit(rng));
    const LuminaireSettings settings{1e-2, 100000, 0, true};
    const LuminaireIrradiance open = luminaireIrradiance(luminaire, x, n, settings);
    const OccludedLuminaireIrradiance a =
        occludedLuminaireIrradiance(luminaire, x, n, aside, settings);
    EXPECT_EQ(a.visibility, Visibility::kFull);
    EXPECT_EQ(a.light.value, open.value);
    EXPECT_EQ(a.light.lower, open.lower);
    EXPECT_EQ(a.light.upper, open.upper);
    const OccludedLuminaireIrradiance dark =
        occludedLuminaireIrradiance(luminaire, x, n, covering, settings);
    EXPECT_EQ(dark.visibility, Visibility::kNone);
    EXPECT_EQ(dark.light.value, 0);
    EXPECT_EQ(dark.light.upper, 0);
  }
}

// An opening recessed in a ceiling (in the ceiling's own plane, the
// ceiling one polygon over it): the ceiling blocks none of its light, in
// the kernel (backprojection ignores occluders in the opening's plane) and
// in the path tracer (the shadow ray is cut before the opening's plane).
TEST(LuminaireLight, ARecessedOpeningIsNotShadowedByItsCeiling) {
  const LuminaireEmitter luminaire{distributionOf(asymmetricTable()),
                                   luminaireFrame({0, 0, 2.5}, {0, 0, -1}, 10),
                                   {LuminousOpening::Shape::kRectangle, 0.6, 0.3},
                                   1};
  // Facing down, into the room.
  const std::vector<Vec3d> ceiling = {{-3, -3, 2.5}, {-3, 3, 2.5}, {3, 3, 2.5}, {3, -3, 2.5}};
  const OccluderSet occluders = occludersOf({ceiling});
  const PathTracer tracer({}, std::vector<PathSurface>{{ceiling, grey(0)}}, {luminaire});
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3d> points, normals;
  for (int k = 0; k < 8; ++k) {
    points.push_back({-1 + 2 * unit(rng), -1 + 2 * unit(rng), 1 + unit(rng)});
    normals.push_back(normalize(Vec3d{0, 0, 1} + 0.4 * randomUnit(rng)));
  }
  PathTracerSettings settings{20000, 2};
  settings.maxBounces = 0;
  const std::vector<PathEstimate> traced = tracer.irradiance(points, normals, settings);
  const LuminaireSettings bound{0.02, 2000000, 1e-9, true};
  for (std::size_t i = 0; i < points.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << points[i]);
    const OccludedLuminaireIrradiance e =
        occludedLuminaireIrradiance(luminaire, points[i], normals[i], occluders, bound);
    const LuminaireIrradiance open = luminaireIrradiance(luminaire, points[i], normals[i], bound);
    EXPECT_EQ(e.visibility, Visibility::kFull);
    EXPECT_EQ(e.light.value, open.value);
    const PathPart& direct = traced[i].direct;
    EXPECT_GT(direct.luminance, 0);
    EXPECT_LE(std::abs(direct.luminance - open.value),
              4 * direct.luminanceError + (open.upper - open.lower));
  }
}

// A point in the opening's own plane sees it edge-on: lit only through a
// normal with a part in that plane, and then refused when an occluder may
// block that light (not silently unshadowed); facing straight down it gets
// nothing, occluders or not.
TEST(LuminaireLight, EdgeOnPointsWithOccludersAreRefused) {
  const LuminaireEmitter luminaire{distributionOf(asymmetricTable()),
                                   luminaireFrame({0, 0, 2.5}, {0, 0, -1}, 0),
                                   {LuminousOpening::Shape::kRectangle, 0.6, 0.3},
                                   1};
  const OccluderSet occluders =
      occludersOf({{{0.6, -1, 2}, {0.6, 1, 2}, {0.6, 1, 3}, {0.6, -1, 3}}});
  const Vec3d x{1, 0, 2.5};
  EXPECT_THROW(occludedLuminaireIrradiance(luminaire, x, {-1, 0, 0}, occluders, {}, 3),
               UnsupportedOcclusion);
  try {
    occludedLuminaireIrradiance(luminaire, x, {-1, 0, 0}, occluders, {}, 3);
  } catch (const UnsupportedOcclusion& e) {
    EXPECT_EQ(e.emitter, 3);
  }
  const OccludedLuminaireIrradiance down =
      occludedLuminaireIrradiance(luminaire, x, {0, 0, -1}, occluders, {});
  EXPECT_EQ(down.light.value, 0);
  EXPECT_EQ(down.light.upper, 0);
  // Without occluders the edge-on light is the kernel's (finite, > 0).
  const OccludedLuminaireIrradiance open =
      occludedLuminaireIrradiance(luminaire, x, {-1, 0, 0}, OccluderSet(), {});
  EXPECT_GT(open.light.value, 0);
  EXPECT_EQ(open.light.value, luminaireIrradiance(luminaire, x, {-1, 0, 0}).value);
}

// A point opening: a hard shadow, one visibility test per point, the same
// as the path tracer's shadow ray away from the shadow's edge.
TEST(LuminaireLight, PointOpeningCastsTheHardShadow) {
  const LuminaireEmitter luminaire{distributionOf(asymmetricTable()),
                                   luminaireFrame({0, 0, 2.5}, {0, 0, -1}, 0),
                                   {LuminousOpening::Shape::kPoint, 0, 0},
                                   1};
  const std::vector<Vec3d> blocker = plate(-1, 0, -1, 1, 2);
  const OccluderSet occluders = occludersOf({blocker});
  const PathTracer tracer({}, std::vector<PathSurface>{{blocker, grey(0)}}, {luminaire});
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Vec3d> points;
  for (int k = 0; k < 200; ++k)
    points.push_back({-2 + 4 * unit(rng), -2 + 4 * unit(rng), 0});
  const std::vector<Vec3d> up = {{0, 0, 1}};
  PathTracerSettings settings{2, 1};
  settings.maxBounces = 0;
  const std::vector<PathEstimate> traced = tracer.irradiance(points, up, settings);
  int dark = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3d& x = points[i];
    // The shadow of the plate's edge x = 0 falls on x = 0 (below the point
    // light); y in [-1, 1] at z = 2 falls on |y| <= 5.
    if (std::abs(x.x) < 1e-6) continue;
    const OccludedLuminaireIrradiance e =
        occludedLuminaireIrradiance(luminaire, x, up[0], occluders, {});
    const bool shadowed = x.x < 0 && x.x > -5 && std::abs(x.y) < 5;
    SCOPED_TRACE(::testing::Message() << x);
    EXPECT_EQ(e.visibility == Visibility::kNone, shadowed);
    EXPECT_EQ(e.light.value, shadowed ? 0.0 : pointModelIrradiance(luminaire, x, up[0]));
    EXPECT_NEAR(traced[i].direct.luminance, e.light.value, 1e-12 * e.light.value);
    dark += shadowed;
  }
  EXPECT_GT(dark, 50);
}

}  // namespace
}  // namespace isolux
