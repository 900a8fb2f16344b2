#include "solver/direct.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <variant>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/parallel.h"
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

// A receiver's reconstruction as parts, each of a group of emitters
// (indices into the lighting emitters): the structured method's split (one
// part per dominant emitter, one for the merged ones), or the uniform
// method's one grid of every emitter.
struct Parts {
  std::vector<std::vector<std::size_t>> groups;
  std::vector<FaceReconstruction> parts;
};

// The line where the plane of the strongest emitter that reaches the
// receiver's plane within the polygon (some vertex on or behind it) meets
// the receiver's plane: the irradiance falls to zero along it, so the
// tensor grid is aligned with it (reconstructFace's `direction`).
std::optional<Vec3d> kinkDirection(std::span<const Emitter> emitters,
                                   std::span<const Vec3d> polygon, const EmitterSplit& split) {
  const Vec3d n = normalize(newellNormal(polygon));
  const double tol = 1e-9 * polygonDiameter(polygon);
  for (const auto* list : {&split.dominant, &split.merged})
    for (std::size_t e : *list) {
      Vec3d normal, point;
      if (const auto* p = std::get_if<PolygonEmitter>(&emitters[e])) {
        normal = p->normal;
        point = p->vertices[0];
      } else {
        normal = std::get<DiscEmitter>(emitters[e]).normal;
        point = std::get<DiscEmitter>(emitters[e]).center;
      }
      double lowest = 1e300;
      for (const Vec3d& v : polygon)
        lowest = std::min(lowest, dot(normal, v - point));
      const Vec3d line = cross(n, normal);
      if (lowest <= tol && length(line) > 1e-6) return normalize(line);
    }
  return std::nullopt;
}

Parts solveParts(std::span<const Emitter> emitters, const SurfaceInput& receiver,
                 const DirectOptions& options, const EmitterSplit& split) {
  Parts out;
  if (options.method != DirectOptions::kStructured) {
    const int degree = options.method == DirectOptions::kUniformLinear ? 1 : 2;
    const FaceFrame frame = faceFrame(receiver.vertices);
    const UniformGrid g = uniformGrid(frame.width, frame.height, degree, options.budget);
    out.groups.emplace_back(emitters.size());
    std::iota(out.groups[0].begin(), out.groups[0].end(), std::size_t{0});
    out.parts.push_back(uniformFace(emitters, receiver.vertices, g.cellsU, g.cellsV, degree));
    return out;
  }
  for (std::size_t e : split.dominant)
    out.groups.push_back({e});
  if (!split.merged.empty()) out.groups.push_back(split.merged);
  if (out.groups.empty()) {
    out.groups.emplace_back();
    out.parts.push_back(reconstructFace({}, receiver.vertices, {}));
    return out;
  }
  out.parts.resize(out.groups.size());
  const std::optional<Vec3d> kink = kinkDirection(emitters, receiver.vertices, split);
  parallelFor(std::size_t{0}, out.groups.size(), [&](std::size_t g) {
    LineOptions line;
    line.tolerance = split.dominantTolerance;
    const bool merged = !split.merged.empty() && g + 1 == out.groups.size();
    if (merged) line.absolute = split.mergedAbsolute;
    std::vector<Emitter> group;
    for (std::size_t e : out.groups[g])
      group.push_back(emitters[e]);
    // One emitter: its lines through its own maximum.
    out.parts[g] = reconstructFace(group, receiver.vertices, line,
                                   merged ? FaceLines::kMidlines : FaceLines::kThroughMaximum,
                                   kink ? &*kink : nullptr);
    if (options.verifyRounds > 0) out.parts[g].verifyCells(group, line, options.verifyRounds);
  });
  return out;
}

Emitter withRadiance(Emitter e, double radiance) {
  std::visit([radiance](auto& emitter) { emitter.radiance = radiance; }, e);
  return e;
}

double radianceOf(const Emitter& e) {
  return std::visit([](const auto& x) { return x.radiance; }, e);
}

// The channels of one part: its luminance scaled when it holds one emitter
// (E_c = (L_c / Y) E_Y exactly, bounds included), else each emitter's
// geometric factor at the part's nodes (no bound).
std::array<FaceReconstruction, 3> partChannels(const FaceReconstruction& part,
                                               std::span<const std::size_t> group,
                                               std::span<const Emitter> emitters,
                                               std::span<const Rgb> radiances,
                                               EvaluationCounter& counter) {
  std::array<FaceReconstruction, 3> out;
  if (group.size() == 1) {
    const std::size_t e = group[0];
    for (int c = 0; c < 3; ++c)
      out[c] = part.scaled(channel(radiances[e], c) / radianceOf(emitters[e]));
    return out;
  }
  const std::vector<Vec3d> points = part.nodePoints();
  const Vec3d normals[1] = {part.frame().normal};
  std::vector<double> g(points.size());
  std::vector<double> values[3];
  for (auto& v : values)
    v.assign(points.size(), 0.0);
  for (std::size_t e : group) {
    irradianceBatch(withRadiance(emitters[e], 1.0), points, normals, g, counter);
    for (int c = 0; c < 3; ++c) {
      const double l = channel(radiances[e], c);
      for (std::size_t k = 0; k < g.size(); ++k)
        values[c][k] += l * g[k];
    }
  }
  for (int c = 0; c < 3; ++c)
    out[c] = part.withNodeValues(std::move(values[c]));
  return out;
}

// The luminance field and the channels of a receiver from its parts:
// channels scaled from the field when every emitter has one chromaticity,
// else the parts' channels summed on the field's grid, so that the
// channels' luminance is the field.
void assemble(const Parts& parts, const EmitterSplit& split, std::span<const Emitter> emitters,
              std::span<const Rgb> radiances, std::span<const Vec3d> receiver,
              const std::optional<Rgb>& shared, SurfaceSolution& out) {
  out.field = sumOf(parts.parts, split.skippedBound);
  if (shared) {
    for (int c = 0; c < 3; ++c)
      out.channels[c] = out.field.scaled(channel(*shared, c));
    out.sharedChromaticity = true;
    return;
  }
  EvaluationCounter counter;
  std::array<std::vector<FaceReconstruction>, 3> channelParts;
  for (std::size_t g = 0; g < parts.parts.size(); ++g) {
    std::array<FaceReconstruction, 3> c =
        partChannels(parts.parts[g], parts.groups[g], emitters, radiances, counter);
    for (int k = 0; k < 3; ++k)
      channelParts[k].push_back(std::move(c[k]));
  }
  for (int c = 0; c < 3; ++c) {
    // The skipped emitters' bound, in this channel.
    double extra = 0;
    for (std::size_t e : split.skipped)
      extra += irradianceUpperBound(emitters[e], receiver) * channel(radiances[e], c) /
               radianceOf(emitters[e]);
    out.channels[c] = sumOf(channelParts[c], extra);
  }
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
  parallelFor(
      tbb::blocked_range<std::size_t>(0, receivers.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          throwIfCancelled();
          const auto start = std::chrono::steady_clock::now();
          // Only the emitters that can light the receiver (the others'
          // kernel is zero on it).
          std::vector<Emitter> lighting;
          std::vector<Rgb> lightingRadiances;
          std::vector<std::size_t> lightingIndex;
          for (std::size_t e = 0; e < emitters.size(); ++e) {
            if (!canLight(emitters[e], receivers[i].vertices)) continue;
            lightingIndex.push_back(e);
            lighting.push_back(emitters[e]);
            lightingRadiances.push_back(radiances[e]);
          }
          out[i].culledEmitters = emitters.size() - lighting.size();
          EmitterSplit& split = out[i].split;
          if (options.method == DirectOptions::kStructured)
            split =
                splitEmitters(lighting, receivers[i].vertices, options.tolerance, options.split);
          const Parts parts = solveParts(lighting, receivers[i], options, split);
          assemble(parts, split, lighting, lightingRadiances, receivers[i].vertices, shared,
                   out[i]);
          // The split's indices, into the emitters given.
          for (auto* list : {&split.dominant, &split.merged, &split.skipped})
            for (std::size_t& e : *list)
              e = lightingIndex[e];
          out[i].seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          if (options.progress) options.progress(++done, receivers.size());
        }
      });
  return out;
}

}  // namespace isolux
