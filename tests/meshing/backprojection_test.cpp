// Exact occluded irradiance by backprojection: against closed forms
// (a square occluder parallel between a square emitter and the receiver
// plane, where the blocked part is a rectangle) and against brute-force Monte
// Carlo in degenerate configurations.
#include "meshing/backprojection.h"

#include <gtest/gtest.h>

#include <random>

#include "core/polygon.h"
#include "sampling/irradiance.h"
#include "tests/meshing/visibility_oracle.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

using testing::monteCarloFactor;
using testing::parallelRectangleFactor;
using testing::rectangleDown;
using testing::rectangleUp;

// Emitter [-0.5, 0.5]^2 at z = 2 facing down; occluder [a0, a1] x [b0, b1]
// at z = 1; the receiver point x on z = 0 facing up. From x the occluder
// projects onto the emitter's plane as [2 a0 - px, 2 a1 - px] x ..., so the
// blocked part is that rectangle clipped to the emitter, and G is the
// emitter's rectangle factor minus the blocked rectangle's (both from their
// corner closed forms, relative to x).
double closedFormOccluded(double px, double py, double a0, double a1, double b0, double b1) {
  auto rect = [&](double x0, double x1, double y0, double y1) {
    if (!(x1 > x0 && y1 > y0)) return 0.0;
    return parallelRectangleFactor(x0 - px, x1 - px, y0 - py, y1 - py, 2);
  };
  const double bx0 = std::max(-0.5, 2 * a0 - px), bx1 = std::min(0.5, 2 * a1 - px);
  const double by0 = std::max(-0.5, 2 * b0 - py), by1 = std::min(0.5, 2 * b1 - py);
  return rect(-0.5, 0.5, -0.5, 0.5) - rect(bx0, bx1, by0, by1);
}

TEST(Backprojection, ParallelSquareOccluderMatchesClosedFormAtRandomPoints) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  const double a0 = -0.35, a1 = 0.3, b0 = -0.25, b1 = 0.35;
  const OccluderSet occluders({{rectangleUp(a0, a1, b0, b1, 1), 7}});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  int partial = 0, none = 0, full = 0;
  for (int i = 0; i < 2000; ++i) {
    const double px = u(rng), py = u(rng);
    const OccludedFactor g = occludedFactor(emitter, {px, py, 0}, {0, 0, 1}, occluders,
                                            testing::allOccluders(occluders));
    const double expected = closedFormOccluded(px, py, a0, a1, b0, b1);
    EXPECT_NEAR(g.factor, expected, 2e-14) << px << " " << py;
    partial += g.visibility == Visibility::kPartial;
    none += g.visibility == Visibility::kNone;
    full += g.visibility == Visibility::kFull;
  }
  // The sample must see all three regions for the test to mean anything.
  EXPECT_GT(partial, 50);
  EXPECT_GT(full, 50);
  EXPECT_GT(none, 5);
}

TEST(Backprojection, VisibleRegionOfAnOccluderInsideTheShaftHasAHole) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  const OccluderSet occluders({{rectangleUp(-0.1, 0.1, -0.1, 0.1, 1), 0}});
  const VisibleRegion region =
      visibleRegion(emitter, {0, 0, 0}, {0, 0, 1}, occluders, testing::allOccluders(occluders));
  ASSERT_EQ(region.visibility, Visibility::kPartial);
  ASSERT_EQ(region.parts.size(), 1u);
  ASSERT_EQ(region.parts[0].holes.size(), 1u);
  // The hole is the occluder doubled (projected from z = 0 at z = 1 onto z = 2).
  EXPECT_NEAR(polygonArea(region.parts[0].holes[0]), 0.16, 1e-14);
  EXPECT_NEAR(polygonArea(region.parts[0].outer), 1.0, 1e-14);
}

struct Degenerate {
  const char* name;
  std::vector<std::vector<Vec3d>> occluders;
  Vec3d x, n;
};

// Configurations that must neither crash nor lose exactness: each is checked
// against brute-force Monte Carlo within 4 standard errors.
TEST(Backprojection, DegenerateConfigurationsAgreeWithMonteCarlo) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  const std::vector<Degenerate> cases = {
      // A box face standing on the receiver, x right at its foot.
      {"touching the receiver",
       {{{0.2, -1, 0}, {0.2, 1, 0}, {0.2, 1, 1}, {0.2, -1, 1}}},
       {0.2, 0, 0},
       {0, 0, 1}},
      {"touching, x beside it",
       {{{0.2, -1, 0}, {0.2, 1, 0}, {0.2, 1, 1}, {0.2, -1, 1}}},
       {0.25, 0.1, 0},
       {0, 0, 1}},
      // Occluder edges parallel to the emitter's edges, projecting exactly
      // onto an emitter edge from x = 0: coincident events.
      {"edges on emitter edges", {rectangleUp(-0.25, 0.25, 0.1, 0.25, 1)}, {0, 0, 0}, {0, 0, 1}},
      // In the emitter's plane: blocks nothing.
      {"coplanar with the emitter", {rectangleUp(-0.4, 0.3, -0.2, 0.6, 2)}, {0.1, 0, 0}, {0, 0, 1}},
      // In the receiver's plane, x on it: edge-on, blocks nothing.
      {"coplanar with the receiver", {rectangleUp(-1, 1, -1, 1, 0)}, {0.1, 0.2, 0}, {0, 0, 1}},
      // Crossing the receiver's plane (a tilted panel through z = 0).
      {"crossing the receiver plane",
       {{{-0.5, 0.1, -0.5}, {0.5, 0.1, -0.5}, {0.5, 0.6, 1.2}, {-0.5, 0.6, 1.2}}},
       {0, 0.3, 0},
       {0, 0, 1}},
      // Two occluders sharing an edge.
      {"sharing an edge",
       {rectangleUp(-0.3, 0.0, -0.2, 0.2, 1), rectangleUp(0.0, 0.3, -0.2, 0.2, 1)},
       {0.05, 0.02, 0},
       {0, 0, 1}},
      // Receiver tilted so that its horizon cuts the emitter.
      {"emitter partly behind the horizon",
       {rectangleUp(-0.2, 0.2, -0.2, 0.2, 1)},
       {0.1, 0, 0},
       normalize(Vec3d{1, 0, 0.2})},
      // Crossing the emitter's plane.
      {"crossing the emitter plane",
       {{{-0.3, -1, 1.5}, {-0.3, 1, 1.5}, {0.1, 1, 2.5}, {0.1, -1, 2.5}}},
       {0, 0, 0},
       {0, 0, 1}},
  };
  int k = 0;
  for (const Degenerate& c : cases) {
    std::vector<Occluder> list;
    for (const std::vector<Vec3d>& v : c.occluders)
      list.push_back({v, static_cast<int>(list.size())});
    const OccluderSet occluders(std::move(list));
    const OccludedFactor g =
        occludedFactor(emitter, c.x, c.n, occluders, testing::allOccluders(occluders));
    const testing::Estimate mc = monteCarloFactor(emitter, c.x, c.n, occluders, 400000, 100 + k++);
    EXPECT_NEAR(g.factor, mc.mean, 4 * mc.standardError + 1e-12) << c.name;
  }
}

TEST(Backprojection, NoCandidatesGivesTheUnoccludedKernel) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  const OccluderSet occluders({{rectangleUp(-0.1, 0.1, -0.1, 0.1, 1), 0}});
  const Vec3d x{0.3, 0.1, 0}, n{0, 0, 1};
  const OccludedFactor g = occludedFactor(emitter, x, n, occluders, {});
  EXPECT_EQ(g.visibility, Visibility::kFull);
  EXPECT_EQ(g.factor, polygonFactor(emitter.vertices, emitter.normal, x, n));
}

}  // namespace
}  // namespace isolux

namespace isolux {
namespace {

// A box standing on the receiver (top and four sides, open at the bottom):
// its silhouette edges are where a front face and a back face project onto
// one line, the case the fragment method must rule on by orientation.
OccluderSet boxOnFloor(double x0, double x1, double y0, double y1, double h) {
  return OccluderSet({{rectangleUp(x0, x1, y0, y1, h), 0},
                      {{{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}}, 1},
                      {{{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}}, 2},
                      {{{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}}, 3},
                      {{{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}}, 4}});
}

// The fragment method (doubles) against the exact Boolean operations (CGAL)
// at random points around boxes and panels: equal to rounding, with the
// same visibility.
TEST(Backprojection, FragmentsEqualTheExactBooleanOperations) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  std::vector<OccluderSet> scenes;
  scenes.push_back(boxOnFloor(0.1, 0.5, -0.2, 0.2, 0.6));
  scenes.push_back(boxOnFloor(-0.3, 0.3, -0.3, 0.3, 1.0));
  {
    // Two boxes, one on top of the other's corner, and a tilted panel.
    std::vector<Occluder> list;
    const OccluderSet second = boxOnFloor(-0.6, -0.05, 0.0, 0.5, 0.9);
    for (const OccluderSet* s : {static_cast<const OccluderSet*>(&scenes[0]), &second}) {
      for (const Occluder& o : s->occluders())
        list.push_back({o.vertices, static_cast<int>(list.size())});
    }
    list.push_back({{{-0.4, -0.6, 1.2}, {0.3, -0.6, 1.5}, {0.3, -0.1, 1.5}, {-0.4, -0.1, 1.2}},
                    static_cast<int>(list.size())});
    scenes.push_back(OccluderSet(std::move(list)));
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int partial = 0;
  for (const OccluderSet& occluders : scenes) {
    for (int i = 0; i < 1500; ++i) {
      const Vec3d x{u(rng), u(rng), 0};
      const Vec3d n = i % 3 == 0 ? normalize(Vec3d{0.4, -0.2, 1}) : Vec3d{0, 0, 1};
      const std::vector<int> all = testing::allOccluders(occluders);
      const OccludedFactor fast = occludedFactor(emitter, x, n, occluders, all);
      const OccludedFactor exact = occludedFactorExact(emitter, x, n, occluders, all);
      const double g0 = polygonFactor(emitter.vertices, emitter.normal, x, n);
      ASSERT_NEAR(fast.factor, exact.factor, 1e-12 * g0 + 1e-15)
          << "at " << x.x << " " << x.y << " visibility " << static_cast<int>(fast.visibility)
          << " exact " << static_cast<int>(exact.visibility);
      EXPECT_EQ(fast.visibility, exact.visibility) << x.x << " " << x.y;
      partial += exact.visibility == Visibility::kPartial;
    }
  }
  EXPECT_GT(partial, 500);
}

}  // namespace
}  // namespace isolux
