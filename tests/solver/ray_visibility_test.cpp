// Shadow-ray visibility for interreflection (solver/ray_visibility.h)
// against exact backprojection (BackprojectionVisibility, itself checked
// against backprojection past every surface in radiosity_visibility_test):
// shot by shot on scenes with occluders, then whole solves, whose indirect
// light must stay within the bound docs/radiosity.md states, with the
// energy balance closed.
#include "solver/ray_visibility.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sampling/irradiance.h"
#include "solver/monte_carlo.h"
#include "solver/radiosity.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

struct ShotErrors {
  double flux = 0;     // sum over elements of A |G_rays - G_exact|, over the shots
  double exact = 0;    // sum over elements of A G_exact
  double largest = 0;  // max over elements of |G_rays - G_exact| / G_unblocked
  int shadowed = 0;    // elements with G_exact < G_unblocked
  int differing = 0;   // elements where the two differ
};

// Every element's G for the lamps' own polygons and random element
// shooters, by both strategies.
ShotErrors compareShots(const std::vector<RadiositySurface>& scene, double elementSize,
                        const RayVisibility& rays, int shooters) {
  const ElementMesh mesh = buildElementMesh(scene, elementSize);
  const BackprojectionVisibility exact(scene);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.elements.size() - 1);
  ShotErrors out;
  std::vector<std::pair<PolygonEmitter, int>> shots;
  for (std::size_t s = 0; s < scene.size(); ++s)
    if (scene[s].isEmitter())
      shots.push_back({PolygonEmitter::fromVertices(scene[s].outer, 1), static_cast<int>(s)});
  while (static_cast<int>(shots.size()) < shooters) {
    const RadiosityElement& e = mesh.elements[pick(rng)];
    const auto c = mesh.corners(e);
    shots.push_back({PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1}, e.surface});
  }
  for (const auto& [shooter, surface] : shots) {
    const auto byRays = rays.shot(shooter, surface, mesh);
    const auto byExact = exact.shot(shooter, surface, mesh);
    for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
      const RadiosityElement& e = mesh.elements[i];
      const double g = byRays->factor(i), want = byExact->factor(i);
      if (e.surface == surface) {
        EXPECT_EQ(g, 0);
        continue;
      }
      const double unblocked =
          polygonFactor(shooter.vertices, shooter.normal, e.centroid, e.normal);
      EXPECT_GE(g, 0);
      EXPECT_LE(g, unblocked * (1 + 1e-12) + 1e-300);
      out.flux += e.area * std::abs(g - want);
      out.exact += e.area * want;
      if (unblocked > 0) out.largest = std::max(out.largest, std::abs(g - want) / unblocked);
      if (want < unblocked * (1 - 1e-9)) ++out.shadowed;
      if (std::abs(g - want) > 1e-12 * unblocked) ++out.differing;
    }
  }
  return out;
}

// Per shot, the flux the rays misplace is at most 5% of the flux received
// (measured: 0.9%, 2.9% and 0.13% with 16 rays per triangle; the box's
// lamp is one large shooter), only elements in partial shadow differ, and
// the exact fallback for partial shadow leaves only the shadows that pass
// between the rays (measured: 0.02%, 0.0006%, 0.01%).
TEST(RayVisibility, ShotsAgreeWithBackprojectionPastOccluders) {
  struct Case {
    const char* name;
    std::vector<RadiositySurface> scene;
    double elementSize;
    int shooters = 16;  // the lamps, then random elements
  };
  // The corner's lamp as a 24-gon: 22 triangles, 352 rays per element,
  // more than RayScene traces in the calling thread.
  auto discLamp = test::furnishedCorner();
  discLamp[3].outer = discPolygon({1, 1, 1.5}, {0, 0, -1}, 0.5, 24);
  const Case cases[] = {{"furnished corner", test::furnishedCorner(), 0.3},
                        {"disc lamp", discLamp, 0.5, 1},
                        {"box above a floor", test::boxAboveFloor(), 0.2},
                        {"Cornell box", test::cornellBox(), 0.1}};
  for (const Case& c : cases) {
    const RayVisibility subPatches(c.scene);
    const ShotErrors e = compareShots(c.scene, c.elementSize, subPatches, c.shooters);
    EXPECT_GT(e.shadowed, 10 * c.shooters / 4) << c.name << ": the scene must actually shadow";
    EXPECT_LT(e.flux, 0.05 * e.exact) << c.name;
    EXPECT_LT(e.differing, e.shadowed) << c.name;
    const RayVisibility fallback(c.scene, 4, RayVisibility::Partial::kBackprojection);
    const ShotErrors f = compareShots(c.scene, c.elementSize, fallback, c.shooters);
    EXPECT_LT(f.flux, 0.5 * e.flux + 1e-12 * e.exact) << c.name;
  }
}

// An unoccluded scene gives the bare kernel exactly: no ray is traced
// where the shafts hold no occluder.
TEST(RayVisibility, NoOccluderMeansTheExactKernel) {
  const auto scene = test::openCorner(grey(0.5), grey(0.5), 2);
  const RayVisibility rays(scene);
  const ShotErrors e = compareShots(scene, 0.4, rays, 8);
  EXPECT_EQ(e.flux, 0);
  EXPECT_EQ(e.shadowed, 0);
}

// Whole solves: the indirect light with rays against the same solve with
// exact backprojection, element by element (within 5% of the largest
// value; measured 1.2-1.3% in the Cornell box, 1.4% under the box) and in
// total (2%; measured 0.2% and 1.1%); the lamps' direct light
// within 5% in L1 (measured 0.15% and 2.6%).
void expectIndirectClose(const std::vector<RadiositySurface>& scene, double elementSize,
                         const char* name) {
  RadiosityOptions options;
  options.elementSize = elementSize;
  options.tolerance = 1e-2;
  options.visibility = std::make_shared<BackprojectionVisibility>(scene);
  const IndirectSolution exact = solveIndirect(scene, options);
  options.visibility = std::make_shared<RayVisibility>(scene);
  const IndirectSolution rays = solveIndirect(scene, options);
  EXPECT_EQ(rays.visibility, "rays");
  EXPECT_LE(rays.balance.relativeResidual(), 1e-6) << name;
  EXPECT_LE(exact.balance.relativeResidual(), 1e-6) << name;
  ASSERT_EQ(rays.indirect.size(), exact.indirect.size());
  for (int c = 0; c < 3; ++c) {
    double largest = 0, worst = 0, fluxExact = 0, fluxRays = 0, directError = 0, direct = 0;
    for (std::size_t i = 0; i < exact.indirect.size(); ++i)
      largest = std::max(largest, channel(exact.indirect[i], c));
    if (!(largest > 0)) continue;
    for (std::size_t i = 0; i < exact.indirect.size(); ++i) {
      const double a = rays.mesh.elements[i].area;
      worst =
          std::max(worst, std::abs(channel(rays.indirect[i], c) - channel(exact.indirect[i], c)));
      fluxExact += a * channel(exact.indirect[i], c);
      fluxRays += a * channel(rays.indirect[i], c);
      directError += a * std::abs(channel(rays.direct[i], c) - channel(exact.direct[i], c));
      direct += a * channel(exact.direct[i], c);
    }
    // The bounds of docs/radiosity.md ("Shadow rays").
    EXPECT_LT(worst, 0.05 * largest) << name << " channel " << c;
    EXPECT_LT(std::abs(fluxRays - fluxExact), 0.02 * fluxExact) << name << " channel " << c;
    EXPECT_LT(directError, 0.05 * direct) << name << " channel " << c;
  }
}

TEST(RayVisibility, IndirectLightPastTheCornellBlocks) {
  expectIndirectClose(test::cornellBox(), 0.3, "Cornell box");
}

TEST(RayVisibility, IndirectLightUnderABoxAboveAFloor) {
  expectIndirectClose(test::boxAboveFloor(), 0.3, "box above a floor");
}

// Fixed sub-patches per shooter: one thread or two, the same numbers.
TEST(RayVisibility, ResultsDoNotDependOnThreads) {
  const auto scene = test::cornellBox();
  RadiosityOptions options;
  options.elementSize = 0.15;
  options.tolerance = 1e-2;
  options.visibility = std::make_shared<RayVisibility>(scene);
  IndirectSolution runs[2];
  for (int t = 0; t < 2; ++t) {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(t + 1));
    runs[t] = solveIndirect(scene, options);
  }
  ASSERT_GT(runs[0].mesh.elements.size(), 64u) << "more than one chunk";
  EXPECT_EQ(runs[0].shots, runs[1].shots);
  for (std::size_t i = 0; i < runs[0].indirect.size(); ++i)
    EXPECT_EQ(runs[0].indirect[i], runs[1].indirect[i]) << "element " << i;
}

}  // namespace
}  // namespace isolux
