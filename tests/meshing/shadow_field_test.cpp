// The shadowed field's refinement (meshing/shadow_field.h) at D0 lines:
// every point it asks a value for lies either on no D0 line's near side or
// at least the nudge (1e-8 of the receiver's diameter) off it, so that an
// occluder standing on the receiver is never within backprojection's
// edge-on tolerance (1e-10) of an evaluation point. Regression: check
// points of sliver triangles along a box's foot, and nodes at its corners,
// were evaluated a sliver's width from the wall, saw light through it, and
// the dark footprints never converged.
#include "meshing/shadow_field.h"

#include <gtest/gtest.h>

#include <mutex>

#include <algorithm>
#include <cmath>

#include "meshing/discontinuities.h"
#include "meshing/discontinuity_mesh.h"
#include "tests/meshing/visibility_oracle.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

using testing::rectangleDown;
using testing::rectangleUp;

void addBox(std::vector<Occluder>& out, double x0, double x1, double y0, double y1, double h) {
  const std::vector<std::vector<Vec3d>> faces = {
      rectangleUp(x0, x1, y0, y1, h),
      {{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}},
      {{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}},
      {{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}},
      {{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}}};
  for (const std::vector<Vec3d>& f : faces)
    out.push_back({f, static_cast<int>(out.size())});
}

TEST(ShadowField, EvaluationPointsKeepOffTheFeetOfStandingOccluders) {
  std::vector<Occluder> list;
  addBox(list, 0.1, 0.5, -0.2, 0.2, 0.6);
  addBox(list, -0.9, -0.4, 0.3, 0.8, 0.9);
  addBox(list, 0.45, 0.9, 0.15, 0.7, 0.4);  // overlapping the first: corners inside corners
  const OccluderSet occluders(std::move(list));
  const std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  const ReceiverPlane plane = ReceiverPlane::of(floor);
  std::vector<DiscontinuitySegment> segments;
  int e = 0;
  for (const std::vector<Vec3d>& lamp :
       {rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), rectangleDown(0.8, 1.4, -0.9, -0.3, 2.4),
        rectangleDown(-1.5, -1.0, 1.0, 1.6, 2.2)}) {
    const PolygonEmitter emitter = PolygonEmitter::fromVertices(lamp, 1);
    const std::vector<DiscontinuitySegment> s =
        discontinuitySegments(plane, emitter, e++, occluders, testing::allOccluders(occluders));
    segments.insert(segments.end(), s.begin(), s.end());
  }
  DiscontinuityMesh mesh(plane, segments, e);
  mesh.classify([](int, const Vec3d&) { return Visibility::kPartial; });
  std::vector<std::pair<Vec2d, Vec2d>> feet;
  for (const DiscontinuitySegment& s : segments)
    if (s.type == EventType::kD0) feet.push_back({s.a, s.b});
  ASSERT_FALSE(feet.empty());
  const double diameter = std::sqrt(32.0);
  double closest = 1e300;
  std::mutex closestMutex;  // the field asks for values from several threads
  // A function with structure (so that the refinement works) that records
  // how close each point it is asked for lies to a foot.
  auto value = [&](int, const Vec2d& p) {
    const std::lock_guard<std::mutex> lock(closestMutex);
    for (const auto& [a, b] : feet) {
      const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
      const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0);
      closest = std::min(closest, std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
    }
    return 1 + std::sin(3 * p.x) * std::cos(2 * p.y);
  };
  ShadowFieldOptions options;
  options.tolerance = 0.01;
  const ShadowField field = reconstructShadowField(
      mesh, value, [](int) { return false; }, options);
  EXPECT_GT(field.evaluations, 1000u);
  EXPECT_GE(closest, 0.99e-8 * diameter) << closest / diameter << " of the diameter";
}

// Each refinement round unlabels only the triangles around its new
// vertices and spreads the others' faces into them: every triangle of the
// refined field must still lie in the face it is labelled with, as the
// arrangement's own point location finds it at the triangle's centroid.
TEST(ShadowField, RefinedTrianglesLieInTheFacesTheyAreLabelledWith) {
  std::vector<Occluder> list;
  addBox(list, 0.1, 0.5, -0.2, 0.2, 0.6);
  addBox(list, -0.9, -0.4, 0.3, 0.8, 0.9);
  const OccluderSet occluders(std::move(list));
  const std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  const ReceiverPlane plane = ReceiverPlane::of(floor);
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  const std::vector<DiscontinuitySegment> segments =
      discontinuitySegments(plane, emitter, 0, occluders, testing::allOccluders(occluders));
  DiscontinuityMesh mesh(plane, segments, 1);
  ASSERT_TRUE(mesh.valid());
  mesh.classify([](int, const Vec3d&) { return Visibility::kPartial; });
  // A value that differs from face to face (so that a wrong label shows in
  // the values too) and needs refinement everywhere.
  auto value = [&](int face, const Vec2d& p) {
    return 1 + 0.01 * face + std::sin(5 * p.x) * std::cos(4 * p.y);
  };
  ShadowFieldOptions options;
  options.tolerance = 0.01;
  options.maxVertices = 20000;
  const ShadowField field = reconstructShadowField(
      mesh, value, [](int) { return false; }, options);
  ASSERT_GT(field.rounds, 3);
  ASSERT_GT(field.triangles.size(), 2000u);
  for (const ShadowTriangle& t : field.triangles) {
    const Vec2d& a = field.points[static_cast<std::size_t>(t.nodes[0])];
    const Vec2d& b = field.points[static_cast<std::size_t>(t.nodes[1])];
    const Vec2d& c = field.points[static_cast<std::size_t>(t.nodes[2])];
    const Vec2d centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3};
    ASSERT_EQ(mesh.locate(centroid), t.face) << "triangle at " << centroid.x << " " << centroid.y;
  }
}

}  // namespace
}  // namespace isolux
