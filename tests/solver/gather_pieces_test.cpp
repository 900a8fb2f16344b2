// The final gather's pieces (GatherChildren, solver/indirect_gather.h):
// near a point an element shoots as its sub-triangles, each of its own
// radiosity, farther away as one polygon of their mean. Oracles: the exact
// kernel summed by brute force, its additivity over a polygon's pieces, and
// a step in radiosity across one element integrated on a fine lattice.
// Also RayVisibility's part(): a piece's shot that shares its element's
// culling gives the factors of the piece's own shot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include "sampling/irradiance.h"
#include "solver/indirect_gather.h"
#include "solver/radiosity.h"
#include "solver/ray_visibility.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec3d> cornersOf(const ElementMesh& mesh, const RadiosityElement& e) {
  const auto c = mesh.corners(e);
  return {c[0], c[1], c[2]};
}

double longestEdge(const std::vector<Vec3d>& t) {
  return std::max({length(t[1] - t[0]), length(t[2] - t[1]), length(t[0] - t[2])});
}

// Radiosity f(p) on surface 0 of `mesh` (the floor), 0 elsewhere: per
// element at its centroid, and per piece (steps x steps) at its centroid.
struct FloorRadiosity {
  std::vector<Rgb> centroids;
  GatherChildren pieces;
};
template <typename F>
FloorRadiosity floorRadiosity(const ElementMesh& mesh, int steps, double near, F f) {
  FloorRadiosity out{{}, {.steps = steps, .reflected = {}, .near = near}};
  for (const RadiosityElement& e : mesh.elements) {
    out.centroids.push_back(grey(e.surface == 0 ? f(e.centroid) : 0.0));
    for (const SubPatch& p : subPatches(cornersOf(mesh, e), steps))
      out.pieces.reflected.push_back(grey(e.surface == 0 ? f((p[0] + p[1] + p[2]) / 3.0) : 0.0));
  }
  return out;
}

// The truth: f integrated over the floor's elements on 64 x 64
// sub-triangles each, seen from p with normal n.
template <typename F>
double floorTruth(const ElementMesh& mesh, F f, const Vec3d& p, const Vec3d& n) {
  double sum = 0;
  for (const RadiosityElement& e : mesh.elementsOf(0))
    for (const SubPatch& t : subPatches(cornersOf(mesh, e), 64))
      sum += f((t[0] + t[1] + t[2]) / 3.0) * polygonFactor(t, e.normal, p, n) / kPi;
  return sum;
}

// Points over a closed box's surfaces, some a few centimetres from the
// elements of the other surfaces (the near field), some far.
struct Points {
  std::vector<Vec3d> at;
  std::vector<int> on;
};
Points boxPoints(const std::vector<RadiositySurface>& box, int count) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  Points out;
  for (int k = 0; k < count; ++k) {
    const auto& q = box[static_cast<std::size_t>(k % 6)].outer;
    // Half of them within 5 cm of an edge of the face: next to the other
    // faces' elements.
    const double u = k % 2 ? 0.02 * unit(random) : unit(random), v = unit(random);
    out.at.push_back(q[0] + u * (q[1] - q[0]) + v * (q[3] - q[0]));
    out.on.push_back(k % 6);
  }
  return out;
}

TEST(GatherPieces, UniformPiecesChangeNothing) {
  const auto box = test::closedBox(2, 3, 1.5, grey(0.5), {});
  const ElementMesh mesh = buildElementMesh(box, 0.8);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.1, 1);
  std::vector<Rgb> reflected;
  GatherChildren pieces{.steps = 2, .reflected = {}, .near = 2.0};
  for (std::size_t j = 0; j < mesh.elements.size(); ++j) {
    reflected.push_back({unit(random), unit(random), unit(random)});
    for (int q = 0; q < 4; ++q)
      pieces.reflected.push_back(reflected.back());
  }
  const UnoccludedVisibility visibility;
  const IndirectGather plain(mesh, reflected, visibility);
  const IndirectGather split(mesh, reflected, visibility, pieces);
  const Points points = boxPoints(box, 60);
  const std::vector<Rgb> a = plain.at(points.at, points.on), b = split.at(points.at, points.on);
  // The kernel is additive over a polygon's pieces.
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(channel(b[i], c), channel(a[i], c), 1e-12 * channel(a[i], c)) << i;
}

TEST(GatherPieces, NearPiecesFarMeansByBruteForce) {
  const auto box = test::closedBox(2, 3, 1.5, grey(0.5), {});
  const ElementMesh mesh = buildElementMesh(box, 0.8);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  const int steps = 3;
  GatherChildren pieces{.steps = steps, .reflected = {}, .near = 1.5};
  for (std::size_t q = 0; q < mesh.elements.size() * steps * steps; ++q)
    pieces.reflected.push_back({unit(random), 2 * unit(random), 0.5});
  const std::vector<Rgb> ignored(mesh.elements.size(), grey(100));  // replaced by the means
  const UnoccludedVisibility visibility;
  const IndirectGather gather(mesh, ignored, visibility, pieces);
  const Points points = boxPoints(box, 60);
  const std::vector<Rgb> got = gather.at(points.at, points.on);
  int near = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const Vec3d& n = mesh.normals[static_cast<std::size_t>(points.on[i])];
    Rgb want;
    for (std::size_t j = 0; j < mesh.elements.size(); ++j) {
      const RadiosityElement& e = mesh.elements[j];
      if (e.surface == points.on[i]) continue;
      const std::vector<Vec3d> t = cornersOf(mesh, e);
      const std::vector<SubPatch> sub = subPatches(t, steps);
      const double reach = pieces.near * longestEdge(t);
      if (lengthSquared(points.at[i] - e.centroid) < reach * reach) {
        ++near;
        for (std::size_t q = 0; q < sub.size(); ++q)
          want = want + pieces.reflected[j * sub.size() + q] *
                            (polygonFactor(sub[q], e.normal, points.at[i], n) / kPi);
      } else {
        Rgb mean;
        for (std::size_t q = 0; q < sub.size(); ++q)
          mean =
              mean + pieces.reflected[j * sub.size() + q] * (1.0 / static_cast<double>(sub.size()));
        want = want + mean * (polygonFactor(t, e.normal, points.at[i], n) / kPi);
      }
    }
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(channel(got[i], c), channel(want, c), 1e-12 * channel(want, c)) << i;
  }
  EXPECT_GT(near, 60);  // the near field is exercised
}

// A 1 m floor (two elements) of radiosity 1 on x < 0.5 (a shadow edge
// across both) and 0 beyond, seen from 25 cm above, facing down. The truth
// integrates the step on a fine lattice (64 x 64 sub-triangles per
// element); the pieces (3 x 3, radiosity at their centroids) must come far
// closer than the elements' one value each (their centroids').
TEST(GatherPieces, FollowAStepAcrossAnElement) {
  const std::vector<RadiositySurface> scene = {
      {test::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {}, grey(0.5), {}},
      {test::quad({0, 0, 0.25}, {0, 1, 0}, {1, 0, 0}), {}, grey(0.5), {}}};
  const ElementMesh mesh = buildElementMesh(scene, 1.5);
  ASSERT_EQ(mesh.elementsOf(0).size(), 2u);
  auto step = [](const Vec3d& p) { return p.x < 0.5 ? 1.0 : 0.0; };
  const FloorRadiosity floor = floorRadiosity(mesh, 3, 2.0, step);
  const UnoccludedVisibility visibility;
  const IndirectGather plain(mesh, floor.centroids, visibility);
  const IndirectGather split(mesh, floor.centroids, visibility, floor.pieces);
  double finerSquares = 0, uniformSquares = 0;
  for (double x = 0.1; x < 1; x += 0.1)
    for (double y = 0.15; y < 1; y += 0.35) {
      const Vec3d p{x, y, 0.25};
      const double truth = floorTruth(mesh, step, p, {0, 0, -1});
      const Vec3d at[] = {p};
      const int on[] = {1};
      const double uniform = plain.at(at, on)[0].r, finer = split.at(at, on)[0].r;
      finerSquares += (finer - truth) * (finer - truth);
      uniformSquares += (uniform - truth) * (uniform - truth);
    }
  const double finer = std::sqrt(finerSquares), uniform = std::sqrt(uniformSquares);
  // Measured: 0.097 against 0.95 (RMS over the points, of E).
  EXPECT_LT(finer, 0.4 * uniform) << "pieces " << finer << ", elements " << uniform;
}

// The pieces' reflected light is gathered at gatherIndirectSteps^2 points
// per element, coarser than the pieces, each piece taking its nearest: in
// the lit box the reflected light is smooth, so 4 x 4 pieces fed from
// 2 x 2 points give nearly the fields of 4 x 4 pieces fed from their own
// points, for a quarter of the points.
TEST(GatherPieces, TheirReflectedLightIsGatheredCoarser) {
  const auto box = test::closedBox(2, 3, 1.5, grey(0.5), grey(1));
  RadiosityOptions options;
  options.elementSize = 0.8;
  options.gatherSteps = 4;
  options.gatherIndirectSteps = 4;
  const IndirectSolution own = solveIndirect(box, options);
  options.gatherIndirectSteps = 2;
  const IndirectSolution coarse = solveIndirect(box, options);
  std::size_t reflecting = 0;  // elements of the five reflecting faces and the ceiling
  for (const RadiosityElement& e : coarse.mesh.elements)
    reflecting += box[static_cast<std::size_t>(e.surface)].reflectance.r > 0 ? 1 : 0;
  EXPECT_EQ(own.gather.pieces, 16 * reflecting);
  EXPECT_EQ(coarse.gather.pieces, 4 * reflecting);
  double squares = 0;
  int count = 0;
  for (std::size_t k = 0; k < box.size(); ++k)
    for (double u = 0.05; u < 1; u += 0.15)
      for (double v = 0.07; v < 1; v += 0.15) {
        const auto& q = box[k].outer;
        const Vec3d p = q[0] + u * (q[1] - q[0]) + v * (q[3] - q[0]);
        const double a = own.fields[k].at(p), b = coarse.fields[k].at(p);
        ASSERT_GT(a, 0);
        squares += (b - a) * (b - a) / (a * a);
        ++count;
      }
  // Measured: 0.27% RMS; with each piece fed from the next element's
  // points, 0.49% (the solve is deterministic, whatever the threads).
  EXPECT_LT(std::sqrt(squares / count), 0.004);
}

// A piece's shot that shares its element's culling (part()) against the
// piece's own shot: the same rays, the same factors.
TEST(GatherPieces, RayPartsGiveTheFactorsOfTheirOwnShots) {
  const auto scene = test::furnishedCorner();
  const ElementMesh mesh = buildElementMesh(scene, 0.4);
  const RayVisibility rays(scene, 2);
  int compared = 0, shadowed = 0;
  for (std::size_t j = 0; j < mesh.elements.size(); j += 7) {
    const RadiosityElement& e = mesh.elements[j];
    const auto whole =
        rays.shot(PolygonEmitter{cornersOf(mesh, e), e.normal, 1.0}, e.surface, mesh);
    for (const SubPatch& p : subPatches(cornersOf(mesh, e), 2)) {
      const PolygonEmitter piece{{p[0], p[1], p[2]}, e.normal, 1.0};
      const auto part = whole->part(piece);
      ASSERT_NE(part, nullptr);
      const auto own = rays.shot(piece, e.surface, mesh);
      for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
        const double a = part->factor(i), b = own->factor(i);
        EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, b)) << "shooter " << j << ", element " << i;
        const double unblocked = polygonFactor(piece.vertices, piece.normal,
                                               mesh.elements[i].centroid, mesh.elements[i].normal);
        if (b < unblocked * (1 - 1e-9)) ++shadowed;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(shadowed, 20);  // occlusion is exercised
}

// The near field's second pass (IndirectGather::nearCorrection,
// NearField). A fine
// radiosity equal to the pieces' own changes nothing: the kernel adds up
// over the sub-triangles.
TEST(NearField, ThePiecesOwnRadiosityChangesNothing) {
  const auto box = test::closedBox(2, 3, 1.5, grey(0.5), {});
  const ElementMesh mesh = buildElementMesh(box, 0.8);
  const int steps = 2;
  GatherChildren pieces{.steps = steps, .reflected = {}, .near = 1.5};
  for (const RadiosityElement& e : mesh.elements)
    for (int q = 0; q < steps * steps; ++q)
      pieces.reflected.push_back({0.2 + 0.1 * e.surface, 0.5, 1.0});
  const std::vector<Rgb> ignored(mesh.elements.size(), grey(1));
  const UnoccludedVisibility visibility;
  const IndirectGather gather(mesh, ignored, visibility, pieces);
  const Points points = boxPoints(box, 60);
  std::size_t asked = 0;
  const FineRadiosity fine = [&](std::span<const Vec3d> at, std::span<const int> on) {
    asked += at.size();
    std::vector<Rgb> out;
    for (int s : on)
      out.push_back({0.2 + 0.1 * s, 0.5, 1.0});
    return out;
  };
  const std::vector<Rgb> added = gather.nearCorrection(points.at, points.on, fine);
  const std::vector<Rgb> gathered = gather.at(points.at, points.on);
  EXPECT_GT(asked, 100u);  // the points by the edges have close pieces
  for (std::size_t i = 0; i < added.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(channel(added[i], c), 0.0, 1e-12 * channel(gathered[i], c)) << i;
}

// A floor whose radiosity falls linearly towards a wall (a room's concave
// edge: both sides darken towards it), seen from the wall 0.5 to 10 cm above
// the floor. Truth: the ramp integrated over 64 x 64 sub-triangles per
// element. The pieces (4 x 4, radiosity at their centroids) are too bright
// for the points closest to the edge; with the second pass, given the ramp
// itself, each sub-triangle asked for once.
TEST(NearField, FollowsARampToAConcaveEdge) {
  const std::vector<RadiositySurface> scene = {
      {test::quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {}, grey(0.5), {}},
      {test::quad({0, 0, 0}, {0, 1, 0}, {0, 0, 1}), {}, grey(0.5), {}}};
  const ElementMesh mesh = buildElementMesh(scene, 1.5);
  ASSERT_EQ(mesh.elementsOf(0).size(), 2u);
  ASSERT_GT(mesh.normals[1].x, 0.5);  // the wall faces the floor
  auto ramp = [](const Vec3d& p) { return 0.2 + 0.8 * std::min(p.x / 0.3, 1.0); };
  const FloorRadiosity floor = floorRadiosity(mesh, 4, 1.5, ramp);
  const UnoccludedVisibility visibility;
  const IndirectGather gather(mesh, floor.centroids, visibility, floor.pieces);
  std::vector<Vec3d> at;
  for (double z : {0.005, 0.01, 0.02, 0.04, 0.1})
    for (double y : {0.3, 0.5, 0.7})
      at.push_back({0, y, z});
  const std::vector<int> on(at.size(), 1);
  std::vector<Vec3d> asked;
  const FineRadiosity fine = [&](std::span<const Vec3d> points, std::span<const int> surfaces) {
    std::vector<Rgb> out;
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(surfaces[i], 0);
      asked.push_back(points[i]);
      out.push_back(grey(ramp(points[i])));
    }
    return out;
  };
  const std::vector<Rgb> gathered = gather.at(at, on);
  const std::vector<Rgb> added = gather.nearCorrection(at, on, fine);
  double worstBefore = 0, worstAfter = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double truth = floorTruth(mesh, ramp, at[i], {1, 0, 0});
    worstBefore = std::max(worstBefore, std::abs(gathered[i].r - truth) / truth);
    worstAfter = std::max(worstAfter, std::abs(gathered[i].r + added[i].r - truth) / truth);
  }
  // Measured: 0.0 against 0.0 (the largest relative error of E).
  // Measured: 4.2% against 95% (the pieces' 0.42 at the first row, the
  // ramp 0.2 at the edge).
  EXPECT_LT(worstAfter, 0.1);
  EXPECT_LT(worstAfter, 0.2 * worstBefore) << worstAfter << " against " << worstBefore;
  EXPECT_GT(worstBefore, 0.05);
  std::sort(asked.begin(), asked.end(), [](const Vec3d& a, const Vec3d& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  });
  EXPECT_EQ(std::adjacent_find(asked.begin(), asked.end(),
                               [](const Vec3d& a, const Vec3d& b) {
                                 return a.x == b.x && a.y == b.y && a.z == b.z;
                               }),
            asked.end());
}

}  // namespace
}  // namespace isolux
