// Far elements taken as clusters in the final gather (GatherClusters,
// solver/indirect_gather.h): the clustered sum against the element-by-element
// one, unoccluded (the kernel's second-order expansion: error fourth order
// in the opening) and past occluders (the representative's visibility); a
// disc of elements under a point against the disc's closed form; the
// result independent of the thread count.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/polygon.h"
#include "solver/indirect_gather.h"
#include "solver/ray_visibility.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::closedBox;
using test::quad;

struct Points {
  std::vector<Vec3d> at;
  std::vector<int> on;
};

// Random points on the first six surfaces (quads), a little inside.
Points boxPoints(std::span<const RadiositySurface> box, int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.02, 0.98);
  Points p;
  for (int k = 0; k < count; ++k) {
    const int s = k % 6;
    const auto& q = box[static_cast<std::size_t>(s)].outer;
    p.at.push_back(q[0] + unit(random) * (q[1] - q[0]) + unit(random) * (q[3] - q[0]));
    p.on.push_back(s);
  }
  return p;
}

// Smoothly varying radiosities, as a converged solve's are.
std::vector<Rgb> smoothRadiosity(const ElementMesh& mesh) {
  std::vector<Rgb> out;
  for (const RadiosityElement& e : mesh.elements)
    out.push_back({1 + 0.3 * std::sin(2 * e.centroid.x), 2 + 0.5 * e.centroid.y,
                   0.5 + 0.2 * std::cos(e.centroid.z)});
  return out;
}

double worstRelative(std::span<const Rgb> got, std::span<const Rgb> want) {
  double worst = 0;
  for (std::size_t i = 0; i < got.size(); ++i)
    worst = std::max(worst, std::abs(luminance(got[i]) / luminance(want[i]) - 1));
  return worst;
}

TEST(GatherClusters, UnoccludedFollowTheElementsToTheOpeningsFourthPower) {
  const auto box = closedBox(6, 8, 3, grey(0.5), {});
  const ElementMesh mesh = buildElementMesh(box, 0.25);
  const std::vector<Rgb> reflected = smoothRadiosity(mesh);
  const UnoccludedVisibility visibility;
  const Points p = boxPoints(box, 300, 7);
  const std::vector<Rgb> exact = IndirectGather(mesh, reflected, visibility).at(p.at, p.on);
  double previous = 0;
  for (double opening : {0.4, 0.2}) {
    const IndirectGather clustered(mesh, reflected, visibility, {}, {opening});
    const std::vector<Rgb> got = clustered.at(p.at, p.on);
    EXPECT_GT(clustered.clustersTaken(), 0u);
    EXPECT_LT(clustered.factors(), mesh.elements.size() * p.at.size() / 2);
    const double worst = worstRelative(got, exact);
    // Of the total, at most the clusters' (r/d)^4.
    EXPECT_LT(worst, 2 * std::pow(opening, 4)) << opening;
    if (previous > 0) {
      EXPECT_LT(worst, previous / 4) << "halving the opening";
    }
    previous = worst;
  }
}

TEST(GatherClusters, ADiscOfElementsUnderAPointMatchesTheDiscsClosedForm) {
  // A 1 m disc (a 64-gon) of radiosity 1 facing up, a point 6 m above
  // facing down: F = R^2 / (h^2 + R^2), taken in a few clusters.
  std::vector<Vec3d> disc;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * std::numbers::pi * k / 64;
    disc.push_back({std::cos(a), std::sin(a), 0});
  }
  const std::vector<RadiositySurface> scene = {
      {disc, {}, grey(0.5), {}},
      {quad({-1, -1, 6}, {0, 2, 0}, {2, 0, 0}), {}, grey(0.5), {}},
  };
  const ElementMesh mesh = buildElementMesh(scene, 0.2);
  std::vector<Rgb> reflected(mesh.elements.size());
  for (std::size_t j = 0; j < reflected.size(); ++j)
    reflected[j] = mesh.elements[j].surface == 0 ? grey(1) : Rgb{};
  const UnoccludedVisibility visibility;
  const IndirectGather clustered(mesh, reflected, visibility, {}, {0.2});
  const Vec3d at[] = {{0, 0, 6}};
  const int on[] = {1};
  const double got = luminance(clustered.at(at, on)[0]);
  EXPECT_LE(clustered.factors(), 4u);
  double area = 0;
  for (const RadiosityElement& e : mesh.elements)
    if (e.surface == 0) area += e.area;
  const double r2 = area / std::numbers::pi;  // the 64-gon's equal-area disc
  EXPECT_NEAR(got, r2 / (36 + r2), 2e-3 * r2 / 36);
}

TEST(GatherClusters, PastOccludersStayCloseToTheElementByElementGather) {
  // A box room with a table: the clusters' visibility is their
  // representative's, which a shadow edge across a node's cone misses.
  auto room = closedBox(5, 4, 3, grey(0.5), {});
  room.push_back({quad({1.5, 1.5, 0.8}, {2, 0, 0}, {0, 1, 0}), {}, grey(0.4), {}});
  room.push_back({quad({1.5, 1.5, 0.8}, {0, 1, 0}, {2, 0, 0}), {}, grey(0.4), {}});
  const ElementMesh mesh = buildElementMesh(room, 0.25);
  const std::vector<Rgb> reflected = smoothRadiosity(mesh);
  const RayVisibility visibility(room, 2);
  const Points p = boxPoints(room, 240, 11);
  const std::vector<Rgb> exact = IndirectGather(mesh, reflected, visibility).at(p.at, p.on);
  const IndirectGather clustered(mesh, reflected, visibility, {}, {0.2});
  const std::vector<Rgb> got = clustered.at(p.at, p.on);
  double squares = 0;
  for (std::size_t i = 0; i < got.size(); ++i)
    squares += std::pow(luminance(got[i]) / luminance(exact[i]) - 1, 2);
  EXPECT_LT(std::sqrt(squares / static_cast<double>(got.size())), 0.01);
  EXPECT_LT(worstRelative(got, exact), 0.05);
}

TEST(GatherClusters, APointSkipsASurfaceAWallHidesWholeAndSeesThroughADoor) {
  // Three rooms in a row, a door between the first two, a thick wall
  // before the third; light on the first room's elements only. The third
  // room's points skip every surface of the first without a factor (every
  // shot of its elements hides them, solver/shot_occluders.h: a wall
  // between, or the point in the shooter's plane) and get exactly 0; the second room's floor gets
  // light through the door.
  std::vector<RadiositySurface> scene;
  test::addRoom(scene, 0, 4, 0, 5, 3, false, true);
  test::addRoom(scene, 4, 8, 0, 5, 3, true, false);
  test::addRoom(scene, 8.15, 12.15, 0, 5, 3, false, false);
  const ElementMesh mesh = buildElementMesh(scene, 0.5);
  std::vector<Rgb> reflected(mesh.elements.size());
  for (std::size_t j = 0; j < reflected.size(); ++j)
    if (mesh.elements[j].surface < 8) reflected[j] = grey(1);
  const RayVisibility visibility(scene, 2);
  const IndirectGather gather(mesh, reflected, visibility, {}, {0.2});
  std::vector<Vec3d> third;
  std::vector<int> on;
  for (int s = 16; s < 24; ++s) {
    third.push_back(polygonCentroid(scene[static_cast<std::size_t>(s)].outer));
    on.push_back(s);
  }
  for (const Rgb& e : gather.at(third, on))
    EXPECT_EQ(luminance(e), 0);
  EXPECT_EQ(gather.factors(), 0u);
  const Vec3d floor[] = {{5, 2.5, 0}};
  const int floorOn[] = {8};
  EXPECT_GT(luminance(gather.at(floor, floorOn)[0]), 0);
  EXPECT_GT(gather.factors(), 0u);
}

TEST(GatherClusters, DoNotDependOnTheThreadCount) {
  const auto box = closedBox(6, 8, 3, grey(0.5), {});
  const ElementMesh mesh = buildElementMesh(box, 0.3);
  const std::vector<Rgb> reflected = smoothRadiosity(mesh);
  const RayVisibility visibility(box, 2);
  const Points p = boxPoints(box, 100, 5);
  std::vector<Rgb> one;
  {
    const tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
    one = IndirectGather(mesh, reflected, visibility, {}, {0.3}).at(p.at, p.on);
  }
  const std::vector<Rgb> many =
      IndirectGather(mesh, reflected, visibility, {}, {0.3}).at(p.at, p.on);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].r, many[i].r);
    EXPECT_EQ(one[i].g, many[i].g);
  }
}

}  // namespace
}  // namespace isolux
