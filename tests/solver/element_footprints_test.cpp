// Footprints for the radiosity elements (solver/element_footprints.h), and
// the two regressions they fix: light under a box standing on a floor, and
// a ceiling lit above a panel hung just under it (the office's ceiling was
// 150 lx there against the path tracer's 7 lx).
#include <gtest/gtest.h>

#include <cmath>

#include "core/polygon.h"
#include "solver/element_footprints.h"
#include "solver/indirect_field.h"
#include "solver/path_tracer.h"
#include "solver/radiosity.h"
#include "solver/radiosity_elements.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::quad;

// The four sides and the top of the box [x0, x0 + w] x [y0, y0 + w] x
// [0, h], facing out, no bottom.
void addBox(std::vector<RadiositySurface>& scene, double x0, double y0, double w, double h,
            const Rgb& rho) {
  const Vec3d o{x0, y0, 0}, x{w, 0, 0}, y{0, w, 0}, z{0, 0, h};
  for (const std::vector<Vec3d>& face :
       {quad(o, x, z), quad(o + x, y, z), quad(o + x + y, -1.0 * x, z), quad(o + y, -1.0 * y, z),
        quad(o + z, x, y)})
    scene.push_back({face, {}, rho, {}});
}

// A closed 4 x 4 x 3 m room, reflectance 0.5, a 0.6 m lamp panel hung
// `gap` under the ceiling (facing down, black), a 0.5 m box standing on the
// floor at (2.5, 2.5), a 1 m upright partition quad, a box against the
// wall x = 0, and a 0.06 m square post 1.5 m high at (3.3, 0.6) with a
// 0.3 m shelf on top (a foot too narrow to mesh at these sizes, closed
// above).
std::vector<RadiositySurface> furnishedRoom(double gap) {
  std::vector<RadiositySurface> room = test::closedBox(4, 4, 3, grey(0.5), {});
  room.push_back({quad({1.7, 1.7, 3 - gap}, {0, 0.6, 0}, {0.6, 0, 0}), {}, {}, grey(100)});
  addBox(room, 2.5, 2.5, 0.5, 0.5, grey(0.5));
  room.push_back({quad({1, 3.5, 0}, {1, 0, 0}, {0, 0, 1}), {}, grey(0.5), {}});
  addBox(room, 0, 0.5, 0.4, 0.4, grey(0.5));
  addBox(room, 3.3, 0.6, 0.06, 1.5, grey(0.5));
  room.pop_back();  // the post's own top: the shelf closes it
  room.push_back({quad({3.18, 0.48, 1.5}, {0.3, 0, 0}, {0, 0.3, 0}), {}, grey(0.5), {}});
  room.push_back({quad({3.18, 0.48, 1.5}, {0, 0.3, 0}, {0.3, 0, 0}), {}, grey(0.5), {}});
  return room;
}

TEST(ElementFootprints, FeetAndHangingPanelsOnly) {
  const auto room = furnishedRoom(0.05);
  const auto footprints = elementFootprints(room, 1.0);
  ASSERT_EQ(footprints.size(), room.size());
  // The floor: the free box's foot only (the partition is one quad, an open
  // chain; the other box touches the wall's foot, i.e. the floor's edge).
  ASSERT_EQ(footprints[0].meshed.size(), 1u);
  EXPECT_NEAR(polygonArea(footprints[0].meshed[0]), 0.25, 1e-12);
  EXPECT_GT(newellNormal(footprints[0].meshed[0]).z, 0);
  for (const Vec3d& p : footprints[0].meshed[0]) {
    EXPECT_NEAR(p.z, 0, 1e-12);
    EXPECT_TRUE((std::abs(p.x - 2.5) < 1e-12 || std::abs(p.x - 3) < 1e-12) &&
                (std::abs(p.y - 2.5) < 1e-12 || std::abs(p.y - 3) < 1e-12))
        << p.x << " " << p.y;
  }
  // The ceiling: the panel's outline in its plane, facing down like it.
  ASSERT_EQ(footprints[1].meshed.size(), 1u);
  EXPECT_NEAR(polygonArea(footprints[1].meshed[0]), 0.36, 1e-12);
  EXPECT_LT(newellNormal(footprints[1].meshed[0]).z, 0);
  for (const Vec3d& p : footprints[1].meshed[0])
    EXPECT_NEAR(p.z, 3, 1e-12);
  EXPECT_TRUE(footprints[1].dark.empty());
  // The post's foot is too narrow to mesh, and dark: the shelf closes it.
  ASSERT_EQ(footprints[0].dark.size(), 1u);
  EXPECT_NEAR(polygonArea(footprints[0].dark[0]), 0.0036, 1e-12);
  // Without the shelf (open above) it is neither.
  auto open = furnishedRoom(0.05);
  open.resize(open.size() - 2);
  EXPECT_TRUE(elementFootprints(open, 1.0)[0].dark.empty());
  // The shelf's underside over the post is dark too: the post is a tube
  // closed by the floor at its other end.
  EXPECT_EQ(footprints.back().dark.size(), 1u);
  // Nothing else anywhere.
  for (std::size_t s = 2; s + 1 < room.size(); ++s)
    EXPECT_TRUE(footprints[s].meshed.empty() && footprints[s].dark.empty()) << s;
  // A panel hung lower than a quarter of its width, or than half an element,
  // casts no sharp shadow: not a footprint.
  EXPECT_TRUE(elementFootprints(furnishedRoom(0.2), 1.0)[1].meshed.empty());
  EXPECT_TRUE(elementFootprints(furnishedRoom(0.05), 0.08)[1].meshed.empty());
  // The mesh: the region less the footprints, and each footprint, cover
  // the surface; no element crosses a footprint's edge.
  const ElementMesh mesh = buildElementMesh(room, 1.0);
  EXPECT_EQ(mesh.footprints[0], 1);
  EXPECT_EQ(mesh.footprints[1], 1);
  for (std::size_t s : {0u, 1u}) {
    double area = 0, inside = 0;
    for (const RadiosityElement& e : mesh.elementsOf(s)) {
      area += e.area;
      const Vec3d& c = e.centroid;
      const bool in = s == 0 ? (c.x > 2.5 && c.x < 3 && c.y > 2.5 && c.y < 3)
                             : (c.x > 1.7 && c.x < 2.3 && c.y > 1.7 && c.y < 2.3);
      if (in) inside += e.area;
    }
    EXPECT_NEAR(area, 16, 1e-9);
    EXPECT_NEAR(inside, s == 0 ? 0.25 : 0.36, 1e-9) << s;
  }
}

// A long, thin ceiling with many hung panels (the corridor's: 40 x 2.5 m,
// 20 luminaires 5 cm under it): as holes, the panels' footprints made ear
// clipping's slivers bisect into 17,054 elements at 1 m. The ceiling is
// then cut into slabs between the panels, each meshed with its panel's
// footprint as a hole: about as many elements as the area needs, and the
// footprints still meshed apart.
TEST(ElementFootprints, ALongCeilingIsCutIntoSlabsBetweenItsPanels) {
  std::vector<RadiositySurface> corridor = {
      {quad({0, 0, 3}, {0, 2.5, 0}, {40, 0, 0}), {}, grey(0.7), {}}};  // facing down
  for (int i = 0; i < 20; ++i)
    corridor.push_back(
        {quad({0.7 + 2 * i, 1.1, 2.95}, {0, 0.3, 0}, {0.6, 0, 0}), {}, {}, grey(100)});
  ASSERT_EQ(elementFootprints(corridor, 1.0)[0].meshed.size(), 20u);
  const ElementMesh mesh = buildElementMesh(corridor, 1.0);
  EXPECT_EQ(mesh.footprints[0], 20);
  double area = 0, inside = 0;
  for (const RadiosityElement& e : mesh.elementsOf(0)) {
    area += e.area;
    const double x = std::fmod(e.centroid.x - 0.7, 2.0);
    if (x > 0 && x < 0.6 && e.centroid.y > 1.1 && e.centroid.y < 1.4) inside += e.area;
  }
  EXPECT_NEAR(area, 100, 1e-9);
  EXPECT_NEAR(inside, 20 * 0.18, 1e-9);
  const double fewest = 100 / (std::sqrt(3.0) / 4);
  EXPECT_LE(static_cast<double>(mesh.elementsOf(0).size()), 16 * fewest);
}

// Nothing can reach the floor inside the foot of a box that stands on it:
// the reflected light there is exactly zero (the oracle). Before the
// footprints, the foot's elements shared vertices with the lit floor
// around it and the vertex averages carried light in (the Cornell box's
// floor had up to 0.17 W/m^2 under its blocks).
TEST(ElementFootprints, NoReflectedLightUnderABox) {
  const auto room = furnishedRoom(0.05);
  RadiosityOptions options;
  options.elementSize = 0.7;
  options.tolerance = 1e-2;
  const IndirectSolution s = solveIndirect(room, options);
  const IndirectField& floor = s.fields[0];
  for (double x : {2.51, 2.6, 2.75, 2.99})
    for (double y : {2.51, 2.75, 2.99})
      EXPECT_EQ(floor.at({x, y, 0}), 0) << x << " " << y;
  EXPECT_GT(floor.at({2.4, 2.75, 0}), 0);
  // Inside the post's foot too (dark, not meshed), and lit beside it.
  for (double x : {3.301, 3.33, 3.359})
    EXPECT_EQ(floor.at({x, 0.63, 0}), 0) << x;
  EXPECT_GT(floor.at({3.25, 0.63, 0}), 0);
}

// The ceiling above a panel hung 5 cm under it sees only the grazing light
// through the gap: the path tracer's reflected light there is a few percent
// of the open ceiling's. With the panel's footprint meshed on its own, the
// field follows it (at 1 m elements, like the office); before, the
// footprint's vertices were averaged with the lit ceiling around it and
// the field was as bright above the panel as beside it.
TEST(ElementFootprints, CeilingAboveAHangingPanelIsDarkAsThePathTracerSays) {
  const auto room = furnishedRoom(0.05);
  RadiosityOptions options;
  options.elementSize = 1.0;
  options.tolerance = 1e-3;
  const IndirectSolution s = solveIndirect(room, options);
  std::vector<PathSurface> surfaces;
  std::vector<PathEmitter> emitters;
  for (const RadiositySurface& r : room) {
    surfaces.push_back({r.outer, r.reflectance});
    if (r.isEmitter())
      emitters.push_back(
          {PolygonEmitter::fromVertices(r.outer, luminance(r.radiance)), r.radiance});
  }
  const PathTracer tracer(emitters, surfaces);
  const std::vector<Vec3d> points = {{2, 2, 3}, {2.1, 1.9, 3}, {3.2, 3.2, 3}, {0.8, 2.5, 3}};
  const std::vector<Vec3d> down = {{0, 0, -1}};
  const std::vector<PathEstimate> ref = tracer.irradiance(points, down, {16384, 1});
  const double open = 0.5 * (ref[2].indirect.luminance + ref[3].indirect.luminance);
  ASSERT_LT(ref[0].indirect.luminance, 0.1 * open);  // the scene is what it should be
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double field = s.fields[1].at(points[i]);
    // Within 10% of the open ceiling's level (the elements are 1 m; today
    // about 3% above the panel, 3% and 2% beside it).
    EXPECT_NEAR(field, ref[i].indirect.luminance, 0.1 * open + 4 * ref[i].indirect.luminanceError)
        << i;
  }
}

}  // namespace
}  // namespace isolux
