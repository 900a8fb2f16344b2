// Interreflection against closed forms and against a direct solve of the
// same discretization: the average irradiance of a closed room with one
// reflectance, the furnace, progressive refinement against Eigen's LU on
// open scenes (with and without occluders), the energy balance, openings
// that let light escape, and no pass at all when nothing reflects.
#include "solver/radiosity.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <atomic>
#include <cmath>
#include <numbers>

#include "sampling/irradiance.h"
#include "solver/radiosity_dense.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::closedBox;
using test::openCorner;
using test::quad;

constexpr double kPi = std::numbers::pi;

double totalArea(const ElementMesh& mesh) {
  double a = 0;
  for (const RadiosityElement& e : mesh.elements)
    a += e.area;
  return a;
}

// Sum over elements of (E_dir + E_ind) A, channel c: the flux that arrived.
double arrivingFlux(const IndirectSolution& s, int c) {
  double sum = 0;
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i)
    sum += (channel(s.direct[i], c) + channel(s.indirect[i], c)) * s.mesh.elements[i].area;
  return sum;
}

// In a closed room where every surface has reflectance rho, all emitted
// light arrives somewhere, and a fraction rho of what arrives leaves again:
// the flux arriving is Phi / (1 - rho), the average irradiance
// Phi / (A (1 - rho)). The solution misses at most tol / (1 - rho) of it
// (the unshot flux and its later bounces) plus the centroid collocation's
// discretization error, which shrinks as the elements do.
double closedRoomError(const Rgb& rho, int c, double elementSize, double tolerance) {
  const double radiance = 2;
  const auto box = closedBox(3, 2, 2.5, rho, grey(radiance));
  const double area = 2 * (3 * 2 + 3 * 2.5 + 2 * 2.5);
  const double phi = kPi * radiance * 3 * 2;
  RadiosityOptions options;
  options.elementSize = elementSize;
  options.tolerance = tolerance;
  const IndirectSolution s = solveIndirect(box, options);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.visibility, "enclosure");
  EXPECT_NEAR(totalArea(s.mesh), area, 1e-12 * area);
  const double expected = phi / (area * (1 - rho[c]));
  return std::abs(arrivingFlux(s, c) / area / expected - 1);
}

TEST(Radiosity, ClosedRoomAverageIrradianceIsPhiOverAOneMinusRho) {
  const Rgb rho{0.3, 0.5, 0.8};
  for (int c = 0; c < 3; ++c)
    EXPECT_LT(closedRoomError(rho, c, 0.6, 1e-3), 1e-3 / (1 - rho[c]) + 1e-3) << "channel " << c;
  // At a tight tolerance only the discretization is left, and it shrinks.
  const double coarse = closedRoomError(grey(0.5), 0, 1.0, 1e-8);
  const double fine = closedRoomError(grey(0.5), 0, 0.5, 1e-8);
  EXPECT_LT(fine, coarse);
  EXPECT_LT(fine, 3e-4);
}

// The furnace: every surface emits M and reflects rho; the radiosity
// M / (1 - rho) is uniform, and the exact kernel makes every element's form
// factors to the rest of the closed box sum to 1 at its centroid, so only
// the stopping tolerance remains.
TEST(Radiosity, FurnaceRadiosityIsMOverOneMinusRho) {
  const Rgb rho{0.2, 0.5, 0.7};
  const double radiance = 1.5;
  const auto box = test::furnaceBox(2, 3, 1.5, rho, radiance);
  RadiosityOptions options;
  options.elementSize = 0.5;
  options.tolerance = 1e-4;
  const IndirectSolution s = solveIndirect(box, options);
  ASSERT_TRUE(s.converged);
  for (int c = 0; c < 3; ++c) {
    const double expected = kPi * radiance / (1 - rho[c]);
    for (const Rgb& b : s.radiosity)
      // Unshot radiosity left is about tol M per element; it would have
      // added at most rho / (1 - rho) times that.
      EXPECT_NEAR(channel(b, c), expected, 2 * options.tolerance * expected) << "channel " << c;
  }
  // Closed: what escapes is the centroid collocation's small deficit (the
  // midpoint rule for each shooter's factors summed over the receivers).
  for (int c = 0; c < 3; ++c)
    EXPECT_LT(std::abs(channel(s.balance.escaped, c)), 1e-3 * channel(s.balance.injected, c));
}

// Progressive refinement against the direct solve of the same system; at
// the default tolerance the flux still missing is bounded by what is left
// unshot (amplified by at most 1 / (1 - rho_max)), and it is never
// negative; at a tight tolerance the two agree element by element.
void expectAgreesWithDense(const std::vector<RadiositySurface>& scene, double elementSize,
                           double rhoMax, const char* expectedVisibility) {
  std::vector<Rgb> dense;
  for (double tolerance : {1e-3, 1e-9}) {
    RadiosityOptions options;
    options.elementSize = elementSize;
    options.tolerance = tolerance;
    const IndirectSolution s = solveIndirect(scene, options);
    ASSERT_TRUE(s.converged);
    EXPECT_EQ(s.visibility, expectedVisibility);
    // The emitters' shots come first and are the same at any tolerance.
    if (dense.empty())
      dense = solveIndirectDense(s.mesh, scene, s.direct, *chooseVisibility(scene));
    ASSERT_EQ(dense.size(), s.indirect.size());
    for (int c = 0; c < 3; ++c) {
      double missing = 0, largest = 0;
      for (std::size_t i = 0; i < dense.size(); ++i) {
        const double d = channel(dense[i], c), p = channel(s.indirect[i], c);
        largest = std::max(largest, d);
        if (tolerance < 1e-6) {
          EXPECT_NEAR(p, d, 1e-7 * d + 1e-12) << "element " << i;
        }
        EXPECT_LE(p, d * (1 + 1e-9) + 1e-12) << "element " << i;
        missing += (d - p) * s.mesh.elements[i].area;
      }
      EXPECT_GT(largest, 0);
      EXPECT_LE(missing, 1.05 * channel(s.balance.unshot, c) / (1 - rhoMax) + 1e-12);
    }
  }
}

TEST(Radiosity, ProgressiveAgreesWithDenseOnAnOpenCorner) {
  expectAgreesWithDense(openCorner({0.6, 0.4, 0.2}, {0.3, 0.7, 0.5}, 3), 0.35, 0.7, "enclosure");
}

TEST(Radiosity, ProgressiveAgreesWithDensePastOccluders) {
  // A table top (both faces) between the lamp and the floor: shadow rays.
  auto scene = openCorner(grey(0.5), grey(0.6), 3);
  scene.push_back({quad({0.7, 0.7, 0.6}, {0.6, 0, 0}, {0, 0.6, 0}), {}, grey(0.4), {}});
  scene.push_back({quad({0.7, 0.7, 0.6}, {0, 0.6, 0}, {0.6, 0, 0}), {}, grey(0.4), {}});
  expectAgreesWithDense(scene, 0.7, 0.6, "rays");
}

// The balance: what went in = absorbed + escaped + unshot, with the
// absorbed flux recomputed from the solution's own irradiances.
void expectBalanced(const IndirectSolution& s, std::span<const RadiositySurface> scene) {
  EXPECT_LE(s.balance.relativeResidual(), 1e-6);
  for (int c = 0; c < 3; ++c) {
    double absorbed = 0;
    for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
      const double rho =
          channel(scene[static_cast<std::size_t>(s.mesh.elements[i].surface)].reflectance, c);
      absorbed += (1 - rho) * (channel(s.direct[i], c) + channel(s.indirect[i], c)) *
                  s.mesh.elements[i].area;
    }
    const double in = channel(s.balance.injected, c);
    EXPECT_NEAR(absorbed, channel(s.balance.absorbed, c), 1e-9 * in);
    EXPECT_NEAR(in, absorbed + channel(s.balance.escaped, c) + channel(s.balance.unshot, c),
                1e-6 * in);
    EXPECT_LE(channel(s.balance.unshot, c), 1e-3 * in);
  }
}

TEST(Radiosity, EnergyBalancesInAClosedRoom) {
  const auto box = closedBox(3, 2, 2.5, {0.7, 0.5, 0.3}, {1, 2, 3});
  RadiosityOptions options;
  options.elementSize = 0.5;
  const IndirectSolution s = solveIndirect(box, options);
  expectBalanced(s, box);
  // The emitted flux is the ceiling's pi L A, per channel.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(channel(s.balance.injected, c), kPi * (c + 1) * 6, 1e-12 * kPi * (c + 1) * 6);
  // Closed: what escapes is the discretization's small deficit.
  for (int c = 0; c < 3; ++c)
    EXPECT_LT(std::abs(channel(s.balance.escaped, c)), 1e-2 * channel(s.balance.injected, c));
}

TEST(Radiosity, AnOpenSceneLetsLightEscapeAndStillBalances) {
  const auto scene = openCorner(grey(0.5), {0.2, 0.4, 0.6}, 2);
  RadiosityOptions options;
  options.elementSize = 0.4;
  const IndirectSolution s = solveIndirect(scene, options);
  expectBalanced(s, scene);
  for (int c = 0; c < 3; ++c) {
    // Much of the lamp's light leaves through the open sides and top; the
    // lamp's own shot alone loses its flux times 1 - (sum of its factors).
    EXPECT_GT(channel(s.balance.escaped, c), 0.2 * channel(s.balance.injected, c));
  }
}

// The API the solve command uses: the caller's direct light in, reflected
// light out. With the exact direct irradiance as the input, the result is
// the same as letting the emitters shoot (their shots are that very
// irradiance), and the balance covers the reflected flux.
TEST(Radiosity, AGivenDirectLightGivesTheSameIndirectLight) {
  const auto scene = openCorner({0.6, 0.4, 0.2}, grey(0.5), 3);
  const RadiositySurface& lamp = scene[3];
  const PolygonEmitter emitter = PolygonEmitter::fromVertices(lamp.outer, 1);
  RadiosityOptions options;
  options.elementSize = 0.35;
  options.tolerance = 1e-6;
  const ElementMesh mesh = buildElementMesh(scene, options.elementSize);
  const DirectIrradiance direct = [&](std::size_t surface, const Vec3d& x) {
    return lamp.radiance *
           polygonFactor(emitter.vertices, emitter.normal, x, mesh.normals[surface]);
  };
  const IndirectSolution given = solveIndirect(scene, options, &direct);
  const IndirectSolution shot = solveIndirect(scene, options);
  ASSERT_EQ(given.indirect.size(), shot.indirect.size());
  for (std::size_t i = 0; i < given.indirect.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(channel(given.direct[i], c), channel(shot.direct[i], c),
                  1e-12 * channel(shot.direct[i], c) + 1e-15);
      EXPECT_NEAR(channel(given.indirect[i], c), channel(shot.indirect[i], c),
                  1e-5 * channel(shot.indirect[i], c) + 1e-12);
    }
  // Reflected flux in: sum rho E_dir A.
  double firstBounce = 0;
  for (std::size_t i = 0; i < given.mesh.elements.size(); ++i)
    firstBounce +=
        channel(scene[static_cast<std::size_t>(given.mesh.elements[i].surface)].reflectance, 0) *
        given.direct[i].r * given.mesh.elements[i].area;
  EXPECT_NEAR(given.balance.injected.r, firstBounce, 1e-12 * firstBounce);
  EXPECT_LE(given.balance.relativeResidual(), 1e-6);
}

// The receivers of a shot are split into fixed chunks whose sums are added
// in order: one thread or two give the same numbers, bit for bit.
TEST(Radiosity, ResultsDoNotDependOnThreads) {
  const auto box = closedBox(3, 2, 2.5, {0.7, 0.5, 0.3}, {1, 2, 3});
  RadiosityOptions options;
  options.elementSize = 0.4;
  IndirectSolution runs[2];
  for (int t = 0; t < 2; ++t) {
    const tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                      static_cast<std::size_t>(t + 1));
    runs[t] = solveIndirect(box, options);
  }
  ASSERT_GT(runs[0].mesh.elements.size(), 64u) << "more than one chunk";
  EXPECT_EQ(runs[0].shots, runs[1].shots);
  for (std::size_t i = 0; i < runs[0].indirect.size(); ++i)
    EXPECT_EQ(runs[0].indirect[i], runs[1].indirect[i]) << "element " << i;
  EXPECT_EQ(runs[0].balance.escaped, runs[1].balance.escaped);
}

// The shooters' factors are kept from their first shot for their later
// ones (RadiosityOptions::factorCacheBytes): the same numbers whether every
// row is kept, only a few (the budget runs out), or none, past occluders
// (shadow rays) as in an empty box.
TEST(Radiosity, KeptFactorsGiveTheSameSolution) {
  for (const auto& scene :
       {closedBox(3, 2, 2.5, {0.7, 0.5, 0.3}, {1, 2, 3}), test::furnishedCorner()}) {
    RadiosityOptions options;
    options.elementSize = 0.4;
    options.finalGather = false;
    const IndirectSolution all = solveIndirect(scene, options);
    const std::size_t row = all.mesh.elements.size() * sizeof(double);
    ASSERT_GT(all.shots, static_cast<long long>(2 * all.mesh.elements.size()))
        << "shooters shoot more than once";
    for (const std::size_t bytes : {std::size_t(0), 5 * row}) {
      options.factorCacheBytes = bytes;
      const IndirectSolution some = solveIndirect(scene, options);
      EXPECT_EQ(some.shots, all.shots) << bytes;
      for (std::size_t i = 0; i < all.indirect.size(); ++i) {
        EXPECT_EQ(some.indirect[i], all.indirect[i]) << "element " << i << ", " << bytes;
        EXPECT_EQ(some.direct[i], all.direct[i]) << "element " << i << ", " << bytes;
      }
      EXPECT_EQ(some.balance.escaped, all.balance.escaped);
    }
  }
}

TEST(Radiosity, NothingReflectsSoNoPassIsMade) {
  const auto scene = openCorner({}, {}, 3);
  std::atomic<int> calls{0};
  const DirectIrradiance direct = [&](std::size_t, const Vec3d&) {
    ++calls;
    return grey(1);
  };
  for (const DirectIrradiance* d : {static_cast<const DirectIrradiance*>(nullptr), &direct}) {
    const IndirectSolution s = solveIndirect(scene, RadiosityOptions{}, d);
    EXPECT_TRUE(s.skipped);
    EXPECT_EQ(s.shots, 0);
    EXPECT_TRUE(s.mesh.elements.empty());
    ASSERT_EQ(s.fields.size(), scene.size());
    EXPECT_EQ(s.fields[0].at({1, 1, 0}), 0);
  }
  EXPECT_EQ(calls.load(), 0);
  // One reflecting surface is enough for a pass.
  auto reflecting = scene;
  reflecting[0].reflectance = {0, 0.1, 0};
  const IndirectSolution s = solveIndirect(reflecting, RadiosityOptions{});
  EXPECT_FALSE(s.skipped);
  EXPECT_GT(s.shots, 0);
}

}  // namespace
}  // namespace isolux
