#include "solver/path_tracer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/parallel.h"
#include "solver/shadow_segment.h"

namespace isolux {

namespace {

// Paths traced together (one wavefront: their shadow rays and bounce rays
// go to Embree in batches). Fixed, so that the chunks and the order their
// sums are combined in do not depend on threads.
constexpr std::uint64_t kChunk = 256;
// A path longer than this is cut: its throughput is below rho_max^kMaxDepth
// (for any reflectance < 1 the roulette has ended it long before).
constexpr int kMaxDepth = 1000;
// Quantities per path: direct, indirect, total, each r, g, b, luminance.
constexpr int kQuantities = 12;

RayScene buildScene(std::span<const PathSurface> surfaces) {
  std::vector<RayPolygon> polygons;
  polygons.reserve(surfaces.size());
  for (const PathSurface& s : surfaces)
    polygons.push_back({s.vertices});
  return RayScene(polygons);
}

// A direction about n with density cos(theta) / pi, for two uniforms
// (Malley's method: uniform on the disc, lifted to the hemisphere); `cosine`
// receives cos(theta).
Vec3d cosineDirection(const Vec3d& n, double u1, double u2, double& cosine) {
  Vec3d u, v;
  orthonormalBasis(n, u, v);
  const double r = std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
  cosine = std::sqrt(std::max(0.0, 1 - u1));
  return r * std::cos(phi) * u + r * std::sin(phi) * v + cosine * n;
}

// A point uniform by area on a luminaire's opening, for two uniforms in
// [0, 1): the rectangle's (u, v) directly, a disc's polar (r = R sqrt(u1));
// a point opening is its centre.
Vec3d openingPoint(const LuminaireEmitter& luminaire, double u1, double u2) {
  const LuminousOpening& o = luminaire.opening;
  switch (o.shape) {
    case LuminousOpening::Shape::kRectangle:
      return luminaire.frame.toWorld({(u1 - 0.5) * o.length, (u2 - 0.5) * o.width, 0});
    case LuminousOpening::Shape::kDisc: {
      const double r = 0.5 * o.length * std::sqrt(u1), phi = 2 * std::numbers::pi * u2;
      return luminaire.frame.toWorld({r * std::cos(phi), r * std::sin(phi), 0});
    }
    case LuminousOpening::Shape::kPoint:
      break;
  }
  return luminaire.frame.origin;
}

void addLight(std::array<double, 4>& to, const Rgb& light) {
  to[0] += light.r;
  to[1] += light.g;
  to[2] += light.b;
  to[3] += luminance(light);
}

}  // namespace

// Welford's running mean and sum of squared deviations of each quantity,
// combined across chunks by Chan et al.'s formula.
struct PathTracer::Moments {
  double count = 0;
  std::array<double, kQuantities> mean{}, squares{};

  void add(const std::array<double, kQuantities>& f) {
    ++count;
    for (int q = 0; q < kQuantities; ++q) {
      const double delta = f[q] - mean[q];
      mean[q] += delta / count;
      squares[q] += delta * (f[q] - mean[q]);
    }
  }
  void merge(const Moments& o) {
    if (o.count == 0) return;
    const double total = count + o.count;
    for (int q = 0; q < kQuantities; ++q) {
      const double delta = o.mean[q] - mean[q];
      mean[q] += delta * o.count / total;
      squares[q] += o.squares[q] + delta * delta * count * o.count / total;
    }
    count = total;
  }
  PathPart part(int first) const {
    const auto error = [&](int q) { return std::sqrt(squares[q] / (count - 1) / count); };
    return {{mean[first], mean[first + 1], mean[first + 2]},
            {error(first), error(first + 1), error(first + 2)},
            mean[first + 3],
            error(first + 3)};
  }
};

PathTracer::PathTracer(std::vector<PathEmitter> emitters, std::span<const PathSurface> surfaces,
                       std::vector<LuminaireEmitter> luminaires)
    : luminaires_(std::move(luminaires)), rays_(buildScene(surfaces)) {
  for (const PathEmitter& e : emitters) {
    samplers_.emplace_back(e.shape);
    emitters_.push_back(e.radiance);
  }
  for (const PathSurface& s : surfaces) {
    reflectance_.push_back(s.reflectance);
    for (const Vec3d& p : s.vertices)
      sceneScale_ = std::max(sceneScale_, maxAbsComponent(p));
  }
  for (const LuminaireEmitter& l : luminaires_) {
    ISOLUX_CHECK(l.distribution != nullptr);
    const double extent = 0.5 * std::hypot(l.opening.length, l.opening.width);
    sceneScale_ = std::max(sceneScale_, maxAbsComponent(l.frame.origin) + extent);
  }
}

PathTracer::Moments PathTracer::traceChunk(const Vec3d& x0, const Vec3d& n0,
                                           std::uint64_t pointIndex, std::uint64_t first,
                                           std::uint64_t count,
                                           const PathTracerSettings& settings) const {
  struct Path {
    CounterRandom random;
    Vec3d x, n;
    Rgb throughput;
    std::array<double, 4> direct{}, indirect{};
    bool alive = true;
  };
  std::vector<Path> paths;
  paths.reserve(count);
  for (std::uint64_t k = 0; k < count; ++k)
    paths.push_back({CounterRandom(settings.seed, pointIndex, first + k), x0, n0, grey(1)});

  // Each vertex uses 3 numbers per emitter, 2 for the bounce, 1 for the
  // roulette, then 2 per luminaire, at counters of its own (a scene without
  // luminaires draws what it drew before they were sampled).
  const std::uint64_t emitters = samplers_.size();
  const std::uint64_t luminaires = luminaires_.size();
  const std::uint64_t perVertex = 3 * emitters + 3 + 2 * luminaires;
  std::vector<ShadowRay> shadows;
  std::vector<std::uint8_t> blocked;
  struct Light {
    std::size_t path;
    Rgb value;
  };
  std::vector<Light> lights;
  std::vector<Ray> bounces;
  std::vector<RayHit> hits;
  std::vector<std::size_t> bouncing;
  const int maxDepth =
      settings.maxBounces < 0 ? kMaxDepth : std::min(settings.maxBounces, kMaxDepth);
  for (int depth = 0;; ++depth) {
    const std::uint64_t base = static_cast<std::uint64_t>(depth) * perVertex;
    // Next-event estimation: every emitter, once, from every live vertex.
    shadows.clear();
    lights.clear();
    for (std::size_t p = 0; p < paths.size(); ++p) {
      const Path& path = paths[p];
      if (!path.alive) continue;
      const double tolerance = shadowPlaneTolerance(std::max(sceneScale_, maxAbsComponent(path.x)));
      for (std::uint64_t e = 0; e < emitters; ++e) {
        const EmitterAreaSampler& sampler = samplers_[e];
        if (!(sampler.area() > 0)) continue;
        const std::uint64_t c = base + 3 * e;
        const Vec3d y =
            sampler.sample(path.random.unit(c), path.random.unit(c + 1), path.random.unit(c + 2));
        const Vec3d d = y - path.x;
        const double r2 = lengthSquared(d), r = std::sqrt(r2);
        const double cosX = dot(path.n, d) / r, cosY = -dot(sampler.normal(), d) / r;
        if (!(cosX > 0 && cosY > 0)) continue;
        const double geometry = sampler.area() * cosX * cosY / r2;
        lights.push_back({p, path.throughput * emitters_[e] * geometry});
        shadows.push_back(cutShadowSegment(path.x, y, cosX, cosY, tolerance));
      }
      // Each luminaire: a point of its opening, I(w) cos(theta_x) / r^2
      // (the header's estimator; the opening's pdf 1 / A cancels its area).
      for (std::uint64_t l = 0; l < luminaires; ++l) {
        const LuminaireEmitter& luminaire = luminaires_[l];
        const std::uint64_t c = base + 3 * emitters + 3 + 2 * l;
        const Vec3d y = openingPoint(luminaire, path.random.unit(c), path.random.unit(c + 1));
        const Vec3d d = y - path.x;
        const double r2 = lengthSquared(d), r = std::sqrt(r2);
        const double cosX = dot(path.n, d) / r;
        if (!(r2 > 0 && cosX > 0)) continue;
        const Frame& f = luminaire.frame;
        const Vec3d emitted{-dot(d, f.u), -dot(d, f.v), -dot(d, f.w)};
        const double intensity = luminaire.scale * luminaire.distribution->intensity(emitted);
        if (!(intensity > 0)) continue;
        const double cosE = std::abs(dot(f.w, d)) / r;
        lights.push_back({p, path.throughput * (intensity * cosX / r2)});
        shadows.push_back(cutShadowSegment(path.x, y, cosX, cosE, tolerance));
      }
    }
    blocked.assign(shadows.size(), 0);
    rays_.occluded(shadows, blocked, {}, 0.0);
    for (std::size_t k = 0; k < lights.size(); ++k) {
      if (blocked[k]) continue;
      Path& path = paths[lights[k].path];
      addLight(depth == 0 ? path.direct : path.indirect, lights[k].value);
    }
    if (depth >= maxDepth) break;

    // The bounce: a cosine-weighted direction from every live vertex.
    bounces.clear();
    bouncing.clear();
    for (std::size_t p = 0; p < paths.size(); ++p) {
      const Path& path = paths[p];
      if (!path.alive) continue;
      const std::uint64_t c = base + 3 * emitters;
      double cosine = 0;
      const Vec3d direction =
          cosineDirection(path.n, path.random.unit(c), path.random.unit(c + 1), cosine);
      const double tolerance = shadowPlaneTolerance(std::max(sceneScale_, maxAbsComponent(path.x)));
      bounces.push_back({path.x, direction, tolerance / std::max(cosine, 1.0 / 16)});
      bouncing.push_back(p);
    }
    if (bounces.empty()) break;
    hits.resize(bounces.size());
    rays_.intersect(bounces, hits);
    for (std::size_t k = 0; k < bounces.size(); ++k) {
      Path& path = paths[bouncing[k]];
      const RayHit& hit = hits[k];
      // Escaped, or arrived at a back face: no light comes back that way.
      if (!hit.hit() || !(dot(hit.normal, bounces[k].direction) < 0)) {
        path.alive = false;
        continue;
      }
      path.x = hit.point;
      path.n = hit.normal;
      path.throughput = path.throughput * reflectance_[static_cast<std::size_t>(hit.polygon)];
      double survive = maxChannel(path.throughput);
      if (depth + 1 >= settings.rouletteAfter && survive < 1) {
        if (!(path.random.unit(base + 3 * emitters + 2) < survive)) {
          path.alive = false;
          continue;
        }
        path.throughput = path.throughput * (1 / survive);
      }
      if (!(survive > 0)) path.alive = false;
    }
  }

  // Each path's direct, indirect and total light, in path order.
  Moments moments;
  for (const Path& path : paths) {
    std::array<double, kQuantities> f{};
    for (int c = 0; c < 4; ++c) {
      f[c] = path.direct[c];
      f[4 + c] = path.indirect[c];
      f[8 + c] = path.direct[c] + path.indirect[c];
    }
    moments.add(f);
  }
  return moments;
}

std::vector<PathEstimate> PathTracer::irradiance(std::span<const Vec3d> points,
                                                 std::span<const Vec3d> normals,
                                                 const PathTracerSettings& settings) const {
  ISOLUX_CHECK(normals.size() == points.size() || normals.size() == 1);
  ISOLUX_CHECK_GE(settings.samples, 2u);
  // Points in parallel, and the chunks of each point in parallel too (a
  // few points with many paths still use every thread); a point's chunks
  // are merged in chunk order.
  const std::uint64_t chunks = (settings.samples + kChunk - 1) / kChunk;
  std::vector<PathEstimate> out(points.size());
  parallelFor(std::size_t(0), points.size(), [&](std::size_t i) {
    const Vec3d& n = normals.size() == 1 ? normals[0] : normals[i];
    std::vector<Moments> parts(chunks);
    parallelFor(std::uint64_t(0), chunks, [&](std::uint64_t c) {
      const std::uint64_t first = c * kChunk;
      parts[c] =
          traceChunk(points[i], n, i, first, std::min(kChunk, settings.samples - first), settings);
    });
    Moments all;
    for (const Moments& part : parts)
      all.merge(part);
    out[i] = {all.part(0), all.part(4), all.part(8)};
  });
  return out;
}

}  // namespace isolux
