// The element baseline's direct light (solver/element_direct.h): vertex
// values are the exact kernel where nothing blocks, and the Gouraud field
// converges to it as the elements shrink (second order); past occluders,
// exact visibility equals backprojection against every other surface, and
// shadow rays agree with it where the lamp is wholly seen or hidden; the
// counts are one evaluation per vertex per emitter that can light the
// surface; and with interreflection on the same elements a closed
// enclosure reaches its closed-form mean irradiance Phi / (A (1 - rho)).
#include "solver/element_direct.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "meshing/backprojection.h"
#include "sampling/irradiance.h"
#include "solver/radiosity.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::closedBox;
using test::furnishedCorner;
using test::openCorner;

// The scene's emitters and occluders as `isolux solve` makes them: every
// surface an occluder with its index as id; each surface owns only itself.
struct Light {
  DirectLight light;
  std::vector<Rgb> radiances;
  std::vector<std::vector<int>> ownIds;
};

Light lightOf(std::span<const RadiositySurface> surfaces) {
  std::vector<Emitter> emitters;
  std::vector<int> emitterIds;
  std::vector<Occluder> occluders;
  Light out{DirectLight({}, {}, OccluderSet()), {}, {}};
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    occluders.push_back({surfaces[s].outer, static_cast<int>(s)});
    out.ownIds.push_back({static_cast<int>(s)});
    if (!surfaces[s].isEmitter()) continue;
    emitters.push_back(
        PolygonEmitter::fromVertices(surfaces[s].outer, luminance(surfaces[s].radiance)));
    emitterIds.push_back(static_cast<int>(s));
    out.radiances.push_back(surfaces[s].radiance);
  }
  out.light =
      DirectLight(std::move(emitters), std::move(emitterIds), OccluderSet(std::move(occluders)));
  return out;
}

// The lamp and the floor of the open corner: nothing blocks.
std::vector<RadiositySurface> lampOverFloor() {
  auto corner = openCorner(grey(0.5), grey(0.5), 3);
  return {corner[0], corner[3]};
}

TEST(ElementDirect, UnoccludedVerticesGetTheExactKernel) {
  const auto scene = lampOverFloor();
  const Light l = lightOf(scene);
  const ElementMesh mesh = buildElementMesh(scene, 0.3);
  ElementDirectOptions options;
  options.visibility = ElementDirectOptions::Visibility::kNone;
  const ElementDirectResult r = elementDirect(scene, mesh, l.light, l.radiances, l.ownIds, options);
  const auto& lamp = std::get<PolygonEmitter>(l.light.emitters()[0]);
  const std::vector<Vec3d> at = vertexEvaluationPoints(mesh);
  std::size_t floorVertices = 0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3d& x = at[v];
    if (x.z != 0) continue;  // the floor's
    ++floorVertices;
    const double exact = 3 * polygonFactor(lamp.vertices, lamp.normal, x, {0, 0, 1});
    EXPECT_NEAR(r.vertexIrradiance[v].g, exact, 1e-12 * exact) << v;
    // Boundary vertices are evaluated 1e-6 of an element inside, the others
    // where they are.
    const bool boundary = mesh.vertices[v].x == 0 || mesh.vertices[v].y == 0 ||
                          mesh.vertices[v].x == 2 || mesh.vertices[v].y == 2;
    const double moved = length(x - mesh.vertices[v]);
    if (boundary) {
      EXPECT_GT(moved, 0) << v;
      EXPECT_LT(moved, 1e-6 * 0.3) << v;
    } else {
      EXPECT_EQ(moved, 0) << v;
    }
  }
  // One evaluation per floor vertex; the lamp cannot light itself.
  EXPECT_EQ(r.evaluations[0], floorVertices);
  EXPECT_EQ(r.evaluations[1], 0u);
  EXPECT_EQ(r.culledEmitters[0], 0u);
  EXPECT_EQ(r.culledEmitters[1], 1u);
  EXPECT_EQ(r.shadowRays, 0u);
}

// The largest relative error of the Gouraud field at the floor elements'
// centroids (the mean of the three vertex values) against the exact kernel.
double centroidError(double size) {
  const auto scene = lampOverFloor();
  const Light l = lightOf(scene);
  const ElementMesh mesh = buildElementMesh(scene, size);
  ElementDirectOptions options;
  options.visibility = ElementDirectOptions::Visibility::kNone;
  const ElementDirectResult r = elementDirect(scene, mesh, l.light, l.radiances, l.ownIds, options);
  const std::vector<Rgb> gouraud = elementCentroidValues(mesh, r.vertexIrradiance);
  const auto& lamp = std::get<PolygonEmitter>(l.light.emitters()[0]);
  double worst = 0;
  for (std::size_t i = mesh.firstElement[0]; i < mesh.firstElement[1]; ++i) {
    const Vec3d& c = mesh.elements[i].centroid;
    const double exact = 3 * polygonFactor(lamp.vertices, lamp.normal, c, {0, 0, 1});
    worst = std::max(worst, std::abs(gouraud[i].g - exact) / exact);
  }
  return worst;
}

TEST(ElementDirect, GouraudFieldConvergesToTheKernelAtSecondOrder) {
  const double coarse = centroidError(0.5), middle = centroidError(0.25),
               fine = centroidError(0.125);
  EXPECT_GT(coarse, 1e-3);  // the test can tell
  EXPECT_LT(middle, coarse / 3) << coarse << " " << middle;
  EXPECT_LT(fine, middle / 3) << middle << " " << fine;
  EXPECT_LT(fine, 0.01);
}

TEST(ElementDirect, ExactVisibilityIsBackprojectionPastEveryOtherSurface) {
  const auto scene = furnishedCorner();
  const Light l = lightOf(scene);
  const ElementMesh mesh = buildElementMesh(scene, 0.2);
  ElementDirectOptions exact;
  exact.visibility = ElementDirectOptions::Visibility::kBackprojection;
  const ElementDirectResult r = elementDirect(scene, mesh, l.light, l.radiances, l.ownIds, exact);
  ElementDirectOptions rays;  // the default: shadow rays
  const ElementDirectResult byRays =
      elementDirect(scene, mesh, l.light, l.radiances, l.ownIds, rays);
  EXPECT_GT(r.backprojections, 0u);
  EXPECT_GT(byRays.shadowRays, 0u);
  const auto& lamp = std::get<PolygonEmitter>(l.light.emitters()[0]);
  std::vector<int> surfaceOf(mesh.vertices.size());
  for (const RadiosityElement& e : mesh.elements)
    for (int v : e.vertices)
      surfaceOf[static_cast<std::size_t>(v)] = e.surface;
  const std::vector<Vec3d> at = vertexEvaluationPoints(mesh);
  int umbra = 0, lit = 0, penumbra = 0;
  double differenceSquared = 0, referenceSquared = 0;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto s = static_cast<std::size_t>(surfaceOf[v]);
    if (s == 3) continue;  // the lamp
    const Vec3d& x = at[v];
    const Vec3d& n = mesh.normals[s];
    std::vector<int> candidates;
    for (std::size_t k = 0; k < scene.size(); ++k)
      if (k != s && k != 3) candidates.push_back(static_cast<int>(k));
    const OccludedFactor f = occludedFactor(lamp, x, n, l.light.occluders(), candidates);
    const double expected = 3 * f.factor;
    const double got = r.vertexIrradiance[v].g, ray = byRays.vertexIrradiance[v].g;
    EXPECT_NEAR(got, expected, 1e-9 * std::max(1.0, expected)) << v;
    differenceSquared += (ray - expected) * (ray - expected);
    referenceSquared += expected * expected;
    if (f.visibility == Visibility::kNone) {
      ++umbra;
      EXPECT_EQ(ray, 0) << v;
    } else if (f.visibility == Visibility::kFull) {
      ++lit;
      EXPECT_NEAR(ray, expected, 1e-9 * std::max(1.0, expected)) << v;
    } else {
      ++penumbra;
    }
  }
  EXPECT_GT(umbra, 0);
  EXPECT_GT(penumbra, 0);
  EXPECT_GT(lit, 0);
  // In the penumbra the rays see sub-patches whole or not at all: close,
  // not exact.
  EXPECT_LT(std::sqrt(differenceSquared / referenceSquared), 0.05);
  EXPECT_GT(differenceSquared, 0);
}

TEST(ElementDirect, ClosedEnclosureReachesItsMeanIrradiance) {
  // Every surface, the lamp included, of reflectance rho: the area-weighted
  // mean of the total irradiance is Phi / (A (1 - rho)), Phi = pi L A_lamp.
  const double rho = 0.5, radiance = 10, a = 2, b = 1.5, c = 1;
  const auto box = closedBox(a, b, c, grey(rho), grey(radiance));
  const Light l = lightOf(box);
  const double size = 0.2;
  const ElementMesh mesh = buildElementMesh(box, size);
  ElementDirectOptions options;
  options.visibility = ElementDirectOptions::Visibility::kNone;  // a convex enclosure
  const ElementDirectResult r = elementDirect(box, mesh, l.light, l.radiances, l.ownIds, options);
  const std::vector<Rgb> direct = elementCentroidValues(mesh, r.vertexIrradiance);
  std::map<std::array<double, 4>, std::size_t> elementAt;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const RadiosityElement& e = mesh.elements[i];
    elementAt[{static_cast<double>(e.surface), e.centroid.x, e.centroid.y, e.centroid.z}] = i;
  }
  const DirectIrradiance given = [&](std::size_t s, const Vec3d& p) {
    return direct[elementAt.at({static_cast<double>(s), p.x, p.y, p.z})];
  };
  RadiosityOptions radiosity;
  radiosity.elementSize = size;
  radiosity.tolerance = 1e-6;
  radiosity.finalGather = false;  // `given` knows the centroids only; the test reads elements
  const IndirectSolution solution = solveIndirect(box, radiosity, &given);
  ASSERT_EQ(solution.mesh.elements.size(), mesh.elements.size());
  EXPECT_LT(solution.balance.relativeResidual(), 1e-6);
  double area = 0, weighted = 0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    area += mesh.elements[i].area;
    weighted += mesh.elements[i].area * (direct[i].g + solution.indirect[i].g);
  }
  const double expected = std::numbers::pi * radiance * a * b / (area * (1 - rho));
  EXPECT_NEAR(area, 2 * (a * b + a * c + b * c), 1e-9);
  EXPECT_NEAR(weighted / area, expected, 0.01 * expected);
}

}  // namespace
}  // namespace isolux
