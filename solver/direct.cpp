#include "solver/direct.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <variant>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/polygon.h"
#include "sampling/irradiance.h"

namespace isolux {

UniformGrid uniformGrid(double width, double height, int degree, long long samples) {
  ISOLUX_CHECK(degree == 1 || degree == 2);
  ISOLUX_CHECK(width > 0 && height > 0);
  ISOLUX_CHECK_GE(samples, static_cast<long long>((degree + 1) * (degree + 1)));
  const long long d = degree;
  const bool wide = width >= height;
  // ratio >= 1: long side over short side; shortCells along the short side.
  const double ratio = wide ? width / height : height / width;
  long long bestShort = 1, bestLong = 1;
  for (long long shortCells = 1;; ++shortCells) {
    // The most long-side cells that still fit next to shortCells.
    const long long longMax = (samples / (shortCells * d + 1) - 1) / d;
    if (longMax < shortCells) break;
    const double ideal = std::round(
        std::min(ratio * static_cast<double>(shortCells), static_cast<double>(longMax) + 1));
    const long long longCells = std::max<long long>(1, static_cast<long long>(ideal));
    if (longCells > longMax) {
      // A face too thin for square cells: one row, as many as fit.
      if (shortCells == 1) {
        bestShort = 1;
        bestLong = longMax;
      }
      break;
    }
    bestShort = shortCells;
    bestLong = longCells;
  }
  UniformGrid g;
  g.cellsU = static_cast<int>(wide ? bestLong : bestShort);
  g.cellsV = static_cast<int>(wide ? bestShort : bestLong);
  return g;
}

bool canLight(const Emitter& emitter, std::span<const Vec3d> receiver) {
  const Vec3d n = normalize(newellNormal(receiver));
  const Vec3d origin = receiver[0];
  double size = polygonDiameter(receiver);
  // The emitter's highest point over the receiver's plane, its plane and
  // its size.
  double highest;
  Vec3d emitterNormal, emitterPoint;
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) {
    highest = -1e300;
    for (const Vec3d& v : p->vertices)
      highest = std::max(highest, dot(n, v - origin));
    emitterNormal = p->normal;
    emitterPoint = p->vertices[0];
    size = std::max(size, polygonDiameter(p->vertices));
  } else {
    const DiscEmitter& d = std::get<DiscEmitter>(emitter);
    const double c = dot(n, d.normal);
    highest = dot(n, d.center - origin) + d.radius * std::sqrt(std::max(0.0, 1 - c * c));
    emitterNormal = d.normal;
    emitterPoint = d.center;
    size = std::max(size, 2 * d.radius);
  }
  const double tol = 1e-9 * size;
  if (highest <= tol) return false;
  for (const Vec3d& v : receiver)
    if (dot(emitterNormal, v - emitterPoint) > tol) return true;
  return false;
}

namespace {

FaceReconstruction solveOne(std::span<const Emitter> emitters, const SurfaceInput& receiver,
                            const DirectOptions& options) {
  if (options.method == DirectOptions::kStructured) {
    LineOptions line;
    line.tolerance = options.tolerance;
    return reconstructFace(emitters, receiver.vertices, line);
  }
  const int degree = options.method == DirectOptions::kUniformLinear ? 1 : 2;
  const FaceFrame frame = faceFrame(receiver.vertices);
  const UniformGrid g = uniformGrid(frame.width, frame.height, degree, options.budget);
  return uniformFace(emitters, receiver.vertices, g.cellsU, g.cellsV, degree);
}

Emitter withRadiance(Emitter e, double radiance) {
  std::visit([radiance](auto& emitter) { emitter.radiance = radiance; }, e);
  return e;
}

// The channels on the luminance reconstruction's grid: scaled when every
// emitter has one chromaticity, else from each emitter's geometric factor
// at the grid's nodes.
void solveChannels(std::span<const Emitter> emitters, std::span<const Rgb> radiances,
                   const std::optional<Rgb>& shared, SurfaceSolution& out) {
  if (shared) {
    for (int c = 0; c < 3; ++c)
      out.channels[c] = out.field.scaled(channel(*shared, c));
    out.sharedChromaticity = true;
    return;
  }
  const std::vector<Vec3d> points = out.field.nodePoints();
  const Vec3d normals[1] = {out.field.frame().normal};
  std::vector<double> g(points.size());
  std::vector<double> values[3];
  for (auto& v : values)
    v.assign(points.size(), 0.0);
  EvaluationCounter counter;
  for (std::size_t e = 0; e < emitters.size(); ++e) {
    irradianceBatch(withRadiance(emitters[e], 1.0), points, normals, g, counter);
    for (int c = 0; c < 3; ++c) {
      const double l = channel(radiances[e], c);
      for (std::size_t k = 0; k < g.size(); ++k)
        values[c][k] += l * g[k];
    }
  }
  for (int c = 0; c < 3; ++c)
    out.channels[c] = out.field.withNodeValues(std::move(values[c]));
  out.sharedChromaticity = false;
  out.channelEvaluations = counter.counts();
}

}  // namespace

std::optional<Rgb> sharedChromaticity(std::span<const Rgb> radiances) {
  std::optional<Rgb> shared;
  for (const Rgb& l : radiances) {
    const double y = luminance(l);
    ISOLUX_CHECK_GT(y, 0.0);
    const Rgb factors = isGrey(l) ? grey(1.0) : l * (1 / y);
    if (!shared) {
      shared = factors;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const double a = channel(*shared, c), b = channel(factors, c);
      if (std::abs(a - b) > 1e-12 * std::max(std::abs(a), std::abs(b))) return std::nullopt;
    }
  }
  return shared ? shared : grey(1.0);
}

std::vector<SurfaceSolution> solveDirect(std::span<const Emitter> emitters,
                                         std::span<const SurfaceInput> receivers,
                                         const DirectOptions& options) {
  std::vector<Rgb> radiances;
  for (const Emitter& e : emitters)
    radiances.push_back(grey(std::visit([](const auto& x) { return x.radiance; }, e)));
  return solveDirect(emitters, radiances, receivers, options);
}

std::vector<SurfaceSolution> solveDirect(std::span<const Emitter> emitters,
                                         std::span<const Rgb> radiances,
                                         std::span<const SurfaceInput> receivers,
                                         const DirectOptions& options) {
  ISOLUX_CHECK_EQ(emitters.size(), radiances.size());
  const std::optional<Rgb> shared = sharedChromaticity(radiances);
  std::vector<SurfaceSolution> out(receivers.size());
  std::atomic<std::size_t> done{0};
  // One task per surface; each reconstruction batches its own grid (TBB
  // nests the two levels).
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, receivers.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          throwIfCancelled();
          const auto start = std::chrono::steady_clock::now();
          // Only the emitters that can light the receiver (the others'
          // kernel is zero on it).
          std::vector<Emitter> lighting;
          std::vector<Rgb> lightingRadiances;
          for (std::size_t e = 0; e < emitters.size(); ++e) {
            if (!canLight(emitters[e], receivers[i].vertices)) continue;
            lighting.push_back(emitters[e]);
            lightingRadiances.push_back(radiances[e]);
          }
          out[i].culledEmitters = emitters.size() - lighting.size();
          out[i].field = solveOne(lighting, receivers[i], options);
          solveChannels(lighting, lightingRadiances, shared, out[i]);
          out[i].seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (options.progress) options.progress(++done, receivers.size());
        }
      });
  return out;
}

}  // namespace isolux
