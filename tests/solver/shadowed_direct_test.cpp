// Direct light over a shadowed receiver against exact backprojection on a
// dense raster: the reconstruction's error stays within the tolerance
// (the violation rate is measured and bounded), umbra is exactly dark, and
// unshadowed receivers are the plain structured reconstruction.
#include "solver/shadowed_direct.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meshing/backprojection.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

using testing::rectangleUp;

struct Scene {
  std::vector<Vec3d> lamp = testing::rectangleDown(-0.5, 0.5, -0.5, 0.5, 2);
  std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  std::vector<std::vector<Vec3d>> blockers;

  DirectLight light() const {
    std::vector<Occluder> occluders = {{lamp, 0}, {floor, 1}};
    for (const std::vector<Vec3d>& b : blockers)
      occluders.push_back({b, static_cast<int>(occluders.size())});
    return DirectLight({PolygonEmitter::fromVertices(lamp, 10)}, {0}, OccluderSet(occluders));
  }
};

struct RasterError {
  double violationRate = 0, maxRelative = 0;
  int darkMismatches = 0;
};

RasterError rasterError(const ShadowedReceiver& r, const DirectLight& light, int n, double tol) {
  std::vector<Vec3d> points;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      points.push_back({-2 + 4 * (i + 0.5) / n, -2 + 4 * (j + 0.5) / n, 0});
  const std::vector<Vec3d> normal = {{0, 0, 1}};
  const std::vector<double> exact = light.irradiance(points, normal);
  double emax = 0;
  for (double e : exact)
    emax = std::max(emax, e);
  RasterError out;
  int violations = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double got = r.at(points[k]);
    const double rel = std::abs(got - exact[k]) / std::max(exact[k], 1e-3 * emax);
    out.maxRelative = std::max(out.maxRelative, rel);
    violations += rel > tol;
    out.darkMismatches += (exact[k] == 0) != (got == 0) && exact[k] == 0;
  }
  out.violationRate = static_cast<double>(violations) / static_cast<double>(points.size());
  return out;
}

TEST(ShadowedDirect, SquareOccluderWithinToleranceOnARaster) {
  Scene scene;
  scene.blockers.push_back(rectangleUp(-0.35, 0.3, -0.25, 0.35, 1));
  const DirectLight light = scene.light();
  ShadowedOptions options;
  options.tolerance = 0.05;
  const ShadowedReceiver r = solveShadowedReceiver(light, scene.floor, 1, options);
  ASSERT_TRUE(r.shadowed);
  ASSERT_TRUE(r.mesh->valid());
  const RasterError e = rasterError(r, light, 120, options.tolerance);
  std::printf(
      "triangles %zu, evaluations %llu (exact %llu), unresolved %zu, rounds %d, "
      "violation rate %.4f, max relative %.4f\n",
      r.field.triangles.size(), static_cast<unsigned long long>(r.field.evaluations),
      static_cast<unsigned long long>(r.exactEvaluations), r.field.unresolved, r.field.rounds,
      e.violationRate, e.maxRelative);
  EXPECT_EQ(r.field.unresolved, 0u);
  EXPECT_LT(e.violationRate, 0.01);
  EXPECT_EQ(e.darkMismatches, 0);
}

// A second lamp behind a wall that covers its whole shaft to the floor
// (another room's panel): separated, so its events are not traced, and its
// light is exactly 0 everywhere while the first lamp's shadow is as before,
// against exact backprojection on a raster.
TEST(ShadowedDirect, ALampBehindAWallIsSeparatedAndTracesNoEvents) {
  const std::vector<Vec3d> near = testing::rectangleDown(-0.5, 0.5, -0.5, 0.5, 2);
  const std::vector<Vec3d> far = testing::rectangleDown(5.5, 6.5, -0.5, 0.5, 2);
  const std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  // The wall x = 3 facing -x, y in [-5, 5], z in [-1, 5]; a plate under the
  // near lamp.
  const std::vector<Vec3d> wall = {{3, -5, -1}, {3, -5, 5}, {3, 5, 5}, {3, 5, -1}};
  const std::vector<Occluder> occluders = {
      {near, 0}, {far, 1}, {floor, 2}, {wall, 3}, {rectangleUp(-0.35, 0.3, -0.25, 0.35, 1), 4}};
  const DirectLight light(
      {PolygonEmitter::fromVertices(near, 10), PolygonEmitter::fromVertices(far, 10)}, {0, 1},
      OccluderSet(occluders));
  ShadowedOptions options;
  options.tolerance = 0.05;
  const ShadowedReceiver r = solveShadowedReceiver(light, floor, 2, options);
  ASSERT_TRUE(r.shadowed);
  EXPECT_FALSE(r.separated[0]);
  EXPECT_TRUE(r.separated[1]);
  for (const DiscontinuitySegment& s : r.segments)
    EXPECT_NE(s.emitter, 1);
  // The far lamp sends nothing: every point's exact value is the near
  // lamp's alone.
  EXPECT_EQ(light.factor(1, {1.9, 0, 0}, {0, 0, 1}).visibility, Visibility::kNone);
  const RasterError e = rasterError(r, light, 120, options.tolerance);
  EXPECT_EQ(r.field.unresolved, 0u);
  EXPECT_LT(e.violationRate, 0.01);
  EXPECT_EQ(e.darkMismatches, 0);
}

// Regression (a generated building's desk panel, doors K = 4: 0 where the
// exact light was 8 to 25 W/m^2): a corridor luminaire seen at a grazing
// angle through a door, under the door's top reveal. The occluders form one
// connected group; the VE events of the door's top corner were not traced
// (the wedge cuts the wall there: no tangency), so the emitter's coarse
// region holding the lit sliver was one with the umbra beside it, and was
// classified umbra at its own interior point.
TEST(ShadowedDirect, AGrazingSliverThroughADoorIsNotSetDark) {
  const std::vector<Vec3d> lamp = {
      {1.375, 0.85, 2.95}, {1.375, 1.15, 2.95}, {1.975, 1.15, 2.95}, {1.975, 0.85, 2.95}};
  const std::vector<Vec3d> panel = {
      {0.85, 3.75, 0}, {2.45, 3.75, 0}, {2.45, 3.75, 0.75}, {0.85, 3.75, 0.75}};
  // The wall y in [2, 2.15] with a door x in [1.75, 2.65], z in [0, 2.1]:
  // its faces left of and above the door on both sides, the left and top
  // reveals.
  const std::vector<Occluder> occluders = {
      {lamp, 0},
      {panel, 1},
      {{{1.75, 2, 0}, {1.75, 2, 2.1}, {1.75, 2, 3}, {0.15, 2, 3}, {0.15, 2, 0}}, 2},
      {{{2.65, 2, 2.1}, {9.3, 2, 2.1}, {9.3, 2, 3}, {1.75, 2, 3}, {1.75, 2, 2.1}}, 3},
      {{{0.15, 2.15, 0}, {0.15, 2.15, 3}, {1.75, 2.15, 3}, {1.75, 2.15, 2.1}, {1.75, 2.15, 0}}, 4},
      {{{1.75, 2.15, 2.1}, {1.75, 2.15, 3}, {3.15, 2.15, 3}, {3.15, 2.15, 2.1}, {2.65, 2.15, 2.1}},
       5},
      {{{1.75, 2, 0}, {1.75, 2.15, 0}, {1.75, 2.15, 2.1}, {1.75, 2, 2.1}}, 6},
      {{{1.75, 2.15, 2.1}, {2.65, 2.15, 2.1}, {2.65, 2, 2.1}, {1.75, 2, 2.1}}, 7},
  };
  const DirectLight light({PolygonEmitter::fromVertices(lamp, 6730)}, {0}, OccluderSet(occluders));
  ShadowedOptions options;
  options.tolerance = 0.025;
  const ShadowedReceiver r = solveShadowedReceiver(light, panel, 1, options);
  ASSERT_TRUE(r.shadowed);
  // Every raster point within the tolerance of exact backprojection (of
  // the largest value: the light is a sliver, small everywhere), and none
  // dark where more than 1% of the peak arrives.
  const Vec3d n{0, -1, 0};
  std::vector<Vec3d> points;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 24; ++j)
      points.push_back({0.85 + 1.6 * (i + 0.5) / 64, 3.75, 0.75 * (j + 0.5) / 24});
  const std::vector<Vec3d> normals = {n};
  const std::vector<double> exact = light.irradiance(points, normals);
  const double peak = *std::max_element(exact.begin(), exact.end());
  ASSERT_GT(peak, 10);
  int darkButLit = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double got = r.at(points[k]);
    EXPECT_LT(std::abs(got - exact[k]), 2 * options.tolerance * peak)
        << points[k].x << " " << points[k].z << ": " << got << " for " << exact[k];
    darkButLit += got == 0 && exact[k] > 0.01 * peak;
  }
  EXPECT_EQ(darkButLit, 0);
}

// Regression (make demo's desk render showed faint straight lines on the
// floor and the back wall): where a linear triangle met a quadratic one,
// one followed the chord along their common edge and the other the
// parabola through its midpoint value, a jump of up to the tolerance (4%
// here). Such triangles are now made quadratic on the common edges
// (meshing/shadow_field.cpp): across every penumbra boundary the field is
// continuous.
TEST(ShadowedDirect, LitAndPenumbraFacesMeetWithoutAJump) {
  Scene scene;
  scene.blockers.push_back(rectangleUp(-0.35, 0.3, -0.25, 0.35, 1));
  const DirectLight light = scene.light();
  const ShadowedReceiver r = solveShadowedReceiver(light, scene.floor, 1, {});
  ASSERT_TRUE(r.shadowed);
  const ReceiverPlane& plane = r.mesh->receiver();
  double largestJump = 0, largestStructuredError = 0;
  int crossings = 0;
  for (const DiscontinuitySegment& s : r.segments) {
    if (!s.extremal) continue;
    const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y, l = std::hypot(dx, dy);
    if (l < 1e-3) continue;
    const Vec2d normal{-dy / l, dx / l};
    for (double f : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      const Vec2d q{s.a.x + f * dx, s.a.y + f * dy};
      const double h = 1e-7;
      const Vec3d plus = plane.toWorld({q.x + h * normal.x, q.y + h * normal.y});
      const Vec3d minus = plane.toWorld({q.x - h * normal.x, q.y - h * normal.y});
      const Vec3d on = plane.toWorld(q);
      const double exact = light.irradiance(on, {0, 0, 1});
      if (exact <= 0) continue;
      ++crossings;
      largestJump = std::max(largestJump, std::abs(r.at(plus) - r.at(minus)) / exact);
      largestStructuredError =
          std::max(largestStructuredError, std::abs(r.unoccluded.at(on) - exact) / exact);
    }
  }
  ASSERT_GT(crossings, 20);
  // Lit faces hold the structured reconstruction, the penumbra exact
  // values: they differ near the boundary, so a node's value must be one.
  ASSERT_GT(largestStructuredError, 1e-4);
  EXPECT_LT(largestJump, 1e-5);
}

// The sides and top of a box standing on the floor (no bottom): the floor
// inside its footprint is closed off and dark.
void addBox(Scene& scene, double x0, double x1, double y0, double y1, double h) {
  scene.blockers.push_back(rectangleUp(x0, x1, y0, y1, h));
  scene.blockers.push_back({{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}});
  scene.blockers.push_back({{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}});
  scene.blockers.push_back({{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}});
  scene.blockers.push_back({{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}});
}

// Boxes standing on the receiver: the nodes and check points along their
// feet (D0 lines) must take each side's limit. Regression: points a sliver
// triangle's width from a wall (within backprojection's edge-on tolerance)
// saw light through it, so triangles inside the dark footprints never
// converged (10 boxes in the meshing benchmark's room: 238,804 unresolved
// triangles at the vertex limit; 420 now, each smaller than the minimum
// edge) and the footprints were not dark.
TEST(ShadowedDirect, BoxesStandingOnTheFloorStayDarkInside) {
  Scene scene;
  addBox(scene, 0.1, 0.5, -0.2, 0.2, 0.6);
  addBox(scene, -0.9, -0.4, 0.3, 0.8, 0.9);
  const DirectLight light = scene.light();
  ShadowedOptions options;
  options.tolerance = 0.1;
  const ShadowedReceiver r = solveShadowedReceiver(light, scene.floor, 1, options);
  ASSERT_TRUE(r.shadowed);
  // Unresolved triangles may only be slivers at the minimum edge length.
  double unresolvedArea = 0;
  for (const ShadowTriangle& t : r.field.triangles) {
    if (t.resolved) continue;
    const Vec2d& a = r.field.points[static_cast<std::size_t>(t.nodes[0])];
    const Vec2d& b = r.field.points[static_cast<std::size_t>(t.nodes[1])];
    const Vec2d& c = r.field.points[static_cast<std::size_t>(t.nodes[2])];
    unresolvedArea += 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  EXPECT_LT(unresolvedArea, 1e-6 * 16) << r.field.unresolved << " unresolved";
  // Inside the footprints (1 mm from the walls) exactly dark.
  int lit = 0, inside = 0;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      const double x = -2 + 4 * (i + 0.5) / 200, y = -2 + 4 * (j + 0.5) / 200;
      const bool first = x > 0.101 && x < 0.499 && y > -0.199 && y < 0.199;
      const bool second = x > -0.899 && x < -0.401 && y > 0.301 && y < 0.799;
      if (!first && !second) continue;
      ++inside;
      lit += r.at({x, y, 0}) != 0;
    }
  EXPECT_GT(inside, 500);
  EXPECT_EQ(lit, 0);
  const RasterError e = rasterError(r, light, 100, options.tolerance);
  EXPECT_LT(e.violationRate, 0.01);
}

// Two tall boxes 10 cm apart under the lamp and a low one aside.
// The floor's shadowed solve at `tolerance`.
ShadowedReceiver solveFloor(const Scene& scene, const DirectLight& light, double tolerance) {
  ShadowedOptions options;
  options.tolerance = tolerance;
  return solveShadowedReceiver(light, scene.floor, 1, options);
}
constexpr double kTolerance = 0.1;

Scene threeBoxes() {
  Scene scene;
  addBox(scene, -0.5, -0.05, -0.3, 0.3, 1.2);
  addBox(scene, 0.05, 0.5, -0.3, 0.3, 1.2);
  addBox(scene, -1.2, -0.9, 0.8, 1.3, 0.5);
  return scene;
}

// Umbra faces hidden by one box alone take no values (three boxes: no single
// group in the shaft). Every such face is dark all over by exact
// backprojection with every occluder, at its triangles' centroids and near
// their corners.
TEST(ShadowedDirect, FacesHiddenByOneBoxAloneAreDarkEverywhere) {
  const Scene scene = threeBoxes();
  const DirectLight light = scene.light();
  const ShadowedReceiver r = solveFloor(scene, light, kTolerance);
  ASSERT_TRUE(r.shadowed);
  ASSERT_FALSE(r.singleGroup[0]);
  const DiscontinuityMesh::Triangulation& t = r.mesh->triangulation();
  const PolygonEmitter& lamp = std::get<PolygonEmitter>(light.emitters()[0]);
  const std::vector<int> all =
      light.occluders().candidates(Shaft(lamp.vertices, scene.floor), std::vector<int>{0, 1});
  int hiddenFaces = 0, checked = 0, lit = 0;
  for (std::size_t f = 0; f < r.mesh->faces().size(); ++f)
    hiddenFaces += r.hidden[f] != 0;
  for (std::size_t k = 0; k < t.triangles.size(); ++k) {
    if (!r.hidden[static_cast<std::size_t>(t.face[k])]) continue;
    const auto& tri = t.triangles[k];
    const Vec2d& a = t.points[static_cast<std::size_t>(tri[0])];
    const Vec2d& b = t.points[static_cast<std::size_t>(tri[1])];
    const Vec2d& c = t.points[static_cast<std::size_t>(tri[2])];
    for (const std::array<double, 3>& l : {std::array<double, 3>{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                           {0.9, 0.05, 0.05},
                                           {0.05, 0.9, 0.05},
                                           {0.05, 0.05, 0.9}}) {
      const Vec2d q{l[0] * a.x + l[1] * b.x + l[2] * c.x, l[0] * a.y + l[1] * b.y + l[2] * c.y};
      const Vec3d p = r.mesh->receiver().toWorld(q);
      ++checked;
      lit += occludedFactor(lamp, p, {0, 0, 1}, light.occluders(), all).visibility !=
             Visibility::kNone;
    }
  }
  EXPECT_GT(hiddenFaces, 3);  // at least the three footprints
  EXPECT_GT(checked, 40);
  EXPECT_EQ(lit, 0);
}

// Two plates at different heights whose edges overlap as seen from the
// floor under the lamp's centre: there the two together hide the lamp, and
// neither alone does; a little further on (x > 0.1) light comes through
// the gap between them, across an EEE event that is not traced. The umbra
// faces there must not count as hidden: every point of a hidden face is
// dark by exact backprojection, and the field gives the light through the
// gap.
TEST(ShadowedDirect, UmbraOfTwoGroupsTogetherIsNotHidden) {
  Scene scene;
  scene.blockers.push_back(rectangleUp(-1.5, 0.02, -1.5, 1.5, 1.0));
  scene.blockers.push_back(rectangleUp(-0.02, 1.5, -1.5, 1.5, 1.5));
  const DirectLight light = scene.light();
  const ShadowedReceiver r = solveFloor(scene, light, kTolerance);
  ASSERT_TRUE(r.shadowed);
  ASSERT_FALSE(r.singleGroup[0]);
  const PolygonEmitter& lamp = std::get<PolygonEmitter>(light.emitters()[0]);
  const std::vector<int> all =
      light.occluders().candidates(Shaft(lamp.vertices, scene.floor), std::vector<int>{0, 1});
  int litInHidden = 0, lit = 0, dark = 0;
  for (int i = 0; i <= 200; ++i) {
    const Vec3d p{-0.2 + 0.6 * i / 200.0, 0.013, 0};
    const Vec3d l = r.mesh->receiver().frame.toLocal(p);
    const int face = r.mesh->locate({l.x, l.y});
    ASSERT_GE(face, 0);
    const bool sees =
        occludedFactor(lamp, p, {0, 0, 1}, light.occluders(), all).visibility != Visibility::kNone;
    (sees ? lit : dark) += 1;
    litInHidden += sees && r.hidden[static_cast<std::size_t>(face)];
  }
  EXPECT_GT(lit, 20);  // through the gap
  EXPECT_GT(dark, 20);
  EXPECT_EQ(litInHidden, 0);
}

// Regression: in the three-box room a quadratic penumbra triangle 1.4 m across,
// beside the second box's corner, passed its three middle checks (4% of
// the tolerance's worth) and was 20.5% off 4 cm from its vertex at
// (0.66, -0.3); the raster's violation rate was 1.13%. Large triangles are
// now also checked near their corners.
TEST(ShadowedDirect, LargeTrianglesAreCheckedNearTheirCorners) {
  const Scene scene = threeBoxes();
  const DirectLight light = scene.light();
  const ShadowedReceiver r = solveFloor(scene, light, kTolerance);
  for (const Vec3d& p : {Vec3d{0.66, -0.3, 0}, Vec3d{-0.66, -0.3, 0}, Vec3d{0.66, -0.34, 0}}) {
    const std::vector<Vec3d> points = {p}, normals = {{0, 0, 1}};
    const double exact = light.irradiance(points, normals)[0];
    EXPECT_LT(std::abs(r.at(p) - exact), kTolerance * exact) << p.x << " " << p.y;
  }
  const RasterError e = rasterError(r, light, 100, kTolerance);
  EXPECT_LT(e.violationRate, 0.01);
}

TEST(ShadowedDirect, UnshadowedReceiverIsTheStructuredReconstruction) {
  Scene scene;
  scene.blockers.push_back(rectangleUp(3, 4, 3, 4, 1));  // outside every shaft
  const ShadowedReceiver r = solveShadowedReceiver(scene.light(), scene.floor, 1, {});
  EXPECT_FALSE(r.shadowed);
  const Vec3d p{0.3, -0.2, 0};
  EXPECT_EQ(r.at(p), r.unoccluded.at(p));
}

}  // namespace
}  // namespace isolux
