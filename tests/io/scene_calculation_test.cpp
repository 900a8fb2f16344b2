// Calculation surfaces in scene files (format 2): plan polygons on a plane
// of a height and normal, 3D polygons as given, facing their normal, the
// spacing; every mistake refused with the file and the surface named.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/polygon.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "tests/support/test_support.h"

namespace isolux {
namespace {

constexpr const char* kFile = "scene.json";
const std::string kLamp =
    R"({"name": "lamp", "vertices": [[0,0,2],[0,1,2],[1,1,2],[1,0,2]], "emission": 1})";

std::string withSurfaces(const std::string& calculation) {
  return R"({"isolux": 2, "surfaces": [)" + kLamp + R"(], "calculation_surfaces": [)" +
         calculation + "]}";
}

void expectRejected(const std::string& calculation, const std::string& place,
                    const std::string& fragment) {
  SCOPED_TRACE(calculation);
  testing::expectInputError([&] { parseScene(withSurfaces(calculation), kFile); }, kFile, place,
                            fragment);
}

const std::string kDesk = "calculation surface 'desk' (calculation_surfaces[0])";

TEST(SceneCalculation, PlanPolygonOnAHorizontalPlaneFacingUp) {
  // Given clockwise in plan: turned to face the default normal, up.
  const Scene s = parseScene(
      withSurfaces(R"({"name": "desk", "polygon": [[0,0],[0,2],[3,2],[3,0]], "height": 0.8})"),
      kFile);
  ASSERT_EQ(s.calculationSurfaces.size(), 1u);
  const CalculationSurface& c = s.calculationSurfaces[0];
  EXPECT_EQ(c.name, "desk");
  EXPECT_EQ(c.place, kDesk);
  EXPECT_FALSE(c.spacing);
  ASSERT_EQ(c.polygon.size(), 4u);
  for (const Vec3d& p : c.polygon)
    EXPECT_EQ(p.z, 0.8);
  EXPECT_GT(newellNormal(c.polygon).z, 0);
  EXPECT_DOUBLE_EQ(polygonArea(c.polygon), 6);
  // Not a surface of the scene: it blocks nothing.
  EXPECT_EQ(s.surfaces.size(), 1u);
  const std::vector<Receiver> r = calculationReceivers(s);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].blocks);
  EXPECT_EQ(r[0].id, 1);  // after the scene's surfaces
  EXPECT_TRUE(r[0].faces.empty());
}

TEST(SceneCalculation, TiltedPlanAndThreeDimensionalPolygons) {
  // A plane through (0, 0, 1) with normal (0, -1, 1) / sqrt 2: z = 1 + y.
  const Scene s =
      parseScene(withSurfaces(R"({"name": "ramp", "polygon": [[0,0],[1,0],[1,1],[0,1]], "height": 1,
                       "normal": [0, -1, 1], "spacing": 0.25},
                      {"name": "wall", "polygon": [[0,0,0],[0,0,2],[4,0,2],[4,0,0]],
                       "normal": [0, 1, 0], "spacing": null})"),
                 kFile);
  ASSERT_EQ(s.calculationSurfaces.size(), 2u);
  const CalculationSurface& ramp = s.calculationSurfaces[0];
  for (const Vec3d& p : ramp.polygon)
    EXPECT_NEAR(p.z, 1 + p.y, 1e-15);
  EXPECT_EQ(ramp.spacing, 0.25);
  EXPECT_GT(dot(newellNormal(ramp.polygon), ramp.normal), 0);
  const CalculationSurface& wall = s.calculationSurfaces[1];
  EXPECT_FALSE(wall.spacing);
  EXPECT_NEAR(normalize(newellNormal(wall.polygon)).y, 1, 1e-15);
}

TEST(SceneCalculation, MistakesNameTheSurface) {
  // Non-planar, degenerate, too few points.
  expectRejected(R"({"name": "desk", "polygon": [[0,0,0],[1,0,0],[1,1,0.5],[0,1,0]]})", kDesk,
                 "not planar");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,1],[2,2]], "height": 1})", kDesk,
                 "polygon");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,1]], "height": 1})", kDesk,
                 "at least 3 points");
  // Heights and normals.
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]]})", kDesk, "needs \"height\"");
  expectRejected(R"({"name": "desk", "polygon": [[0,0,0],[1,0,0],[1,1,0]], "height": 1})", kDesk,
                 "height applies only");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 1,
                     "normal": [1, 0, 0]})",
                 kDesk, "vertical");
  expectRejected(R"({"name": "desk", "polygon": [[0,0,0],[1,0,0],[1,1,0]], "normal": [0,1,0]})",
                 kDesk, "not perpendicular");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 1,
                     "normal": [0,0,0]})",
                 kDesk, "must not be zero");
  // Points, spacing, keys, names.
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0,0],[1,1]], "height": 1})", kDesk,
                 "polygon[1] must be a point of 2 numbers");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,"a"],[1,1]], "height": 1})", kDesk,
                 "polygon[1][1]");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 1,
                     "spacing": 0})",
                 kDesk, "spacing must be positive");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[100,0],[100,100]], "height": 1,
                     "spacing": 0.001})",
                 kDesk, "grid cells");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 1, "hieght": 2})",
                 kDesk, "hieght");
  expectRejected(R"({"polygon": [[0,0],[1,0],[1,1]], "height": 1})", "calculation_surfaces[0]",
                 "name");
  expectRejected(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 1},
                    {"name": "desk", "polygon": [[0,0],[1,0],[1,1]], "height": 2})",
                 "calculation surface 'desk' (calculation_surfaces[1])", "duplicate name");
}

TEST(SceneCalculation, RequirementsAreReadAndCheckedAtTheirKey) {
  const std::string desk = R"({"name": "desk", "polygon": [[0,0],[0,2],[3,2],[3,0]], )"
                           R"("height": 0.8, "requirements": )";
  const Scene s = parseScene(withSurfaces(desk + R"({"E_avg": 500, "U0": 0.6}})"), kFile);
  ASSERT_TRUE(s.calculationSurfaces[0].requirements);
  const CalculationRequirements& r = *s.calculationSurfaces[0].requirements;
  EXPECT_EQ(r.averageAtLeast, 500);
  EXPECT_EQ(r.uniformityAtLeast, 0.6);
  EXPECT_FALSE(r.minimumAtLeast);
  EXPECT_EQ(parseScene(withSurfaces(desk + R"({"E_min": 1e-3}})"), kFile)
                .calculationSurfaces[0]
                .requirements->minimumAtLeast,
            1e-3);
  EXPECT_FALSE(parseScene(withSurfaces(R"({"name": "desk", "polygon": [[0,0],[0,2],[3,2]], )"
                                       R"("height": 0.8})"),
                          kFile)
                   .calculationSurfaces[0]
                   .requirements);
  expectRejected(desk + R"({"E_avg": 0}})", kDesk, "requirements.E_avg must be positive");
  expectRejected(desk + R"({"E_min": -5}})", kDesk, "requirements.E_min must be positive");
  expectRejected(desk + R"({"U0": 1.5}})", kDesk, "requirements.U0 must be in (0, 1]");
  expectRejected(desk + R"({"U0": 0}})", kDesk, "requirements.U0 must be in (0, 1]");
  expectRejected(desk + R"({"UGR": 19}})", kDesk, "unknown key \"requirements.UGR\"");
  expectRejected(desk + R"({}})", kDesk, "at least one of E_avg, E_min, U0");
  expectRejected(desk + R"(500})", kDesk, "requirements must be a JSON object");
  expectRejected(desk + R"({"E_avg": "500"}})", kDesk, "requirements.E_avg must be a number");
}

TEST(SceneCalculation, NaNIsNotJsonAndVersionOneRefusesTheKey) {
  // JSON has no NaN: the parser stops at its line and column.
  try {
    parseScene(withSurfaces(R"({"name": "desk", "polygon": [[0,0],[1,0],[1,1]],
                                "height": NaN})"),
               kFile);
    ADD_FAILURE() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kFile);
    EXPECT_EQ(e.where().rfind("line 2, column ", 0), 0u) << e.what();
  }
  testing::expectInputError(
      [&] { parseScene(R"({"isolux": 1, "surfaces": [], "calculation_surfaces": []})", kFile); },
      kFile, "top level", "needs \"isolux\": 2");
}

}  // namespace
}  // namespace isolux
