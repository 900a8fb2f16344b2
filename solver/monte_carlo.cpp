#include "solver/monte_carlo.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/parallel.h"
#include "core/triangulate.h"
#include "solver/shadow_segment.h"

namespace isolux {

namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ull;
// Samples drawn and traced at once per emitter: bounds the memory of a
// point whatever N is.
constexpr std::uint64_t kChunk = 4096;

// SplitMix64's output function (Steele, Lea and Flood 2014).
std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

CounterRandom::CounterRandom(std::uint64_t seed, std::uint64_t point, std::uint64_t emitter)
    : key_(mix64(mix64(mix64(seed + kGolden) ^ point) + emitter)) {}

double CounterRandom::unit(std::uint64_t counter) const {
  // The top 53 bits, as a double in [0, 1).
  return static_cast<double>(mix64(key_ + (counter + 1) * kGolden) >> 11) * 0x1p-53;
}

EmitterAreaSampler::EmitterAreaSampler(const Emitter& emitter) {
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) {
    radiance_ = p->radiance;
    normal_ = p->normal;
    for (const Triangle& t : triangulatePolygon(p->vertices)) {
      const std::array<Vec3d, 3> tri = {p->vertices[static_cast<std::size_t>(t[0])],
                                        p->vertices[static_cast<std::size_t>(t[1])],
                                        p->vertices[static_cast<std::size_t>(t[2])]};
      area_ += 0.5 * length(cross(tri[1] - tri[0], tri[2] - tri[0]));
      triangles_.push_back(tri);
      cumulativeArea_.push_back(area_);
    }
    return;
  }
  const DiscEmitter& d = std::get<DiscEmitter>(emitter);
  radiance_ = d.radiance;
  normal_ = d.normal;
  center_ = d.center;
  radius_ = d.radius;
  orthonormalBasis(d.normal, u_, v_);
  area_ = std::numbers::pi * d.radius * d.radius;
}

Vec3d EmitterAreaSampler::sample(double u1, double u2, double u3) const {
  if (triangles_.empty()) {
    const double r = radius_ * std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
    return center_ + r * std::cos(phi) * u_ + r * std::sin(phi) * v_;
  }
  // The triangle by area, then a uniform point in it (Turk 1990: the square
  // root makes the density uniform).
  const auto pick = std::upper_bound(cumulativeArea_.begin(), cumulativeArea_.end(), u3 * area_);
  const std::size_t k =
      std::min(static_cast<std::size_t>(pick - cumulativeArea_.begin()), triangles_.size() - 1);
  const std::array<Vec3d, 3>& t = triangles_[k];
  const double s = std::sqrt(u1);
  return (1 - s) * t[0] + s * (1 - u2) * t[1] + s * u2 * t[2];
}

std::vector<Vec3d> discPolygon(const Vec3d& center, const Vec3d& normal, double radius, int count) {
  ISOLUX_CHECK_GE(count, 3);
  Vec3d u, v;
  orthonormalBasis(normal, u, v);
  // A regular n-gon inscribed in radius r has area (n/2) r^2 sin(2 pi / n).
  const double step = 2 * std::numbers::pi / count;
  const double r = radius * std::sqrt(2 * std::numbers::pi / (count * std::sin(step)));
  std::vector<Vec3d> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    out.push_back(center + r * std::cos(i * step) * u + r * std::sin(i * step) * v);
  return out;
}

namespace {

RayScene buildScene(std::span<const std::vector<Vec3d>> blockers) {
  std::vector<RayPolygon> polygons;
  polygons.reserve(blockers.size());
  for (const std::vector<Vec3d>& b : blockers)
    polygons.push_back({b});
  return RayScene(polygons);
}

}  // namespace

MonteCarloDirect::MonteCarloDirect(std::vector<Emitter> emitters,
                                   std::span<const std::vector<Vec3d>> blockers)
    : rays_(buildScene(blockers)) {
  for (const Emitter& e : emitters)
    samplers_.emplace_back(e);
  for (const std::vector<Vec3d>& b : blockers)
    for (const Vec3d& p : b)
      sceneScale_ = std::max(sceneScale_, maxAbsComponent(p));
}

struct MonteCarloDirect::Chunk {
  std::vector<double> value;        // unshadowed contribution of each sample
  std::vector<std::int64_t> rayOf;  // its shadow ray, or -1 (value 0, not traced)
  std::vector<ShadowRay> rays;
  std::vector<std::uint8_t> blocked;
};

void MonteCarloDirect::drawChunk(int emitter, const Vec3d& x, const Vec3d& n,
                                 const CounterRandom& random, std::uint64_t first,
                                 std::uint64_t count, Chunk& chunk) const {
  const EmitterAreaSampler& sampler = samplers_[static_cast<std::size_t>(emitter)];
  const double tolerance = shadowPlaneTolerance(std::max(sceneScale_, maxAbsComponent(x)));
  chunk.value.assign(count, 0.0);
  chunk.rayOf.assign(count, -1);
  chunk.rays.clear();
  if (!(sampler.area() > 0)) return;
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint64_t c = 3 * (first + k);
    const Vec3d y = sampler.sample(random.unit(c), random.unit(c + 1), random.unit(c + 2));
    const Vec3d d = y - x;
    const double r2 = lengthSquared(d);
    const double r = std::sqrt(r2);
    const double cosX = dot(n, d) / r, cosY = -dot(sampler.normal(), d) / r;
    if (!(cosX > 0 && cosY > 0)) continue;
    chunk.value[k] = sampler.radiance() * sampler.area() * cosX * cosY / r2;
    chunk.rayOf[k] = static_cast<std::int64_t>(chunk.rays.size());
    chunk.rays.push_back(cutShadowSegment(x, y, cosX, cosY, tolerance));
  }
  chunk.blocked.assign(chunk.rays.size(), 0);
  rays_.occluded(chunk.rays, chunk.blocked, {}, 0.0);
}

MonteCarloEstimate MonteCarloDirect::emitterIrradiance(int emitter, const Vec3d& x, const Vec3d& n,
                                                       std::uint64_t pointIndex,
                                                       const MonteCarloSettings& settings) const {
  ISOLUX_CHECK_GE(settings.samples, 2u);
  const CounterRandom random(settings.seed, pointIndex, static_cast<std::uint64_t>(emitter));
  // Welford's running mean and sum of squared deviations, in sample order.
  double mean = 0, squares = 0;
  std::uint64_t seen = 0;
  Chunk chunk;
  for (std::uint64_t first = 0; first < settings.samples; first += kChunk) {
    const std::uint64_t count = std::min(kChunk, settings.samples - first);
    drawChunk(emitter, x, n, random, first, count, chunk);
    for (std::uint64_t k = 0; k < count; ++k) {
      const std::int64_t ray = chunk.rayOf[k];
      const double f =
          ray >= 0 && chunk.blocked[static_cast<std::size_t>(ray)] == 0 ? chunk.value[k] : 0.0;
      ++seen;
      const double delta = f - mean;
      mean += delta / static_cast<double>(seen);
      squares += delta * (f - mean);
    }
  }
  const double n1 = static_cast<double>(settings.samples);
  return {mean, std::sqrt(squares / (n1 - 1) / n1)};
}

std::vector<MonteCarloEstimate> MonteCarloDirect::irradiance(
    std::span<const Vec3d> points, std::span<const Vec3d> normals,
    const MonteCarloSettings& settings) const {
  ISOLUX_CHECK(normals.size() == points.size() || normals.size() == 1);
  std::vector<MonteCarloEstimate> out(points.size());
  parallelFor(std::size_t(0), points.size(), [&](std::size_t i) {
    const Vec3d& n = normals.size() == 1 ? normals[0] : normals[i];
    double e = 0, variance = 0;
    for (std::size_t k = 0; k < samplers_.size(); ++k) {
      const MonteCarloEstimate one =
          emitterIrradiance(static_cast<int>(k), points[i], n, i, settings);
      e += one.irradiance;
      variance += one.standardError * one.standardError;
    }
    out[i] = {e, std::sqrt(variance)};
  });
  return out;
}

std::uint64_t MonteCarloDirect::blockedSamples(int emitter, const Vec3d& x, const Vec3d& n,
                                               const MonteCarloSettings& settings,
                                               std::uint64_t* tested) const {
  const CounterRandom random(settings.seed, 0, static_cast<std::uint64_t>(emitter));
  std::uint64_t blocked = 0, traced = 0;
  Chunk chunk;
  for (std::uint64_t first = 0; first < settings.samples; first += kChunk) {
    drawChunk(emitter, x, n, random, first, std::min(kChunk, settings.samples - first), chunk);
    traced += chunk.rays.size();
    blocked +=
        static_cast<std::uint64_t>(std::count(chunk.blocked.begin(), chunk.blocked.end(), 1));
  }
  if (tested) *tested = traced;
  return blocked;
}

}  // namespace isolux
