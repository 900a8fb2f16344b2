// The path tracer (solver/path_tracer.h) against closed forms and exact
// oracles: the closed room's average Phi / (A (1 - rho)), the furnace's
// M / (1 - rho) and its one-bounce rho M, the direct part against exact
// backprojection past occluders, the standard error's calibration (mean
// z^2 near 1), progressive radiosity on a closed box at fine elements, and
// determinism across runs and thread counts.
#include "solver/path_tracer.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "sampling/irradiance.h"
#include "solver/direct_light.h"
#include "solver/radiosity.h"
#include "tests/sampling/helpers.h"
#include "tests/solver/radiosity_scenes.h"

namespace isolux {
namespace {

using test::closedBox;
using testing::rectangleDown;
using testing::rectangleUp;

constexpr double kPi = std::numbers::pi;

// The radiosity tests' scenes as the path tracer takes them.
struct Traced {
  std::vector<PathSurface> surfaces;
  std::vector<PathEmitter> emitters;
  PathTracer tracer() const { return PathTracer(emitters, surfaces); }
};

Traced traced(const std::vector<RadiositySurface>& scene) {
  Traced out;
  for (const RadiositySurface& s : scene) {
    out.surfaces.push_back({s.outer, s.reflectance});
    if (s.isEmitter())
      out.emitters.push_back(
          {PolygonEmitter::fromVertices(s.outer, luminance(s.radiance)), s.radiance});
  }
  return out;
}

// The closed box [0, a] x [0, b] x [0, c] (closedBox's faces, facing in)
// with its ceiling cut around a centred lamp of w x w that lies in the
// ceiling's plane and emits `radiance`: the ceiling is four pieces. Unlike
// an emitting ceiling, the lamp touches no surface that can see it, so the
// estimates have finite variance (next to an emitter the area sampling's
// 1/r^2 gives unbounded second moments, and standard errors that
// understate the error at a few hundred samples).
std::vector<RadiositySurface> insetLampBox(double a, double b, double c, const Rgb& rho, double w,
                                           const Rgb& radiance) {
  std::vector<RadiositySurface> box = closedBox(a, b, c, rho, {});
  box.erase(box.begin() + 1);  // the ceiling
  const double x0 = (a - w) / 2, x1 = (a + w) / 2, y0 = (b - w) / 2, y1 = (b + w) / 2;
  // Quads facing down (-z): o, o + v, o + v + u, o + u with u along x.
  const auto down = [&](double u0, double u1, double v0, double v1) {
    return test::quad({u0, v0, c}, {0, v1 - v0, 0}, {u1 - u0, 0, 0});
  };
  box.push_back({down(0, x0, 0, b), {}, rho, {}});
  box.push_back({down(x1, a, 0, b), {}, rho, {}});
  box.push_back({down(x0, x1, 0, y0), {}, rho, {}});
  box.push_back({down(x0, x1, y1, b), {}, rho, {}});
  box.push_back({down(x0, x1, y0, y1), {}, rho, radiance});
  return box;
}

// Points uniform by area over the surfaces (quads, as closedBox makes),
// with their normals.
void uniformPoints(const std::vector<RadiositySurface>& scene, int count, std::uint64_t seed,
                   std::vector<Vec3d>& points, std::vector<Vec3d>& normals) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> cumulative;
  double total = 0;
  for (const RadiositySurface& s : scene) {
    total += length(cross(s.outer[1] - s.outer[0], s.outer[3] - s.outer[0]));
    cumulative.push_back(total);
  }
  for (int k = 0; k < count; ++k) {
    const double pick = unit(rng) * total;
    std::size_t i = 0;
    while (i + 1 < cumulative.size() && cumulative[i] < pick)
      ++i;
    const std::vector<Vec3d>& q = scene[i].outer;
    const double u = unit(rng), v = unit(rng);
    points.push_back(q[0] + u * (q[1] - q[0]) + v * (q[3] - q[0]));
    normals.push_back(normalize(cross(q[1] - q[0], q[3] - q[0])));
  }
}

// In a closed room where every surface has reflectance rho, the flux that
// arrives is Phi / (1 - rho): the area average of the total irradiance is
// Phi / (A (1 - rho)). Each random point's estimate is an independent
// unbiased estimate of that average, so their mean is compared within 4 of
// its standard errors (from the spread over points).
TEST(PathTracer, ClosedRoomAverageIsPhiOverAOneMinusRho) {
  const Rgb rho{0.6, 0.4, 0.2};
  const double radiance = 20, w = 0.8;
  const auto box = insetLampBox(3, 2, 2.5, rho, w, grey(radiance));
  const double area = 2 * (3 * 2 + 3 * 2.5 + 2 * 2.5), phi = kPi * radiance * w * w;
  std::vector<Vec3d> points, normals;
  uniformPoints(box, 2000, 11, points, normals);
  const std::vector<PathEstimate> e = traced(box).tracer().irradiance(points, normals, {64, 3});
  for (int c = 0; c < 3; ++c) {
    double sum = 0, squares = 0;
    for (const PathEstimate& p : e)
      sum += channel(p.total.value, c);
    const double mean = sum / static_cast<double>(e.size());
    for (const PathEstimate& p : e)
      squares += (channel(p.total.value, c) - mean) * (channel(p.total.value, c) - mean);
    const double n = static_cast<double>(e.size());
    const double error = std::sqrt(squares / (n - 1) / n);
    const double expected = phi / (area * (1 - channel(rho, c)));
    EXPECT_LT(std::abs(mean - expected), 4 * error)
        << "channel " << c << ": " << mean << " +- " << error << ", expected " << expected;
    EXPECT_LT(error, 0.02 * expected);
    std::cout << "[ info ] closed room channel " << c << ": " << mean / expected - 1
              << " relative, " << error / expected << " relative SE\n";
  }
}

// Every surface emits M = pi L and reflects rho: B = M / (1 - rho) on
// every surface, and the irradiance anywhere inside is B (the point sees
// the enclosure's radiosity over its whole hemisphere); the direct part
// is M and, with one bounce, the indirect part rho M.
TEST(PathTracer, FurnaceIsMOverOneMinusRho) {
  const Rgb rho{0.7, 0.5, 0.3};
  auto box = closedBox(2, 3, 1.5, rho, {});
  for (RadiositySurface& s : box)
    s.radiance = grey(1);
  const PathTracer tracer = traced(box).tracer();
  std::vector<Vec3d> points, normals;
  uniformPoints(box, 8, 5, points, normals);
  points.push_back({1, 1.5, 0.75});  // inside, any normal
  normals.push_back(normalize(Vec3d{0.3, -0.5, 0.8}));
  const std::vector<PathEstimate> all = tracer.irradiance(points, normals, {4096, 1});
  PathTracerSettings one{4096, 1};
  one.maxBounces = 1;
  const std::vector<PathEstimate> single = tracer.irradiance(points, normals, one);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double r = channel(rho, c), m = kPi;
      const PathPart& total = all[i].total;
      EXPECT_LT(std::abs(channel(total.value, c) - m / (1 - r)),
                4 * channel(total.standardError, c))
          << points[i] << " channel " << c;
      EXPECT_LT(std::abs(channel(all[i].direct.value, c) - m),
                4 * channel(all[i].direct.standardError, c) + 1e-12)
          << points[i];
      EXPECT_LT(std::abs(channel(single[i].indirect.value, c) - r * m),
                4 * channel(single[i].indirect.standardError, c) + 1e-12)
          << points[i];
    }
  }
}

// The estimated standard errors mean what they say: at fixed points of the
// inset-lamp box, 40 runs with different seeds scatter about their grand
// mean as their own standard errors say (mean z^2 near 1, corrected for
// the grand mean's own fit by M / (M - 1)); and the direct part's z
// against the exact kernel (nothing blocks in a convex box) too.
TEST(PathTracer, StandardErrorIsCalibrated) {
  const auto box = insetLampBox(2, 1.5, 1.2, {0.7, 0.5, 0.3}, 0.5, grey(10));
  const PathTracer tracer = traced(box).tracer();
  std::vector<Vec3d> points, normals;
  uniformPoints(box, 12, 21, points, normals);
  const Emitter lamp = traced(box).emitters[0].shape;
  constexpr int kSeeds = 40;
  std::vector<std::vector<PathEstimate>> runs;
  for (int seed = 0; seed < kSeeds; ++seed)
    runs.push_back(tracer.irradiance(points, normals, {256, static_cast<std::uint64_t>(seed)}));
  double total = 0, direct = 0;
  int terms = 0, directTerms = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double mean = 0;
    for (const auto& run : runs)
      mean += run[i].total.luminance / kSeeds;
    const double exact = irradiance(lamp, points[i], normals[i]);
    for (const auto& run : runs) {
      const double z = (run[i].total.luminance - mean) / run[i].total.luminanceError;
      total += z * z;
      ++terms;
      if (run[i].direct.luminanceError > 0) {
        const double zd = (run[i].direct.luminance - exact) / run[i].direct.luminanceError;
        direct += zd * zd;
        ++directTerms;
      }
    }
  }
  const double meanSquare = total / terms * kSeeds / (kSeeds - 1);
  const double directSquare = direct / directTerms;
  std::cout << "[ info ] mean z^2: total " << meanSquare << " over " << terms << ", direct "
            << directSquare << " over " << directTerms << "\n";
  EXPECT_GT(meanSquare, 0.8);
  EXPECT_LT(meanSquare, 1.25);
  EXPECT_GT(directSquare, 0.8);
  EXPECT_LT(directSquare, 1.25);
}

// A lamp over a floor with a box standing on it: the direct part agrees
// with exact backprojection within 4 standard errors (umbra included, where
// both are zero), and the box's faces reflect light onto the floor.
TEST(PathTracer, DirectPartAgreesWithBackprojection) {
  const double x0 = 0.1, x1 = 0.5, y0 = -0.2, y1 = 0.2, h = 0.6;
  const std::vector<std::vector<Vec3d>> polygons = {
      rectangleDown(-0.5, 0.5, -0.5, 0.5, 2),
      rectangleUp(-3, 3, -3, 3, 0),
      rectangleUp(x0, x1, y0, y1, h),
      {{x0, y0, 0}, {x1, y0, 0}, {x1, y0, h}, {x0, y0, h}},
      {{x1, y0, 0}, {x1, y1, 0}, {x1, y1, h}, {x1, y0, h}},
      {{x1, y1, 0}, {x0, y1, 0}, {x0, y1, h}, {x1, y1, h}},
      {{x0, y1, 0}, {x0, y0, 0}, {x0, y0, h}, {x0, y1, h}}};
  const double radiance = 10;
  std::vector<PathSurface> surfaces;
  std::vector<Occluder> occluders;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    surfaces.push_back({polygons[i], i == 0 ? Rgb{} : Rgb{0.7, 0.6, 0.5}});
    occluders.push_back({polygons[i], static_cast<int>(i)});
  }
  const Emitter lamp = PolygonEmitter::fromVertices(polygons[0], radiance);
  const DirectLight exact({lamp}, {0}, OccluderSet(std::move(occluders)));
  const PathTracer tracer({{lamp, grey(radiance)}}, surfaces);
  const std::vector<Vec3d> points = {{0.3, 0, 0},    {0.55, 0, 0},    {0.8, 0.1, 0},
                                     {0.6, 0.35, 0}, {0.3, -0.25, 0}, {1.5, 0.4, 0},
                                     {-0.4, 0, 0},   {0.505, 0.01, 0}};
  const Vec3d up{0, 0, 1};
  const std::vector<PathEstimate> e = tracer.irradiance(points, std::span(&up, 1), {16384, 4});
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double want = exact.irradiance(points[i], up);
    const PathPart& d = e[i].direct;
    EXPECT_LE(std::abs(d.luminance - want), 4 * d.luminanceError + 1e-12 * radiance)
        << points[i] << ": " << d.luminance << " +- " << d.luminanceError << ", exact " << want;
    // Under the box (no bottom) a point sees only the backs of its faces.
    if (i > 0) {
      EXPECT_GT(e[i].indirect.luminance, 0) << points[i];
    }
  }
}

// A closed convex box lit by a lamp set into its ceiling: the direct and
// indirect irradiance at element centroids (three per surface, one in a
// corner) against progressive radiosity at 0.1 m elements. The
// radiosity values carry their collocation error (O(h^2), a few 1e-3 of
// the indirect light at this size) and the stopping tolerance, hence the
// allowance of 1% of the indirect value besides 4 standard errors.
TEST(PathTracer, AgreesWithProgressiveRadiosityInAClosedBox) {
  const Rgb rho{0.7, 0.5, 0.3};
  const auto box = insetLampBox(1, 0.8, 0.6, rho, 0.3, grey(10));
  RadiosityOptions options;
  options.elementSize = 0.1;
  options.tolerance = 1e-4;
  const IndirectSolution radiosity = solveIndirect(box, options);
  ASSERT_TRUE(radiosity.converged);
  std::vector<Vec3d> points, normals;
  std::vector<std::size_t> elements;
  for (std::size_t s = 0; s < radiosity.mesh.surfaceCount(); ++s) {
    const auto list = radiosity.mesh.elementsOf(s);
    for (std::size_t k : {list.size() / 3, list.size() / 2 + 7, list.size() - 1}) {
      elements.push_back(radiosity.mesh.firstElement[s] + k);
      points.push_back(list[k].centroid);
      normals.push_back(list[k].normal);
    }
  }
  const std::vector<PathEstimate> e = traced(box).tracer().irradiance(points, normals, {16384, 2});
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double want = channel(radiosity.indirect[elements[i]], c);
      const PathPart& got = e[i].indirect;
      EXPECT_LT(std::abs(channel(got.value, c) - want),
                4 * channel(got.standardError, c) + 0.01 * want)
          << points[i] << " channel " << c << ": " << channel(got.value, c) << " +- "
          << channel(got.standardError, c) << ", radiosity " << want;
      const double direct = channel(radiosity.direct[elements[i]], c);
      EXPECT_LT(std::abs(channel(e[i].direct.value, c) - direct),
                4 * channel(e[i].direct.standardError, c) + 1e-12)
          << points[i];
    }
  }
}

TEST(PathTracer, DeterministicAcrossRunsAndThreadCounts) {
  const auto box = closedBox(2, 1.5, 1.2, {0.7, 0.5, 0.3}, grey(1));
  const PathTracer tracer = traced(box).tracer();
  const std::vector<Vec3d> points = {{1, 0.7, 0}, {0.3, 1.1, 0}};
  const Vec3d up{0, 0, 1};
  const auto run = [&](int threads, std::uint64_t seed) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                    static_cast<std::size_t>(threads));
    return tracer.irradiance(points, std::span(&up, 1), {1000, seed});
  };
  const auto a = run(1, 5), b = run(2, 5), c = run(2, 5), d = run(2, 6);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(a[i].total.value, b[i].total.value);
    EXPECT_EQ(a[i].total.standardError, b[i].total.standardError);
    EXPECT_EQ(b[i].indirect.value, c[i].indirect.value);
    EXPECT_NE(b[i].total.luminance, d[i].total.luminance);
  }
}

// No bounce: nothing indirect, and the direct part alone.
TEST(PathTracer, ZeroBouncesIsDirectLightOnly) {
  const auto box = closedBox(2, 1.5, 1.2, {0.7, 0.5, 0.3}, grey(1));
  PathTracerSettings settings{512, 1};
  settings.maxBounces = 0;
  const Vec3d x{1, 0.7, 0}, up{0, 0, 1};
  const PathEstimate e =
      traced(box).tracer().irradiance(std::span(&x, 1), std::span(&up, 1), settings)[0];
  EXPECT_EQ(e.indirect.luminance, 0);
  EXPECT_EQ(e.total.luminance, e.direct.luminance);
  EXPECT_GT(e.direct.luminance, 0);
}

}  // namespace
}  // namespace isolux
