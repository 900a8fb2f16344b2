// Numerical stability, measured: the double kernel against the same kernel
// instantiated in quadruple precision (boost::multiprecision::float128, 113-bit
// significand) on 10^5 random configurations per run, most of them
// adversarial. Both see the same double inputs, so the difference is the
// double kernel's own error.
//
// Metric: relative error where the reference G = E/L exceeds 1e-9 pi, and
// absolute error over pi (E relative to pi L) where it is tinier.
//
// Some of these problems are ill-conditioned: their answer moves by more
// than eps relative when the inputs move by eps relative (the inputs are
// doubles, so nothing better than such a perturbation is known of them), and
// no double evaluation can promise better than eps times the condition
// number. We measure that number, kappa, per configuration as the larger of
//  - the summation condition M / G, with M = (1/2) sum_i |t_i| the size of
//    the edge terms G = (1/2) sum_i t_i cancels (each term carries a rounding
//    of order eps |t_i|; atan2 alone does): grazing emitters, slivers; and
//  - the input condition: the largest relative change of G, over eps, when
//    every input coordinate is perturbed by a random relative eps (in quad
//    precision, where such perturbations are representable): a point 1e-12
//    in front of the plane next to an edge whose horizon crossing lies next
//    to it.
// We assert
//  - the target, relative error < 1e-10, wherever kappa <= 1e5
//    (that is, eps kappa <= 1.1e-11), and
//  - everywhere, backward stability: relative error <= 64 eps kappa;
// and print the worst case of each family, with its kappa, for
// BENCHMARKS.md. Both the scalar kernel and the batch entry point's
// four-lane kernel (sampling/polygon_lanes.h) are checked; the figures are
// the worse of the two.
#include <gtest/gtest.h>

#include <boost/multiprecision/float128.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "helpers.h"
#include "sampling/irradiance.h"
#include "sampling/irradiance_kernel.h"

namespace isolux {
namespace {

using Quad = boost::multiprecision::float128;

struct Config {
  std::vector<Vec3d> vertices;
  Vec3d normal;  // emitter front normal
  Vec3d x, n;
};

enum Family {
  kGeneric,
  kNearPlane,   // 1e-12 (relative) in front of the emitter's plane
  kNearEdge,    // on and near edges and vertices, close to the plane
  kHorizon,     // the receiver's horizon cuts the emitter
  kTinyAndFar,  // emitters of size 1e-6 seen from 100
  kOffset,      // coordinates offset by 1e6
  kScale,       // sizes from 1e-6 to 1e6
  kSliver,      // aspect ratios down to 1e-9
  kFamilies
};
const char* familyName(int f) {
  static const char* names[] = {"generic",      "near plane", "near edge/vertex", "horizon",
                                "tiny and far", "offset 1e6", "scale 1e-6..1e6",  "sliver"};
  return names[f];
}

// Builds a configuration in a canonical frame (emitter in z = 0 facing -z,
// receiver below), then moves it rigidly.
Config makeConfig(int family, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  auto logUniform = [&](double lo, double hi) { return std::pow(10.0, lo + (hi - lo) * u(rng)); };
  double size = 1;
  std::vector<Vec3d> v;
  if (family == kSliver) {
    const double w = logUniform(-9, -3);
    if (u(rng) < 0.5) {
      v = testing::rectangleDown(-0.5, 0.5, -0.5 * w, 0.5 * w, 0);
    } else {  // a needle triangle
      v = {{-0.5, 0, 0}, {0.5, w, 0}, {0.5, -w, 0}};
    }
  } else {
    v = testing::randomConvexDown(rng, 3 + static_cast<int>(u(rng) * 6), 1.0);
  }
  Vec3d x{2 * u(rng) - 1, 2 * u(rng) - 1, -logUniform(-2, 0.5)};
  Vec3d n = normalize(Vec3d{u(rng) - 0.5, u(rng) - 0.5, 1});
  switch (family) {
    case kNearPlane:
      x.z = -logUniform(-13, -11);
      break;
    case kNearEdge: {
      const std::size_t i =
          static_cast<std::size_t>(u(rng) * static_cast<double>(v.size())) % v.size();
      const Vec3d a = v[i], b = v[(i + 1) % v.size()];
      const double s = u(rng) < 0.3 ? 0.0 : u(rng);  // a vertex, or along the edge
      const Vec3d onEdge = a + (b - a) * s;
      const Vec3d outward = normalize(cross(b - a, Vec3d{0, 0, 1}));
      const double lateral = (u(rng) < 0.5 ? -1 : 1) * (u(rng) < 0.2 ? 0.0 : logUniform(-15, -3));
      x = onEdge + outward * lateral;
      x.z = -logUniform(-12, -3);
      break;
    }
    case kHorizon: {
      // A horizon plane through a random point of the emitter.
      const Vec3d q = v[0] * u(rng) + v[1] * u(rng) + v[2] * u(rng);
      const Vec3d toQ = normalize(Vec3d{q.x, q.y, 0.0} - x);
      n = normalize(cross(toQ, testing::randomUnit(rng)));
      if (n.z < 0) n = -n;
      break;
    }
    case kTinyAndFar:
      size = 1e-6;
      x = x * (100.0 / length(x) / size);
      break;
    case kScale:
      size = logUniform(-6, 6);
      break;
    default:
      break;
  }
  const testing::Rotation rot = testing::randomRotation(rng);
  Vec3d shift = (testing::randomUnit(rng) * 10.0) * size;
  if (family == kOffset) shift = testing::randomUnit(rng) * 1e6;
  Config c;
  for (const Vec3d& p : v)
    c.vertices.push_back(rot(p * size) + shift);
  c.normal = rot(Vec3d{0, 0, -1});
  c.x = rot(x * size) + shift;
  c.n = normalize(rot(n));
  return c;
}

struct Reference {
  double g, kappa;
};
Reference referenceFactor(const Config& c, std::mt19937_64& rng) {
  const Vec3<Quad> x(c.x), n(c.n);
  Quad magnitude = 0;
  const Quad g =
      kernel::polygonFactor(std::span<const Vec3d>(c.vertices), c.normal, x, n, &magnitude);
  if (!(g > 0)) return {0, 0};
  double kappa = static_cast<double>(magnitude / g);
  // Input condition, from random relative perturbations of size eps of the
  // vertices, the point and the normal.
  const Quad eps = std::numeric_limits<double>::epsilon();
  std::uniform_real_distribution<double> u(-1, 1);
  auto perturb = [&](const Vec3<Quad>& p) {
    return Vec3<Quad>(p.x * (1 + eps * u(rng)), p.y * (1 + eps * u(rng)), p.z * (1 + eps * u(rng)));
  };
  std::vector<Vec3<Quad>> moved(c.vertices.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < moved.size(); ++i)
      moved[i] = perturb(Vec3<Quad>(c.vertices[i]));
    const Quad gk =
        kernel::polygonFactor(std::span<const Vec3<Quad>>(moved), c.normal, perturb(x), perturb(n));
    kappa = std::max(kappa, static_cast<double>(abs(gk - g) / (g * eps)));
  }
  return {static_cast<double>(g), kappa};
}

TEST(Stress, DoubleKernelAgainstQuadruplePrecision) {
  const int perFamily = 100000 / kFamilies + 1;
  const double eps = std::numeric_limits<double>::epsilon();
  const double kappaLimit = 1e5;
  std::mt19937_64 rng(20261212);
  double worstConditioned = 0, worstAbsolute = 0, worstStability = 0;
  std::string worstCase;
  int lit = 0, illConditioned = 0;
  for (int f = 0; f < kFamilies; ++f) {
    double familyRel = 0, familyKappa = 0, familyAbs = 0, familyRelAll = 0;
    for (int i = 0; i < perFamily; ++i) {
      const Config c = makeConfig(f, rng);
      const double g = polygonFactor(c.vertices, c.normal, c.x, c.n);
      // The batch entry point evaluates four points at a time in its lane
      // kernel (sampling/polygon_lanes.h): it is held to the same standard.
      const Emitter emitter = PolygonEmitter{c.vertices, c.normal, 1.0};
      const Vec3d points[4] = {c.x, c.x, c.x, c.x};
      double batch[4];
      EvaluationCounter counter;
      irradianceBatch(emitter, points, std::span<const Vec3d>(&c.n, 1), batch, counter);
      const Reference ref = referenceFactor(c, rng);
      ASSERT_TRUE(std::isfinite(g) && std::isfinite(batch[0])) << familyName(f) << " config " << i;
      ASSERT_GE(g, 0.0) << familyName(f) << " config " << i;
      ASSERT_GE(batch[0], 0.0) << familyName(f) << " config " << i;
      const double diff = std::max(std::abs(g - ref.g), std::abs(batch[0] - ref.g));
      if (!(ref.g > 1e-9 * std::numbers::pi)) {
        familyAbs = std::max(familyAbs, diff / std::numbers::pi);
        continue;
      }
      ++lit;
      const double rel = diff / ref.g;
      const double kappa = ref.kappa;
      worstStability = std::max(worstStability, rel / (eps * kappa));
      if (rel > familyRelAll) {
        familyRelAll = rel;
        familyKappa = kappa;
      }
      if (kappa > kappaLimit) {
        ++illConditioned;
        continue;
      }
      familyRel = std::max(familyRel, rel);
      if (rel > worstConditioned) {
        worstConditioned = rel;
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s #%d: G = %.17g, reference %.17g, kappa %.3g",
                      familyName(f), i, g, ref.g, kappa);
        worstCase = buf;
      }
    }
    std::printf(
        "[stress] %-17s worst relative %.2g (kappa <= 1e5), %.2g overall (at kappa %.2g);"
        " tiny E: worst absolute/pi %.2g\n",
        familyName(f), familyRel, familyRelAll, familyKappa, familyAbs);
    worstAbsolute = std::max(worstAbsolute, familyAbs);
  }
  std::printf("[stress] %d configurations, %d with E > 1e-9 pi L, %d of them with kappa > 1e5\n",
              perFamily * kFamilies, lit, illConditioned);
  std::printf("[stress] worst relative error for kappa <= 1e5: %.3g (%s)\n", worstConditioned,
              worstCase.c_str());
  std::printf("[stress] worst error / (eps kappa): %.3g; worst absolute/pi for tiny E: %.3g\n",
              worstStability, worstAbsolute);
  EXPECT_LT(worstConditioned, 1e-10) << worstCase;
  EXPECT_LT(worstStability, 64.0);
  EXPECT_LT(worstAbsolute, 1e-15);
}

}  // namespace
}  // namespace isolux
