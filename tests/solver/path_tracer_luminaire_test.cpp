// The path tracer's luminaires (solver/path_tracer.h) against oracles: its
// direct light, unoccluded, against the bounded kernel (sampling/
// luminaire.h) within 4 standard errors at near points for type B and C
// tables, rectangles, discs and points; a point light's hard shadow; and
// the closed cube lit by an isotropic point source, whose average reflected
// irradiance is rho Phi / (S (1 - rho)).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "sampling/luminaire.h"
#include "solver/path_tracer.h"
#include "tests/solver/radiosity_scenes.h"
#include "tests/support/photometry_tables.h"

namespace isolux {
namespace {

using testing::angleRange;
using testing::asymmetricTable;
using testing::distributionOf;
using testing::downlightTable;
using testing::floodlightTable;
using testing::kDeg;
using testing::kPi;
using testing::tabulate;

// I0 in every direction.
CandelaTable isotropicTable(double i0) {
  return tabulate(PhotometricType::kC, {0}, {0, 90, 180}, [=](double, double) { return i0; });
}

Vec3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return normalize(Vec3d{g(rng), g(rng), g(rng)});
}

// Next to the opening (0.2 to 1.5 of its length from its centre, in front
// or behind it), no surfaces: the tracer's direct part is the kernel's
// unoccluded value within 4 of its standard errors (plus the kernel's own
// bound, 2%); a point opening has no noise and is the point model.
TEST(PathTracerLuminaires, DirectLightAgreesWithTheKernel) {
  struct Case {
    const char* name;
    CandelaTable table;
    LuminousOpening opening;
  };
  const Case cases[] = {
      {"type C rectangle", asymmetricTable(), {LuminousOpening::Shape::kRectangle, 0.6, 0.3}},
      {"type C disc", asymmetricTable(), {LuminousOpening::Shape::kDisc, 0.4, 0}},
      {"downlight disc", downlightTable(), {LuminousOpening::Shape::kDisc, 0.2, 0}},
      {"type B rectangle", floodlightTable(), {LuminousOpening::Shape::kRectangle, 0.5, 0.4}},
      {"type B disc", floodlightTable(), {LuminousOpening::Shape::kDisc, 0.3, 0}},
      {"type C point", asymmetricTable(), {LuminousOpening::Shape::kPoint, 0, 0}},
      {"type B point", floodlightTable(), {LuminousOpening::Shape::kPoint, 0, 0}},
  };
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const LuminaireEmitter luminaire{
        distributionOf(c.table),
        luminaireFrame({0.3, -0.2, 2.5}, normalize(Vec3d{0.2, -0.1, -1}), 35), c.opening, 0.8};
    const double size = c.opening.shape == LuminousOpening::Shape::kPoint ? 0.5 : c.opening.length;
    std::vector<Vec3d> points, normals;
    for (int k = 0; k < 10; ++k) {
      // Every other point within 42 degrees of the aim (in a downlight's beam).
      Vec3d d = randomUnit(rng);
      if (k % 2 == 0) d = normalize(d - 1.5 * luminaire.frame.w);
      points.push_back(luminaire.frame.origin + (0.2 + 1.3 * unit(rng)) * size * d);
      Vec3d n = randomUnit(rng);
      if (dot(n, -1.0 * d) < 0) n = -1.0 * n;
      normals.push_back(n);
    }
    PathTracerSettings settings{40000, 3};
    settings.maxBounces = 0;
    const PathTracer tracer({}, {}, {luminaire});
    const std::vector<PathEstimate> e = tracer.irradiance(points, normals, settings);
    // Points whose estimate is within 5% (the comparison has power), or
    // that nothing lights (out of the beam, behind a table without upward
    // light), where the estimate must be exactly 0.
    int precise = 0, lit = 0;
    double worst = 0;  // the largest |traced - kernel| / SE
    for (std::size_t i = 0; i < points.size(); ++i) {
      SCOPED_TRACE(i);
      const LuminaireIrradiance exact =
          luminaireIrradiance(luminaire, points[i], normals[i], {2e-2, 2000000, 1e-9, false});
      ASSERT_TRUE(exact.converged);
      const PathPart& direct = e[i].direct;
      lit += exact.value > 0;
      EXPECT_EQ(direct.value.r, direct.luminance);  // grey
      EXPECT_EQ(direct.value.b, direct.luminance);
      EXPECT_EQ(e[i].indirect.luminance, 0);
      if (c.opening.shape == LuminousOpening::Shape::kPoint) {
        EXPECT_NEAR(direct.luminance, exact.value, 1e-12 * exact.value);
        EXPECT_EQ(direct.luminanceError, 0);
        ++precise;
        continue;
      }
      EXPECT_LE(std::abs(direct.luminance - exact.value),
                4 * direct.luminanceError + (exact.upper - exact.lower))
          << direct.luminance << " +- " << direct.luminanceError << ", kernel " << exact.value;
      if (direct.luminanceError > 0)
        worst = std::max(worst, std::abs(direct.luminance - exact.value) / direct.luminanceError);
      precise +=
          direct.luminanceError < 0.05 * exact.value || (exact.upper == 0 && direct.luminance == 0);
    }
    EXPECT_GE(precise, 8);
    EXPECT_GE(lit, 3);
    std::cout << "[ info ] " << c.name << ": largest |traced - kernel| " << worst << " SE\n";
  }
}

// A point light above a square plate: points under the plate's middle are
// in its hard shadow (nothing), points clear of it have the point model's
// light, from the plate's front or back.
TEST(PathTracerLuminaires, APointLightCastsAHardShadow) {
  const LuminaireEmitter light{distributionOf(isotropicTable(500)),
                               luminaireFrame({0, 0, 2}, {0, 0, -1}, 0),
                               {LuminousOpening::Shape::kPoint, 0, 0},
                               1};
  const std::vector<PathSurface> plate = {
      {{{-0.5, -0.5, 1}, {0.5, -0.5, 1}, {0.5, 0.5, 1}, {-0.5, 0.5, 1}}, grey(0)}};
  const PathTracer tracer({}, plate, {light});
  const std::vector<Vec3d> points = {{0, 0, 0}, {0.9, -0.9, 0}, {2, 0, 0}, {3, 1, 0}};
  const std::vector<Vec3d> up = {{0, 0, 1}};
  PathTracerSettings settings{16, 1};
  settings.maxBounces = 0;
  const std::vector<PathEstimate> e = tracer.irradiance(points, up, settings);
  EXPECT_EQ(e[0].direct.luminance, 0);
  EXPECT_EQ(e[1].direct.luminance, 0);  // the plate's shadow spans [-1, 1]^2 at z = 0
  for (std::size_t i = 2; i < points.size(); ++i)
    EXPECT_NEAR(e[i].direct.luminance, pointModelIrradiance(light, points[i], up[0]),
                1e-12 * e[i].direct.luminance);
}

// An isotropic point source of flux Phi at the centre of a closed cube (area
// S) of reflectance rho: the flux arriving is Phi / (1 - rho), of which
// rho Phi / (1 - rho) has been reflected, so the area average of the
// reflected (indirect) irradiance is rho Phi / (S (1 - rho)). Points
// uniform over the faces each give an independent unbiased estimate of that
// average; their mean is compared within 4 of its standard errors, which
// are small enough that the agreement is to 0.5%.
TEST(PathTracerLuminaires, PointSourceInAClosedCubeReflectsRhoPhiOverSOneMinusRho) {
  const double side = 2, i0 = 100, phi = 4 * kPi * i0, area = 6 * side * side;
  const LuminaireEmitter source{distributionOf(isotropicTable(i0)),
                                luminaireFrame({1, 1, 1}, {0, 0, -1}, 0),
                                {LuminousOpening::Shape::kPoint, 0, 0},
                                1};
  for (double rho : {0.05, 0.3, 0.6, 0.95}) {
    SCOPED_TRACE(rho);
    const std::vector<RadiositySurface> box = test::closedBox(side, side, side, grey(rho), {});
    std::vector<PathSurface> surfaces;
    for (const RadiositySurface& s : box)
      surfaces.push_back({s.outer, s.reflectance});
    const PathTracer tracer({}, surfaces, {source});
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> unit(0, 1);
    // Many points at low reflectance (where the spread of the reflected
    // light over the faces dominates the error), long paths at high.
    const int count = rho < 0.9 ? 40000 : 3000;
    std::vector<Vec3d> points, normals;
    for (int k = 0; k < count; ++k) {
      const std::vector<Vec3d>& q = box[static_cast<std::size_t>(k % 6)].outer;
      const double u = unit(rng), v = unit(rng);
      points.push_back(q[0] + u * (q[1] - q[0]) + v * (q[3] - q[0]));
      normals.push_back(normalize(cross(q[1] - q[0], q[3] - q[0])));
    }
    // The roulette starts once the throughput is below 5%: long paths at
    // high reflectance, but no variance from paths cut early.
    PathTracerSettings settings{rho < 0.9 ? 16u : 64u, 5};
    settings.rouletteAfter = std::max(3, int(std::ceil(std::log(0.05) / std::log(rho))));
    const std::vector<PathEstimate> e = tracer.irradiance(points, normals, settings);
    double sum = 0, squares = 0;
    for (const PathEstimate& p : e)
      sum += p.indirect.luminance;
    const double n = static_cast<double>(e.size()), mean = sum / n;
    for (const PathEstimate& p : e)
      squares += (p.indirect.luminance - mean) * (p.indirect.luminance - mean);
    const double error = std::sqrt(squares / (n - 1) / n);
    const double expected = rho * phi / (area * (1 - rho));
    std::cout << "[ info ] rho " << rho << ": " << mean / expected - 1 << " relative, "
              << error / expected << " relative SE\n";
    EXPECT_LT(std::abs(mean - expected), 4 * error) << mean << " +- " << error;
    EXPECT_LT(4 * error, 0.005 * expected);
  }
}

}  // namespace
}  // namespace isolux
