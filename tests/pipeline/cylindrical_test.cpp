// The cylindrical irradiance (pipeline/occlusion.h) against closed forms and
// an independent integral over the emitter's area.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "core/quadrature.h"
#include "io/scene.h"
#include "pipeline/occlusion.h"

namespace isolux {
namespace {

std::string scenePath(const char* name) {
  const char* source = std::getenv("ISOLUX_SOURCE_DIR");
  return std::string(source ? source : ".") + "/data/scenes/" + name;
}

// Under the middle of a disc of radiance L facing down, with the vertical
// axis: (L / pi) times the integral of sin(theta) over the disc's cone,
// L (alpha - sin(alpha) cos(alpha)) for the cone's half-angle alpha.
TEST(CylindricalIrradiance, UnderADiscIsTheClosedForm) {
  const Scene scene = readScene(scenePath("disc_lamp.json"));  // r 0.3 at height 2, L 500
  const double alpha = std::atan(0.3 / 2.0);
  const double exact = 500 * (alpha - std::sin(alpha) * std::cos(alpha));
  const std::vector<Vec3d> points{{0, 0, 0}}, axes{{0, 0, 1}};
  for (const bool unoccluded : {true, false}) {
    const CylindricalIrradiance e = cylindricalIrradiance(scene, points, axes, unoccluded)[0];
    EXPECT_NEAR(e.value, exact, 1e-12 * exact);
    EXPECT_LT(e.estimatedError, 1e-12 * exact);
  }
}

// Off the axis of a square lamp: the same mean by another road, the
// integral over the lamp's area of L sin(theta) cos(theta_e) / (pi r^2),
// theta from the cylinder's axis. sin(theta) has a cusp where the axis
// meets the lamp's plane: the lamp is cut there into rectangles, each
// integrated with a 64 x 64 Gauss-Legendre rule. With `facing` (unit,
// across the axis), the semi-cylinder's: each direction w of the lamp
// lights the planes of the half turn by the mean over phi in [-pi/2, pi/2]
// of max(0, n(phi) . w) = (|w across the axis| + w . facing) / pi, so the
// integrand is L (sin(theta) + cos of w to facing) cos(theta_e) / (pi r^2).
double areaIntegral(const Vec3d& p, const Vec3d& axis,
                    const std::optional<Vec3d>& facing = std::nullopt) {
  const GaussLegendreRule rule = gaussLegendre(64);
  const double t = (2.5 - p.z) / axis.z;  // the axis meets the lamp's plane at p + t axis
  std::vector<double> xs{-0.5, 0.5}, ys{-0.5, 0.5};
  const double cx = p.x + t * axis.x, cy = p.y + t * axis.y;
  if (cx > -0.5 && cx < 0.5) xs.insert(xs.begin() + 1, cx);
  if (cy > -0.5 && cy < 0.5) ys.insert(ys.begin() + 1, cy);
  double sum = 0;
  for (std::size_t a = 0; a + 1 < xs.size(); ++a)
    for (std::size_t b = 0; b + 1 < ys.size(); ++b) {
      const double hx = 0.5 * (xs[a + 1] - xs[a]), hy = 0.5 * (ys[b + 1] - ys[b]);
      for (std::size_t i = 0; i < rule.nodes.size(); ++i)
        for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
          const Vec3d q{xs[a] + hx * (rule.nodes[i] + 1), ys[b] + hy * (rule.nodes[j] + 1), 2.5};
          const Vec3d d = q - p;
          const double r = length(d);
          const double cosAxis = dot(d, axis) / r;
          const double sinAxis = std::sqrt(std::max(0.0, 1 - cosAxis * cosAxis));
          const double across = facing ? sinAxis + dot(d, *facing) / r : sinAxis;
          const double cosEmitter = d.z / r;  // the lamp faces down
          sum += rule.weights[i] * rule.weights[j] * hx * hy * across * cosEmitter / (r * r);
        }
    }
  return 100 * sum / std::numbers::pi;  // L = 100
}

TEST(CylindricalIrradiance, OffTheAxisIsTheAreaIntegral) {
  const Scene scene = readScene(scenePath("square_lamp.json"));
  const std::vector<Vec3d> points{{1.5, 0.3, 1.2}, {0.2, -0.1, 0.8}, {-1.9, 1.7, 0.0}};
  const std::vector<Vec3d> axes(points.size(), {0, 0, 1});
  const std::vector<CylindricalIrradiance> e = cylindricalIrradiance(scene, points, axes, true);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double exact = areaIntegral(points[i], axes[i]);
    EXPECT_NEAR(e[i].value, exact, 1e-6 * exact) << i;
    // The estimate bounds the error it claims to (a margin of 10 for the
    // coarse rule's share).
    EXPECT_LE(std::abs(e[i].value - exact), 10 * e[i].estimatedError + 1e-12 * exact) << i;
    EXPECT_LT(e[i].estimatedError, 1e-5 * exact) << i;
  }
  // A tilted axis: the same identity holds about any axis.
  const Vec3d tilted = normalize(Vec3d{1, 0, 2});
  const std::vector<Vec3d> one{{1.5, 0.3, 1.2}}, axis{tilted};
  EXPECT_NEAR(cylindricalIrradiance(scene, one, axis, true)[0].value, areaIntegral(one[0], tilted),
              1e-6 * areaIntegral(one[0], tilted));
}

// A box between the lamp and the point darkens the cylinder by exactly the
// light it stops on each plane.
TEST(CylindricalIrradiance, VisibilityIsEachPlanesOwn) {
  const Scene scene = readScene(scenePath("occluded_box.json"));
  const std::vector<Vec3d> points{{0, 0, 0.3}}, axes{{0, 0, 1}};
  const double shadowed = cylindricalIrradiance(scene, points, axes, false)[0].value;
  const double open = cylindricalIrradiance(scene, points, axes, true)[0].value;
  EXPECT_LT(shadowed, 1e-12 * open);  // the box top hides the whole lamp from below
  EXPECT_GT(open, 0);
}

// Semi-cylindrical: under a disc on its axis every plane of the half turn
// gets the same light, so E_sc is that of any vertical plane, and E_z too.
TEST(SemiCylindricalIrradiance, UnderADiscEqualsTheCylinder) {
  const Scene scene = readScene(scenePath("disc_lamp.json"));
  const std::vector<Vec3d> points{{0, 0, 0}}, axes{{0, 0, 1}};
  const double cylinder = cylindricalIrradiance(scene, points, axes, true)[0].value;
  for (const Vec3d& facing : {Vec3d{1, 0, 0}, Vec3d{0.3, -2, 5}}) {
    const CylindricalIrradiance e = semiCylindricalIrradiance(scene, points, axes, facing, true)[0];
    EXPECT_NEAR(e.value, cylinder, 1e-12 * cylinder);
    EXPECT_LT(e.estimatedError, 1e-12 * cylinder);
  }
}

TEST(SemiCylindricalIrradiance, OffTheAxisIsTheAreaIntegral) {
  const Scene scene = readScene(scenePath("square_lamp.json"));
  const std::vector<Vec3d> points{{1.5, 0.3, 1.2}, {0.2, -0.1, 0.8}, {-1.9, 1.7, 0.0}};
  const std::vector<Vec3d> axes(points.size(), {0, 0, 1});
  // Towards the lamp, away from it, and across.
  for (const Vec3d& facing : {Vec3d{-1, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0.6, 0.8, 0.25}}) {
    const std::vector<CylindricalIrradiance> e =
        semiCylindricalIrradiance(scene, points, axes, facing, true);
    const Vec3d across = normalize(Vec3d{facing.x, facing.y, 0});
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double exact = areaIntegral(points[i], axes[i], across);
      const double scale = areaIntegral(points[i], axes[i]);  // E_z: E_sc may be ~0 facing away
      EXPECT_NEAR(e[i].value, exact, 1e-6 * scale) << i;
      EXPECT_LE(std::abs(e[i].value - exact), 10 * e[i].estimatedError + 1e-12 * scale) << i;
    }
  }
  // Facing the lamp and away from it, the two halves make the whole
  // cylinder: E_sc(f) + E_sc(-f) = 2 E_z.
  const std::vector<Vec3d> one{{1.5, 0.3, 1.2}}, axis{{0, 0, 1}};
  const double towards = semiCylindricalIrradiance(scene, one, axis, {-1, 0, 0}, true)[0].value;
  const double away = semiCylindricalIrradiance(scene, one, axis, {1, 0, 0}, true)[0].value;
  const double cylinder = cylindricalIrradiance(scene, one, axis, true)[0].value;
  EXPECT_NEAR(towards + away, 2 * cylinder, 1e-6 * cylinder);
  EXPECT_GT(towards, 3 * away);
}

TEST(SemiCylindricalIrradiance, AFacingAlongTheAxisHasNoDirection) {
  EXPECT_FALSE(semiCylinderFacing({0, 0, 1}, {0, 0, -3}));
  EXPECT_FALSE(semiCylinderFacing({0, 0, 1}, {1e-9, 0, 1}));
  const std::optional<Vec3d> f = semiCylinderFacing({0, 0, 1}, {3, 0, 4});
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->x, 1, 1e-15);
  EXPECT_NEAR(f->z, 0, 1e-15);
}

}  // namespace
}  // namespace isolux
