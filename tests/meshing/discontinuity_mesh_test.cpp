// The discontinuity mesh against geometry computed by hand: a square
// occluder parallel between a square emitter and the receiver, whose umbra
// and penumbra are rectangles by projective geometry. Plus degenerate
// configurations that must give a valid arrangement.
#include "meshing/discontinuity_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "meshing/backprojection.h"
#include "meshing/discontinuities.h"
#include "tests/meshing/visibility_oracle.h"
#include "tests/sampling/helpers.h"

namespace isolux {
namespace {

using testing::rectangleDown;
using testing::rectangleUp;

struct Box {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  void extend(const Vec2d& p) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
};

DiscontinuityMesh meshOf(const std::vector<Vec3d>& receiver, const PolygonEmitter& emitter,
                         const OccluderSet& occluders, const DiscontinuityOptions& options = {}) {
  const ReceiverPlane plane = ReceiverPlane::of(receiver);
  const std::vector<DiscontinuitySegment> segments = discontinuitySegments(
      plane, emitter, 0, occluders, testing::allOccluders(occluders), options);
  DiscontinuityMesh mesh(plane, segments, 1);
  mesh.classify([&](int, const Vec3d& p) {
    return visibleRegion(emitter, p, plane.frame.w, occluders, testing::allOccluders(occluders))
        .visibility;
  });
  return mesh;
}

// Triangles of the mesh's triangulation whose face's region differs from
// the exact visibility at the triangle's centroid.
int disagreements(const DiscontinuityMesh& mesh, const PolygonEmitter& emitter,
                  const OccluderSet& occluders) {
  const DiscontinuityMesh::Triangulation& t = mesh.triangulation();
  int count = 0;
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    Vec2d centroid{0, 0};
    for (int k : t.triangles[i]) {
      centroid.x += t.points[static_cast<std::size_t>(k)].x / 3;
      centroid.y += t.points[static_cast<std::size_t>(k)].y / 3;
    }
    const Vec3d p = mesh.receiver().toWorld(centroid);
    const Visibility v = visibleRegion(emitter, p, mesh.receiver().frame.w, occluders,
                                       testing::allOccluders(occluders))
                             .visibility;
    const Region expected = v == Visibility::kFull   ? Region::kLit
                            : v == Visibility::kNone ? Region::kUmbra
                                                     : Region::kPenumbra;
    count += mesh.faces()[static_cast<std::size_t>(t.face[i])].regions[0] != expected;
  }
  return count;
}

TEST(DiscontinuityMesh, ParallelSquaresGiveTheHandComputedUmbraAndPenumbra) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  const double a0 = -0.35, a1 = 0.3, b0 = -0.25, b1 = 0.35;
  const OccluderSet occluders({{rectangleUp(a0, a1, b0, b1, 1), 0}});
  const std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  const DiscontinuityMesh mesh = meshOf(floor, emitter, occluders);
  ASSERT_TRUE(mesh.valid());

  // From an emitter point y at height 2, the occluder at height 1 casts
  // 2 p - y on the floor: the umbra is the intersection of those shadows
  // over y, the penumbra their union minus the umbra.
  const Box umbraExpected{2 * a0 + 0.5, 2 * a1 - 0.5, 2 * b0 + 0.5, 2 * b1 - 0.5};
  const Box shadowExpected{2 * a0 - 0.5, 2 * a1 + 0.5, 2 * b0 - 0.5, 2 * b1 + 0.5};

  const DiscontinuityMesh::Triangulation& t = mesh.triangulation();
  const ReceiverPlane& plane = mesh.receiver();
  Box umbra, shadow;
  double umbraArea = 0, shadowArea = 0, total = 0;
  for (const MeshFace& f : mesh.faces()) {
    total += f.area;
    if (f.regions[0] == Region::kUmbra) umbraArea += f.area;
    if (f.regions[0] != Region::kLit) shadowArea += f.area;
  }
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const Region r = mesh.faces()[static_cast<std::size_t>(t.face[i])].regions[0];
    for (int k : t.triangles[i]) {
      const Vec3d w = plane.toWorld(t.points[static_cast<std::size_t>(k)]);
      if (r == Region::kUmbra) umbra.extend({w.x, w.y});
      if (r != Region::kLit) shadow.extend({w.x, w.y});
    }
  }
  EXPECT_NEAR(total, 16, 1e-9);
  EXPECT_NEAR(umbraArea,
              (umbraExpected.x1 - umbraExpected.x0) * (umbraExpected.y1 - umbraExpected.y0), 1e-9);
  EXPECT_NEAR(shadowArea,
              (shadowExpected.x1 - shadowExpected.x0) * (shadowExpected.y1 - shadowExpected.y0),
              1e-9);
  for (auto [got, want] : {std::pair{umbra, umbraExpected}, std::pair{shadow, shadowExpected}}) {
    EXPECT_NEAR(got.x0, want.x0, 1e-9);
    EXPECT_NEAR(got.x1, want.x1, 1e-9);
    EXPECT_NEAR(got.y0, want.y0, 1e-9);
    EXPECT_NEAR(got.y1, want.y1, 1e-9);
  }
  // Every arrangement vertex inside the floor lies on one of the hand-made
  // event lines x = 2 a +- 0.5, y = 2 b +- 0.5, or on the floor's edge.
  const std::vector<double> xs = {2 * a0 - 0.5, 2 * a0 + 0.5, 2 * a1 - 0.5, 2 * a1 + 0.5, -2, 2};
  const std::vector<double> ys = {2 * b0 - 0.5, 2 * b0 + 0.5, 2 * b1 - 0.5, 2 * b1 + 0.5, -2, 2};
  for (const Vec2d& p : t.points) {
    const Vec3d w = plane.toWorld(p);
    if (std::abs(w.x) > 2 + 1e-9 || std::abs(w.y) > 2 + 1e-9) continue;
    double dx = 1e300, dy = 1e300;
    for (double x : xs)
      dx = std::min(dx, std::abs(w.x - x));
    for (double y : ys)
      dy = std::min(dy, std::abs(w.y - y));
    EXPECT_LT(std::min(dx, dy), 1e-9) << w.x << " " << w.y;
  }
  // The grid of 4 x 4 event lines cuts the shadow into 3 x 3 rectangles.
  int shadowFaces = 0;
  for (const MeshFace& f : mesh.faces())
    shadowFaces += f.regions[0] != Region::kLit && f.area > 1e-9;
  EXPECT_EQ(shadowFaces, 9);
}

// With only the extremal events the mesh has fewer segments and faces, but
// the same umbra and the same shadow (umbra plus penumbra): the interior
// events only subdivide the penumbra. The occluder is turned 30 degrees so
// that its edges are not parallel to the emitter's (where every event is
// extremal).
TEST(DiscontinuityMesh, ExtremalOnlyKeepsTheUmbraAndShadow) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  std::vector<Vec3d> square;
  const double c = std::cos(0.5236), s = std::sin(0.5236);
  for (const Vec3d& v : rectangleUp(-0.45, 0.45, -0.4, 0.4, 1))
    square.push_back({c * v.x - s * v.y, s * v.x + c * v.y, v.z});
  const OccluderSet occluders({{square, 0}});
  const std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  DiscontinuityOptions extremal;
  extremal.interiorEvents = false;
  const DiscontinuityMesh full = meshOf(floor, emitter, occluders);
  const DiscontinuityMesh reduced = meshOf(floor, emitter, occluders, extremal);
  ASSERT_TRUE(full.valid());
  ASSERT_TRUE(reduced.valid());
  EXPECT_LT(reduced.counts().segments, full.counts().segments);
  EXPECT_LT(reduced.counts().faces, full.counts().faces);
  auto areas = [](const DiscontinuityMesh& mesh) {
    double umbra = 0, shadow = 0;
    for (const MeshFace& f : mesh.faces()) {
      if (f.regions[0] == Region::kUmbra) umbra += f.area;
      if (f.regions[0] != Region::kLit) shadow += f.area;
    }
    return std::pair{umbra, shadow};
  };
  const auto [umbraFull, shadowFull] = areas(full);
  const auto [umbraReduced, shadowReduced] = areas(reduced);
  EXPECT_GT(umbraFull, 0.01);
  EXPECT_NEAR(umbraReduced, umbraFull, 1e-9);
  EXPECT_NEAR(shadowReduced, shadowFull, 1e-9);
}

// Configurations that used to be hard for discontinuity meshers: each must
// give a valid arrangement whose faces tile the receiver, and whose face
// regions agree with backprojection at the faces' interior points (which
// classify() used) and at their triangles' centroids (which it did not).
TEST(DiscontinuityMesh, DegenerateConfigurationsStayValidAndConsistent) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.5, 0.5, -0.5, 0.5, 2), 1);
  struct Case {
    const char* name;
    std::vector<std::vector<Vec3d>> occluders;
  };
  const std::vector<Case> cases = {
      {"box standing on the receiver",
       {rectangleUp(-0.2, 0.2, -0.2, 0.2, 0.5),
        {{-0.2, -0.2, 0}, {0.2, -0.2, 0}, {0.2, -0.2, 0.5}, {-0.2, -0.2, 0.5}},
        {{0.2, -0.2, 0}, {0.2, 0.2, 0}, {0.2, 0.2, 0.5}, {0.2, -0.2, 0.5}},
        {{0.2, 0.2, 0}, {-0.2, 0.2, 0}, {-0.2, 0.2, 0.5}, {0.2, 0.2, 0.5}},
        {{-0.2, 0.2, 0}, {-0.2, -0.2, 0}, {-0.2, -0.2, 0.5}, {-0.2, 0.2, 0.5}}}},
      {"edges parallel to the emitter's: coincident events",
       {rectangleUp(-0.25, 0.25, 0.1, 0.25, 1)}},
      {"coplanar with the emitter", {rectangleUp(0.6, 1.0, -0.5, 0.5, 2)}},
      {"lying on the receiver", {rectangleUp(-0.5, 0.5, -0.5, 0.5, 0)}},
      {"crossing the receiver's plane",
       {{{-0.5, 0.1, -0.5}, {0.5, 0.1, -0.5}, {0.5, 0.6, 1.2}, {-0.5, 0.6, 1.2}}}},
      {"two sharing an edge",
       {rectangleUp(-0.3, 0.0, -0.2, 0.2, 1), rectangleUp(0.0, 0.3, -0.2, 0.2, 1)}},
      {"two crossing each other",
       {rectangleUp(-0.3, 0.3, -0.05, 0.05, 1),
        {{-0.05, -0.3, 0.8}, {0.05, -0.3, 0.8}, {0.05, 0.3, 1.2}, {-0.05, 0.3, 1.2}}}},
  };
  for (const Case& c : cases) {
    std::vector<Occluder> list;
    for (const std::vector<Vec3d>& v : c.occluders)
      list.push_back({v, static_cast<int>(list.size())});
    const OccluderSet occluders(std::move(list));
    const DiscontinuityMesh mesh = meshOf(rectangleUp(-2, 2, -2, 2, 0), emitter, occluders);
    EXPECT_TRUE(mesh.valid()) << c.name;
    double total = 0;
    for (const MeshFace& f : mesh.faces())
      total += f.area;
    EXPECT_NEAR(total, 16, 1e-9) << c.name;
    EXPECT_EQ(disagreements(mesh, emitter, occluders), 0) << c.name;
  }
}

// The closed boxes (six faces, outwards) of a table: a top and four legs.
std::vector<Occluder> table(double x0, double x1, double y0, double y1, double h) {
  std::vector<Occluder> out;
  auto box = [&](double a0, double a1, double b0, double b1, double c0, double c1) {
    const std::vector<std::vector<Vec3d>> faces = {
        rectangleUp(a0, a1, b0, b1, c1),
        rectangleDown(a0, a1, b0, b1, c0),
        {{a0, b0, c0}, {a1, b0, c0}, {a1, b0, c1}, {a0, b0, c1}},
        {{a1, b0, c0}, {a1, b1, c0}, {a1, b1, c1}, {a1, b0, c1}},
        {{a1, b1, c0}, {a0, b1, c0}, {a0, b1, c1}, {a1, b1, c1}},
        {{a0, b1, c0}, {a0, b0, c0}, {a0, b0, c1}, {a0, b1, c1}}};
    for (const std::vector<Vec3d>& f : faces)
      out.push_back({f, static_cast<int>(out.size())});
  };
  const double leg = 0.05, top = 0.04;
  box(x0, x1, y0, y1, h - top, h);
  for (const auto& [a, b] :
       {std::pair{x0, y0}, {x1 - leg, y0}, {x0, y1 - leg}, {x1 - leg, y1 - leg}})
    box(a, a + leg, b, b + leg, 0, h - top);
  return out;
}

// Only the visible parts of the traces: a table's legs are mostly hidden
// from the lamp by its top, and their events with them. The regions do not
// change (the same areas of lit, penumbra and umbra, and agreement with
// exact visibility at every triangle), with far fewer segments.
TEST(DiscontinuityMesh, HiddenPartsOfEventsAreDropped) {
  const PolygonEmitter emitter =
      PolygonEmitter::fromVertices(rectangleDown(-0.4, 0.6, -0.3, 0.3, 2.5), 1);
  const OccluderSet occluders(table(-0.5, 0.5, -0.4, 0.4, 0.75));
  const std::vector<Vec3d> floor = rectangleUp(-2, 2, -2, 2, 0);
  DiscontinuityOptions whole, visibleOnly;
  visibleOnly.visibleOnly = true;
  const ReceiverPlane plane = ReceiverPlane::of(floor);
  const std::vector<int> all = testing::allOccluders(occluders);
  // Total length of the traces on the receiver.
  auto length = [&](const DiscontinuityOptions& options) {
    double sum = 0;
    for (const DiscontinuitySegment& d :
         discontinuitySegments(plane, emitter, 0, occluders, all, options))
      sum += std::hypot(d.b.x - d.a.x, d.b.y - d.a.y);
    return sum;
  };
  const double visibleLength = length(visibleOnly), wholeLength = length(whole);
  EXPECT_LT(visibleLength, 0.7 * wholeLength) << visibleLength << " of " << wholeLength;

  const DiscontinuityMesh visible = meshOf(floor, emitter, occluders, visibleOnly);
  const DiscontinuityMesh all_ = meshOf(floor, emitter, occluders, whole);
  ASSERT_TRUE(visible.valid());
  EXPECT_EQ(disagreements(visible, emitter, occluders), 0);
  std::array<double, 3> areaVisible{}, areaWhole{};
  for (const MeshFace& f : visible.faces())
    areaVisible[static_cast<std::size_t>(f.regions[0])] += f.area;
  for (const MeshFace& f : all_.faces())
    areaWhole[static_cast<std::size_t>(f.regions[0])] += f.area;
  for (std::size_t r = 0; r < 3; ++r)
    EXPECT_NEAR(areaVisible[r], areaWhole[r], 1e-9) << regionName(static_cast<Region>(r));
  EXPECT_GT(areaVisible[static_cast<std::size_t>(Region::kUmbra)], 0.1);
}

// classify runs its emitters in parallel: the regions are those of a
// serial classification (each emitter's own mesh, as classifyEachFace
// would give at the faces' interior points), and an exception from the
// visibility reaches the caller as the lowest emitter's, as serially.
TEST(DiscontinuityMesh, ParallelClassificationIsTheSerialOne) {
  std::vector<Occluder> list;
  list.push_back({rectangleUp(-0.3, 0.2, -0.25, 0.3, 0.8), 0});
  list.push_back({rectangleUp(0.4, 0.9, 0.1, 0.6, 0.5), 1});
  const OccluderSet occluders(std::move(list));
  const ReceiverPlane plane = ReceiverPlane::of(rectangleUp(-2, 2, -2, 2, 0));
  std::vector<PolygonEmitter> lamps;
  for (double x : {-1.0, 0.0, 1.0})
    lamps.push_back(PolygonEmitter::fromVertices(rectangleDown(x - 0.3, x + 0.3, -0.3, 0.3, 2), 1));
  std::vector<DiscontinuitySegment> segments;
  for (std::size_t e = 0; e < lamps.size(); ++e) {
    const std::vector<DiscontinuitySegment> s = discontinuitySegments(
        plane, lamps[e], static_cast<int>(e), occluders, testing::allOccluders(occluders));
    segments.insert(segments.end(), s.begin(), s.end());
  }
  auto visibility = [&](int e, const Vec3d& p) {
    return visibleRegion(lamps[static_cast<std::size_t>(e)], p, plane.frame.w, occluders,
                         testing::allOccluders(occluders))
        .visibility;
  };
  DiscontinuityMesh parallel(plane, segments, 3), each(plane, segments, 3);
  parallel.classify(visibility);
  each.classifyEachFace(visibility);
  ASSERT_EQ(parallel.faces().size(), each.faces().size());
  int penumbra = 0;
  for (std::size_t i = 0; i < each.faces().size(); ++i) {
    EXPECT_EQ(parallel.faces()[i].regions, each.faces()[i].regions) << "face " << i;
    penumbra += each.faces()[i].combined() == Region::kPenumbra;
  }
  EXPECT_GT(penumbra, 10);

  DiscontinuityMesh failing(plane, segments, 3);
  try {
    failing.classify([&](int e, const Vec3d& p) {
      if (e > 0) throw std::runtime_error("emitter " + std::to_string(e));
      return visibility(e, p);
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "emitter 1");
  }
}

}  // namespace
}  // namespace isolux
