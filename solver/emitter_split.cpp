#include "solver/emitter_split.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <variant>

#include "core/error.h"
#include "core/polygon.h"
#include "sampling/face_reconstruction.h"

namespace isolux {

namespace {

struct Box {
  Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(const Vec3d& p, double r = 0) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k] - r);
      hi[k] = std::max(hi[k], p[k] + r);
    }
  }
};

double boxDistance(const Box& a, const Box& b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({0.0, a.lo[k] - b.hi[k], b.lo[k] - a.hi[k]});
    d2 += gap * gap;
  }
  return std::sqrt(d2);
}

// A point of the emitter whose foot on the receiver's plane is where its
// light is strongest, roughly: the centroid (the centre, for a disc).
Vec3d centreOf(const Emitter& emitter) {
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) {
    Vec3d c{0, 0, 0};
    for (const Vec3d& v : p->vertices)
      c = c + v;
    return c * (1.0 / static_cast<double>(p->vertices.size()));
  }
  return std::get<DiscEmitter>(emitter).center;
}

}  // namespace

double irradianceUpperBound(const Emitter& emitter, std::span<const Vec3d> receiver) {
  Box r, e;
  for (const Vec3d& v : receiver)
    r.add(v);
  double area, radiance;
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) {
    for (const Vec3d& v : p->vertices)
      e.add(v);
    area = polygonArea(p->vertices);
    radiance = p->radiance;
  } else {
    const DiscEmitter& d = std::get<DiscEmitter>(emitter);
    e.add(d.center, d.radius);
    area = std::numbers::pi * d.radius * d.radius;
    radiance = d.radiance;
  }
  const double dist = boxDistance(r, e);
  // E = L int cos cos / r^2 dA <= L A / d^2, and never more than the whole
  // hemisphere, L pi.
  const double g = dist > 0 ? std::min(std::numbers::pi, area / (dist * dist)) : std::numbers::pi;
  return radiance * g;
}

EmitterSplit splitEmitters(std::span<const Emitter> emitters, std::span<const Vec3d> receiver,
                           double tolerance, const EmitterSplitOptions& options) {
  ISOLUX_CHECK(tolerance > 0);
  EmitterSplit out;
  out.dominantTolerance = tolerance;
  const std::size_t n = emitters.size();
  if (options.grouping == EmitterSplitOptions::kMerged || n <= 1) {
    // One reconstruction of all (with one emitter, that one is dominant).
    for (std::size_t e = 0; e < n; ++e)
      (n == 1 ? out.dominant : out.merged).push_back(e);
    return out;
  }
  if (options.grouping == EmitterSplitOptions::kSeparate) {
    out.dominant.resize(n);
    std::iota(out.dominant.begin(), out.dominant.end(), std::size_t{0});
    return out;
  }

  // Ranking points: a 3 x 3 grid over the bounding rectangle (corners
  // included, so that the lowest total is not overestimated where the face
  // is darkest), and each emitter's own foot point clamped into it.
  const FaceFrame f = faceFrame(receiver);
  std::vector<Vec3d> grid;
  for (double t : {0.0, 0.5, 1.0})
    for (double s : {0.0, 0.5, 1.0})
      grid.push_back(f.point(s, t));
  const Vec3d normals[1] = {f.normal};
  EvaluationCounter counter;
  std::vector<double> total(grid.size(), 0.0), one(grid.size());
  std::vector<double> strength(n, 0.0), upper(n);
  for (std::size_t e = 0; e < n; ++e) {
    irradianceBatch(emitters[e], grid, normals, one, counter);
    double s, t;
    f.local(centreOf(emitters[e]), s, t);
    const double foot = irradiance(
        emitters[e], f.point(std::clamp(s, 0.0, 1.0), std::clamp(t, 0.0, 1.0)), f.normal, counter);
    strength[e] = foot;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      total[k] += one[k];
      strength[e] = std::max(strength[e], one[k]);
    }
    upper[e] = irradianceUpperBound(emitters[e], receiver);
  }
  out.evaluations = counter.counts();
  const double low = out.lowLevel = *std::min_element(total.begin(), total.end());

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return strength[a] > strength[b]; });
  // From the weakest: skipped while within a tenth of the budget at the
  // lowest level, then merged while within mergedShare of that level.
  std::size_t end = n;  // order[0, end) are not yet assigned
  double skippedSum = 0, mergedSum = 0;
  while (end > 1 && skippedSum + upper[order[end - 1]] <= 0.1 * tolerance * low) {
    skippedSum += upper[order[end - 1]];
    out.skipped.push_back(order[--end]);
  }
  while (end > 1 && mergedSum + upper[order[end - 1]] <= options.mergedShare * low) {
    mergedSum += upper[order[end - 1]];
    out.merged.push_back(order[--end]);
  }
  // Too many dominant: the weakest of them are merged too.
  const std::size_t maxDominant = static_cast<std::size_t>(std::max(1, options.maxDominant));
  while (end > maxDominant) {
    mergedSum += upper[order[end - 1]];
    out.merged.push_back(order[--end]);
  }
  out.dominant.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(end));
  std::reverse(out.merged.begin(), out.merged.end());
  std::reverse(out.skipped.begin(), out.skipped.end());

  out.skippedBound = skippedSum;
  if (!out.merged.empty() && low > 0)
    out.mergedAbsolute = std::min(2 * tolerance * mergedSum, 0.5 * tolerance * low);
  if (low > 0) out.dominantTolerance = tolerance - (out.mergedAbsolute + skippedSum) / low;
  ISOLUX_CHECK_GT(out.dominantTolerance, 0.0);
  return out;
}

}  // namespace isolux
