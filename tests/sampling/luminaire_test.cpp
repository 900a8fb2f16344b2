// The light of tabulated luminaires (sampling/luminaire.h) against oracles:
// a Lambertian table against the uniform polygon and disc emitters, the
// point model far away, Monte Carlo over the opening near it, reduced
// against full tables, and rotations; the inverse-square factor against
// quadrature.
#include "sampling/luminaire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "core/quadrature.h"
#include "sampling/inverse_square_factor.h"
#include "sampling/irradiance.h"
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

// I0 cos gamma below the opening, nothing above, on a fine rotational grid
// (the bilinear interpolant is within h^2/6 of the cosine, relative).
std::shared_ptr<const PhotometricDistribution> lambertian(double i0, double stepDegrees) {
  return distributionOf(tabulate(PhotometricType::kC, {0}, angleRange(0, 90, stepDegrees),
                                 [=](double, double g) { return i0 * std::cos(g * kDeg); }));
}

LuminaireEmitter luminaireOf(std::shared_ptr<const PhotometricDistribution> d,
                             LuminousOpening opening, const Vec3d& position = {0.3, -0.2, 2.5},
                             const Vec3d& aim = {0, 0, -1}, double spin = 0) {
  return {std::move(d), luminaireFrame(position, aim, spin), opening, 1};
}

const LuminousOpening kRectangle{LuminousOpening::Shape::kRectangle, 0.6, 0.3};
const LuminousOpening kDisc{LuminousOpening::Shape::kDisc, 0.4, 0};

Vec3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return normalize(Vec3d{g(rng), g(rng), g(rng)});
}

// The opening's corners in the world (rectangles), counter-clockwise seen
// from the front (below the luminaire).
std::vector<Vec3d> worldRectangle(const LuminaireEmitter& l) {
  const double a = 0.5 * l.opening.length, b = 0.5 * l.opening.width;
  std::vector<Vec3d> out;
  for (const auto& [u, v] : {std::pair{-a, -b}, {-a, b}, {a, b}, {a, -b}})
    out.push_back(l.frame.toWorld({u, v, 0}));
  return out;
}

// A point below the luminaire (in front of its opening) at `distance`
// from its centre, and a normal that sees it.
void pointBelow(const LuminaireEmitter& l, std::mt19937_64& rng, double distance, Vec3d& x,
                Vec3d& n) {
  Vec3d d = randomUnit(rng);
  if (dot(d, l.frame.w) > -0.05) d = d - (dot(d, l.frame.w) + 0.5) * l.frame.w;
  x = l.frame.origin + distance * normalize(d);
  n = randomUnit(rng);
  if (dot(n, l.frame.origin - x) < 0) n = -1.0 * n;
}

TEST(InverseSquareFactor, MatchesGaussQuadrature) {
  std::mt19937_64 rng(7);
  const std::vector<Vec3d> square{{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
  const GaussLegendreRule rule = gaussLegendre(64);
  for (int trial = 0; trial < 40; ++trial) {
    Vec3d x = 2.0 * randomUnit(rng);
    if (trial % 8 == 0) x.z = 0, x.x = 1.5;  // in the plane, outside
    const Vec3d n = randomUnit(rng);
    // 4 x 4 panels of the 64-point rule: the integrand is smooth this far out.
    double sum = 0;
    for (int pu = 0; pu < 4; ++pu)
      for (int pv = 0; pv < 4; ++pv)
        for (std::size_t i = 0; i < rule.nodes.size(); ++i)
          for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
            const Vec3d y{-0.5 + 0.25 * (pu + 0.5 + 0.5 * rule.nodes[i]),
                          -0.5 + 0.25 * (pv + 0.5 + 0.5 * rule.nodes[j]), 0};
            const Vec3d r = y - x;
            const double c = dot(n, r);
            // The horizon makes a kink; only points wholly above or below it
            // are compared.
            sum += rule.weights[i] * rule.weights[j] * 0.125 * 0.125 *
                   (c > 0 ? c / std::pow(lengthSquared(r), 1.5) : 0.0);
          }
    bool crosses = false;
    for (const Vec3d& v : square)
      crosses |= (dot(n, v - x) > 0) != (dot(n, square[0] - x) > 0);
    if (crosses) continue;
    SCOPED_TRACE(trial);
    for (const Vec3d& up : {Vec3d{0, 0, 1}}) {
      const double k = inverseSquareFactor(square, up, x, n);
      EXPECT_NEAR(k, sum, 1e-10 * std::max(1.0, sum));
      // Either orientation of the same polygon.
      const std::vector<Vec3d> reversed(square.rbegin(), square.rend());
      EXPECT_NEAR(inverseSquareFactor(reversed, -1.0 * up, x, n), k, 1e-13);
    }
  }
}

TEST(IntensityRange, IsTheInterpolantsExactRangeOverABox) {
  // Against a dense sampling of the box: every sample within the range,
  // and the range's ends attained (at a corner, a knot or a crossing, all
  // on the sampling's grid when the grid holds them).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  const PhotometricDistribution c(asymmetricTable()), b(floodlightTable());
  for (int trial = 0; trial < 40; ++trial) {
    const PhotometricDistribution& d = trial % 2 ? b : c;
    const bool typeC = d.type() == PhotometricType::kC;
    const double h0 = typeC ? 720 * unit(rng) - 360 : 180 * unit(rng) - 90;
    const double h1 = h0 + (typeC ? 200 : 90 - h0) * unit(rng);
    const double v0 = typeC ? 180 * unit(rng) : 360 * unit(rng) - 180;
    const double v1 = v0 + ((typeC ? 180 : 180) - v0) * unit(rng);
    const IntensityRange range = d.intensityRange(h0, h1, v0, v1);
    double least = 1e300, greatest = 0;
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double value = d.intensity(h0 + (h1 - h0) * i / n, v0 + (v1 - v0) * j / n);
        least = std::min(least, value);
        greatest = std::max(greatest, value);
      }
    SCOPED_TRACE(::testing::Message()
                 << trial << ": " << h0 << " " << h1 << " " << v0 << " " << v1);
    EXPECT_LE(range.least, least * (1 + 1e-12));
    EXPECT_GE(range.greatest, greatest * (1 - 1e-12));
    // Tight: within what the sampling can miss between its points.
    const double slack = 0.05 * d.maxIntensity();
    EXPECT_GE(range.least, least - slack);
    EXPECT_LE(range.greatest, greatest + slack);
  }
}

TEST(Luminaire, LambertianTableIsTheUniformPolygonEmitter) {
  // L = I0 / A: the uniform emitter of sampling/irradiance.h, to 1e-9.
  const double i0 = 1200;
  const auto d = lambertian(i0, 0.0025);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const LuminaireEmitter l =
        luminaireOf(d, kRectangle, {0.3, -0.2, 2.5}, normalize(Vec3d{0.3, -0.2, -1}), 20 * trial);
    Vec3d x, n;
    pointBelow(l, rng, trial < 10 ? 0.1 : (trial < 20 ? 1.0 : 6.0), x, n);
    const std::vector<Vec3d> corners = worldRectangle(l);
    const double expected = i0 / l.opening.area() * polygonFactor(corners, -1.0 * l.frame.w, x, n);
    const LuminaireIrradiance e = luminaireIrradiance(l, x, n, {1e-6, 100000, 0, true});
    SCOPED_TRACE(trial);
    ASSERT_TRUE(e.converged);
    EXPECT_NEAR(e.value, expected, 1e-9 * expected);
    EXPECT_LE(e.lower, expected * (1 + 1e-12));
    EXPECT_GE(e.upper, expected * (1 - 1e-12));
    // The radiance is uniform: the first cell's bound meets the tolerance.
    EXPECT_EQ(e.cells, 1u);
  }
}

TEST(Luminaire, LambertianDiscIsTheUniformDiscEmitter) {
  // The disc's cells lie between polygons, so the bound closes slowly
  // (first order in their angle): 1e-4 here.
  const double i0 = 900;
  const auto d = lambertian(i0, 0.01);
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 6; ++trial) {
    const LuminaireEmitter l = luminaireOf(d, kDisc);
    Vec3d x, n;
    pointBelow(l, rng, trial < 3 ? 0.2 : 2.0, x, n);
    const DiscEmitter disc{l.frame.origin, -1.0 * l.frame.w, 0.2, i0 / l.opening.area()};
    const double expected = irradiance(Emitter(disc), x, n);
    const LuminaireIrradiance e = luminaireIrradiance(l, x, n, {1e-4, 400000, 0, false});
    SCOPED_TRACE(trial);
    ASSERT_TRUE(e.converged);
    EXPECT_LE(e.lower, expected * (1 + 1e-12));
    EXPECT_GE(e.upper, expected * (1 - 1e-12));
    EXPECT_NEAR(e.value, expected, 1e-4 * expected);
  }
}

TEST(Luminaire, FarAwayTheOpeningIsThePointModel) {
  const auto d = distributionOf(asymmetricTable());
  std::mt19937_64 rng(13);
  for (const LuminousOpening& opening : {kRectangle, kDisc}) {
    for (int trial = 0; trial < 20; ++trial) {
      const LuminaireEmitter l =
          luminaireOf(d, opening, {1, 2, 3}, normalize(Vec3d{0.2, 0.1, -1}), 13 * trial);
      const Vec3d direction = randomUnit(rng);
      const Vec3d x = l.frame.origin + 1e4 * opening.length * direction;
      Vec3d n = randomUnit(rng);
      if (dot(n, direction) > 0) n = -1.0 * n;
      const double point = pointModelIrradiance(l, x, n);
      const LuminaireIrradiance near = luminaireIrradiance(l, x, n, {1e-3, 100000, 0, false});
      SCOPED_TRACE(trial);
      EXPECT_FALSE(near.pointModel);
      EXPECT_NEAR(near.value, point, 1e-6 * point);
      // Allowed, the bound chooses the point model there...
      const LuminaireIrradiance far = luminaireIrradiance(l, x, n);
      if (point > 0) {
        EXPECT_TRUE(far.pointModel);
      }
      EXPECT_EQ(far.value, point);
    }
    // ... and not at a tenth of the opening's size.
    const LuminaireEmitter l = luminaireOf(d, opening);
    const Vec3d x = l.frame.origin - 0.1 * opening.length * l.frame.w;
    EXPECT_FALSE(luminaireIrradiance(l, x, l.frame.w).pointModel);
  }
}

// The Monte Carlo estimate of (1/A) integral of I(w) max(0, n.(y - x)) / r^3
// over the opening, from uniform samples on it, and its standard error.
std::pair<double, double> monteCarlo(const LuminaireEmitter& l, const Vec3d& x, const Vec3d& n,
                                     int samples, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double sum = 0, sum2 = 0;
  for (int s = 0; s < samples; ++s) {
    Vec3d local;
    if (l.opening.shape == LuminousOpening::Shape::kDisc) {
      const double rho = 0.5 * l.opening.length * std::sqrt(unit(rng)), phi = 2 * kPi * unit(rng);
      local = {rho * std::cos(phi), rho * std::sin(phi), 0};
    } else {
      local = {(unit(rng) - 0.5) * l.opening.length, (unit(rng) - 0.5) * l.opening.width, 0};
    }
    const Vec3d y = l.frame.toWorld(local);
    const Vec3d r = y - x;
    const double c = dot(n, r);
    double f = 0;
    if (c > 0) {
      const Vec3d w = x - y;
      const Vec3d wl{dot(w, l.frame.u), dot(w, l.frame.v), dot(w, l.frame.w)};
      f = l.scale * l.distribution->intensity(wl) * c / std::pow(lengthSquared(r), 1.5);
    }
    sum += f;
    sum2 += f * f;
  }
  const double mean = sum / samples;
  return {mean, std::sqrt(std::max(0.0, sum2 / samples - mean * mean) / (samples - 1))};
}

TEST(Luminaire, MonteCarloOverTheOpeningAtNearPoints) {
  std::mt19937_64 rng(17);
  const std::shared_ptr<const PhotometricDistribution> tables[] = {
      distributionOf(asymmetricTable()), distributionOf(downlightTable()),
      distributionOf(floodlightTable())};
  int compared = 0;
  for (const auto& d : tables) {
    for (const LuminousOpening& opening : {kRectangle, kDisc}) {
      for (int trial = 0; trial < 8; ++trial) {
        LuminaireEmitter l =
            luminaireOf(d, opening, {0, 0, 2}, normalize(Vec3d{0.1, -0.3, -1}), 40 * trial);
        l.scale = 0.8;
        // Near points: in front, behind (the upward light), and close to
        // the opening's plane.
        const double distance = 0.05 + 0.5 * trial / 8.0;
        Vec3d x = l.frame.origin + distance * randomUnit(rng);
        if (trial == 3) x = l.frame.toWorld({0.5, 0.1, -0.01});
        Vec3d n = randomUnit(rng);
        if (dot(n, l.frame.origin - x) < 0) n = -1.0 * n;
        const LuminaireIrradiance e = luminaireIrradiance(l, x, n, {3e-2, 1000000, 0, true});
        const auto [mean, se] = monteCarlo(l, x, n, 200000, rng);
        SCOPED_TRACE(::testing::Message()
                     << "table " << (&d - tables) << " trial " << trial << " x " << x << " E "
                     << e.value << " MC " << mean << " +- " << se << " cells " << e.cells);
        ASSERT_TRUE(e.converged);
        EXPECT_LE(e.lower, e.value);
        EXPECT_GE(e.upper, e.value);
        // What the bound guarantees, and what the (second-order) estimate
        // does: it is far closer than its 3% bound, within 4 SE alone.
        EXPECT_LE(std::abs(e.value - mean), 4 * se + (e.upper - e.lower));
        EXPECT_LE(std::abs(e.value - mean), 4 * se);
        if (mean > 0) ++compared;
      }
    }
  }
  EXPECT_GE(compared, 30);
}

TEST(Luminaire, EdgeOnTheOpeningIsBoundedThroughTheInverseSquareFactor) {
  // A point in the opening's own plane: the radiance I / (A cos) is
  // unbounded there, the irradiance is not (Monte Carlo).
  std::mt19937_64 rng(41);
  const auto d = distributionOf(asymmetricTable());
  for (const LuminousOpening& opening : {kRectangle, kDisc}) {
    const LuminaireEmitter l = luminaireOf(d, opening, {0, 0, 2});
    const Vec3d x = l.frame.toWorld({0.5, 0.2, 0});
    const Vec3d n = normalize(l.frame.origin - x + Vec3d{0, 0, 0.3});
    const LuminaireIrradiance e = luminaireIrradiance(l, x, n, {1e-2, 1000000, 0, true});
    const auto [mean, se] = monteCarlo(l, x, n, 200000, rng);
    SCOPED_TRACE(::testing::Message() << "E " << e.value << " MC " << mean << " +- " << se);
    ASSERT_TRUE(e.converged);
    EXPECT_GT(e.value, 0);
    EXPECT_LE(std::abs(e.value - mean), 4 * se);
  }
}

TEST(Luminaire, ScalingTheSceneScalesTheIrradianceByItsInverseSquare) {
  // Lengths times s, intensities kept: E / s^2, from 1e-6 to 1e6.
  std::mt19937_64 rng(43);
  const auto d = distributionOf(asymmetricTable());
  for (int trial = 0; trial < 6; ++trial) {
    const LuminousOpening opening = trial % 2 ? kDisc : kRectangle;
    const Vec3d centre{0.3, -0.2, 2};
    const Vec3d x = centre + (0.2 + 0.5 * trial) * randomUnit(rng);
    Vec3d n = randomUnit(rng);
    if (dot(n, centre - x) < 0) n = -1.0 * n;
    const LuminaireIrradiance unit =
        luminaireIrradiance(luminaireOf(d, opening, centre), x, n, {1e-2, 1000000, 0, false});
    for (double s : {1e-6, 1e6}) {
      LuminousOpening scaled = opening;
      scaled.length *= s;
      scaled.width *= s;
      const LuminaireIrradiance e = luminaireIrradiance(luminaireOf(d, scaled, s * centre), s * x,
                                                        n, {1e-2, 1000000, 0, false});
      SCOPED_TRACE(::testing::Message() << trial << " scale " << s);
      // The same cells but for ties in the order of their widths, which
      // the rounding of scaled coordinates breaks differently (so the
      // values differ within their bounds, by about 1e-7 here).
      EXPECT_LE(std::abs(e.value * s * s - unit.value),
                (e.upper - e.lower) * s * s + (unit.upper - unit.lower));
      EXPECT_NEAR(e.value * s * s, unit.value, 1e-5 * unit.value);
      EXPECT_NEAR(double(e.cells), double(unit.cells), 0.05 * double(unit.cells));
      EXPECT_TRUE(e.converged);
    }
  }
}

TEST(Luminaire, TheToleranceBoundsTheError) {
  // At tolerance t the value is within t E of a tighter reference. (The
  // bounds are first order: each halving of the tolerance costs four times
  // the cells, so the tolerances tested here are loose.) The downlight's
  // points are in its beam; at the beam's edge the floor serves.
  std::mt19937_64 rng(19);
  const auto asymmetric = distributionOf(asymmetricTable());
  const auto downlight = distributionOf(downlightTable());
  for (int trial = 0; trial < 12; ++trial) {
    const bool beam = trial % 3 == 2;
    const LuminaireEmitter l =
        luminaireOf(beam ? downlight : asymmetric, trial % 2 ? kDisc : kRectangle);
    Vec3d x, n;
    pointBelow(l, rng, 0.3 + 0.2 * trial, x, n);
    if (beam) {
      const Vec3d d = photometricDirection(PhotometricType::kC, 37.0 * trial, 2.0 * trial);
      x = l.frame.toWorld((0.3 + 0.2 * trial) * d);
      n = normalize(l.frame.origin - x + 0.3 * randomUnit(rng));
    }
    const LuminaireIrradiance reference = luminaireIrradiance(l, x, n, {5e-3, 1000000, 0, false});
    SCOPED_TRACE(::testing::Message() << trial << " E " << reference.value);
    ASSERT_TRUE(reference.converged);
    for (double tolerance : {0.2, 0.1, 0.05}) {
      const LuminaireIrradiance e = luminaireIrradiance(l, x, n, {tolerance, 1000000, 0, true});
      SCOPED_TRACE(tolerance);
      EXPECT_TRUE(e.converged);
      EXPECT_LE(std::abs(e.value - reference.value),
                tolerance * reference.value + (reference.upper - reference.lower));
      EXPECT_LE(e.upper - e.lower, tolerance * e.lower * (1 + 1e-12));
    }
  }
  // The edge of the beam, barely lit: the absolute floor bounds it.
  const LuminaireEmitter l = luminaireOf(downlight, kRectangle);
  const Vec3d x = l.frame.toWorld(2.0 * photometricDirection(PhotometricType::kC, 10, 31));
  const LuminaireIrradiance edge =
      luminaireIrradiance(l, x, l.frame.w, {1e-2, 1000000, 1e-2, true});
  EXPECT_TRUE(edge.converged);
  EXPECT_GT(edge.value, 0);
  EXPECT_LE(edge.upper - edge.lower, std::max(1e-2 * edge.lower, 1e-2) * (1 + 1e-12));
  // Outside the beam and its penumbra: exactly nothing, at once.
  const Vec3d dark = l.frame.toWorld(2.0 * photometricDirection(PhotometricType::kC, 10, 60));
  const LuminaireIrradiance none =
      luminaireIrradiance(l, dark, l.frame.w, {1e-2, 1000000, 0, true});
  EXPECT_EQ(none.upper, 0);
  EXPECT_TRUE(none.converged);
}

TEST(Luminaire, FullAndReducedTablesGiveTheSameField) {
  std::mt19937_64 rng(23);
  for (const testing::KnownDistribution& k : testing::knownTypeCDistributions()) {
    const std::vector<double> gammas = angleRange(k.firstGamma, k.lastGamma, 2.5);
    const auto reduced = distributionOf(
        tabulate(PhotometricType::kC,
                 k.firstC == k.lastC ? std::vector<double>{0} : angleRange(k.firstC, k.lastC, 5),
                 gammas, k.candela));
    const auto full =
        distributionOf(tabulate(PhotometricType::kC, angleRange(0, 355, 5), gammas, k.candela));
    SCOPED_TRACE(k.name);
    for (int trial = 0; trial < 4; ++trial) {
      const Vec3d aim = normalize(Vec3d{0.4, -0.1, -1});
      const LuminaireEmitter a = luminaireOf(reduced, kRectangle, {0, 0, 2}, aim, 25);
      const LuminaireEmitter b = luminaireOf(full, kRectangle, {0, 0, 2}, aim, 25);
      const Vec3d x = a.frame.origin + (0.2 + 0.4 * trial) * randomUnit(rng);
      Vec3d n = randomUnit(rng);
      if (dot(n, a.frame.origin - x) < 0) n = -1.0 * n;
      const LuminaireIrradiance ea = luminaireIrradiance(a, x, n, {1e-2, 400000, 0, true});
      const LuminaireIrradiance eb = luminaireIrradiance(b, x, n, {1e-2, 400000, 0, true});
      EXPECT_NEAR(ea.value, eb.value, 1e-12 * std::abs(eb.value) + 1e-300);
    }
  }
}

TEST(Luminaire, FrameConventions) {
  // Hanging straight down, spin 0: the world's axes.
  const Frame down = luminaireFrame({1, 2, 3}, {0, 0, -5}, 0);
  EXPECT_EQ(down.u, (Vec3d{1, 0, 0}));
  EXPECT_EQ(down.v, (Vec3d{0, 1, 0}));
  EXPECT_EQ(down.w, (Vec3d{0, 0, 1}));
  // Spin 90: C0 turns counterclockwise seen from above, to +y.
  const Frame spun = luminaireFrame({0, 0, 0}, {0, 0, -1}, 90);
  EXPECT_NEAR(length(spun.u - Vec3d{0, 1, 0}), 0, 1e-15);
  EXPECT_NEAR(length(spun.v - Vec3d{-1, 0, 0}), 0, 1e-15);
  // Aimed along +x: the shortest rotation takes the length axis (C0) up.
  const Frame side = luminaireFrame({0, 0, 0}, {1, 0, 0}, 0);
  EXPECT_NEAR(length(side.u - Vec3d{0, 0, 1}), 0, 1e-15);
  EXPECT_NEAR(length(side.w - Vec3d{-1, 0, 0}), 0, 1e-15);
  // Straight up: the half turn about x.
  const Frame up = luminaireFrame({0, 0, 0}, {0, 0, 1}, 0);
  EXPECT_EQ(up.u, (Vec3d{1, 0, 0}));
  EXPECT_EQ(up.v, (Vec3d{0, -1, 0}));
  // Any aim and spin: right-handed, orthonormal, w = -aim.
  std::mt19937_64 rng(29);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3d aim = randomUnit(rng);
    const Frame f = luminaireFrame({0, 0, 0}, 3.0 * aim, 37.0 * trial);
    EXPECT_NEAR(length(f.w + aim), 0, 1e-14);
    EXPECT_NEAR(length(cross(f.u, f.v) - f.w), 0, 1e-14);
    EXPECT_NEAR(dot(f.u, f.v), 0, 1e-14);
    EXPECT_NEAR(length(f.u), 1, 1e-14);
  }
}

TEST(Luminaire, AimAndSpinTurnTheField) {
  const auto d = distributionOf(asymmetricTable());
  // Aimed along +x with spin 30: the table's direction (C, gamma) = (0, 45)
  // is, by hand, C0 = +z turned 30 degrees towards C90 = v = w x u, with
  // w = -x: v = (-1, 0, 0) x (0, 0, 1) = (0, 1, 0).
  const double s = 30 * kDeg;
  const Vec3d u = std::cos(s) * Vec3d{0, 0, 1} + std::sin(s) * Vec3d{0, 1, 0};
  const Vec3d direction = std::sin(45 * kDeg) * u + std::cos(45 * kDeg) * Vec3d{1, 0, 0};
  const LuminaireEmitter l = luminaireOf(d, kRectangle, {0, 0, 3}, {1, 0, 0}, 30);
  const double distance = 300;
  const Vec3d x = l.frame.origin + distance * direction;
  const LuminaireIrradiance e = luminaireIrradiance(l, x, -1.0 * direction);
  EXPECT_NEAR(e.value, d->intensity(0, 45) / (distance * distance), 1e-4 * e.value);
  EXPECT_GT(std::abs(d->intensity(0, 45) - d->intensity(180, 45)), 0.1 * d->intensity(0, 45));

  // Spinning the luminaire is turning the receiver the other way about the aim.
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 10; ++trial) {
    const Vec3d aim = normalize(Vec3d{0.3, 0.2, -1});
    const double spin = 17.0 + 31 * trial;
    const LuminaireEmitter spun = luminaireOf(d, kRectangle, {0, 0, 2}, aim, spin);
    const LuminaireEmitter still = luminaireOf(d, kRectangle, {0, 0, 2}, aim, 0);
    const Vec3d p = spun.frame.origin + (0.3 + 0.3 * trial) * randomUnit(rng);
    Vec3d n = randomUnit(rng);
    if (dot(n, spun.frame.origin - p) < 0) n = -1.0 * n;
    // Rotate by -spin about the aim axis through the centre (Rodrigues).
    const Vec3d k = still.frame.w;
    const double c = std::cos(-spin * kDeg), sn = std::sin(-spin * kDeg);
    const auto turn = [&](const Vec3d& v) {
      return v * c + cross(k, v) * sn + k * (dot(k, v) * (1 - c));
    };
    const Vec3d q = still.frame.origin + turn(p - still.frame.origin);
    const LuminaireIrradiance a = luminaireIrradiance(spun, p, n, {1e-2, 400000, 0, false});
    const LuminaireIrradiance b = luminaireIrradiance(still, q, turn(n), {1e-2, 400000, 0, false});
    SCOPED_TRACE(trial);
    EXPECT_NEAR(a.value, b.value, 1e-9 * b.value + 1e-300);
  }
}

TEST(Luminaire, TheFieldTurnsWithTheWholeScene) {
  // The same luminaire, point and normal under any rigid rotation.
  const auto d = distributionOf(floodlightTable());
  std::mt19937_64 rng(37);
  for (int trial = 0; trial < 10; ++trial) {
    LuminaireEmitter l = luminaireOf(d, trial % 2 ? kDisc : kRectangle, {0, 0, 0});
    const Vec3d x = (0.2 + 0.3 * trial) * randomUnit(rng);
    Vec3d n = randomUnit(rng);
    if (dot(n, -1.0 * x) < 0) n = -1.0 * n;
    const Frame r = Frame::fromNormal({0, 0, 0}, randomUnit(rng));  // a random rotation
    const auto rotate = [&](const Vec3d& v) { return v.x * r.u + v.y * r.v + v.z * r.w; };
    LuminaireEmitter turned = l;
    turned.frame = Frame{{0, 0, 0}, rotate(l.frame.u), rotate(l.frame.v), rotate(l.frame.w)};
    const LuminaireIrradiance a = luminaireIrradiance(l, x, n, {1e-2, 400000, 0, false});
    const LuminaireIrradiance b =
        luminaireIrradiance(turned, rotate(x), rotate(n), {1e-2, 400000, 0, false});
    SCOPED_TRACE(trial);
    EXPECT_LE(std::abs(a.value - b.value), (a.upper - a.lower) + (b.upper - b.lower));
    EXPECT_NEAR(a.value, b.value, 1e-9 * b.value + 1e-300);
  }
}

TEST(Luminaire, PointOpeningIsThePointModelAndNothingReachesBehindTheHorizon) {
  const auto d = distributionOf(asymmetricTable());
  const LuminaireEmitter point =
      luminaireOf(d, LuminousOpening{LuminousOpening::Shape::kPoint, 0, 0}, {0, 0, 2});
  const Vec3d x{0.5, 0.2, 0}, n{0, 0, 1};
  const LuminaireIrradiance e = luminaireIrradiance(point, x, n);
  const Vec3d w = x - point.frame.origin;
  const double r = length(w);
  EXPECT_DOUBLE_EQ(e.value, d->intensity(w) * 2 / (r * r * r));
  EXPECT_EQ(e.lower, e.upper);
  // A receiver facing away, and a point on the opening, get nothing.
  const LuminaireEmitter panel = luminaireOf(d, kRectangle, {0, 0, 2});
  EXPECT_EQ(luminaireIrradiance(panel, x, {0, 0, -1}).value, 0);
  EXPECT_EQ(luminaireIrradiance(panel, {0.1, 0.1, 2}, {0, 0, -1}).value, 0);
  // The multiplier scales.
  LuminaireEmitter dimmed = panel;
  dimmed.scale = 0.25;
  EXPECT_NEAR(luminaireIrradiance(dimmed, x, n).value,
              0.25 * luminaireIrradiance(panel, x, n).value,
              1e-3 * luminaireIrradiance(dimmed, x, n).value);
}

}  // namespace
}  // namespace isolux
