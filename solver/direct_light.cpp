#include "solver/direct_light.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <string>

#include "core/geometry.h"
#include "core/parallel.h"
#include "sampling/irradiance.h"

namespace isolux {

std::vector<Vec3d> emitterHull(const Emitter& emitter) {
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) return p->vertices;
  const DiscEmitter& d = std::get<DiscEmitter>(emitter);
  Vec3d u, v;
  orthonormalBasis(d.normal, u, v);
  const double r = d.radius;
  return {d.center + r * (u + v), d.center + r * (v - u), d.center - r * (u + v),
          d.center + r * (u - v)};
}

DirectLight::DirectLight(std::vector<Emitter> emitters, std::vector<int> emitterIds,
                         OccluderSet occluders)
    : emitters_(std::move(emitters)),
      emitterIds_(std::move(emitterIds)),
      occluders_(std::move(occluders)) {
  emitterIds_.resize(emitters_.size(), -1);
  Bounds scene;
  for (const Occluder& o : occluders_.occluders()) {
    separators_.emplace_back(o.vertices);
    for (const Vec3d& p : o.vertices)
      scene.extend(p);
  }
  separatorEps_ = separatorTolerance(scene);
}

bool DirectLight::separated(int emitter, std::span<const Vec3d> points,
                            std::span<const int> candidates) const {
  const auto* polygon = std::get_if<PolygonEmitter>(&emitters_[static_cast<std::size_t>(emitter)]);
  if (!polygon) return false;
  for (int k : candidates)
    if (separators_[static_cast<std::size_t>(k)].separates(polygon->vertices, points,
                                                           separatorEps_))
      return true;
  return false;
}

std::vector<int> DirectLight::candidates(int emitter, std::span<const Vec3d> points,
                                         std::span<const int> excludedIds) const {
  const std::vector<Vec3d> hull = emitterHull(emitters_[static_cast<std::size_t>(emitter)]);
  const Shaft shaft(hull, points);
  std::vector<int> excluded(excludedIds.begin(), excludedIds.end());
  excluded.push_back(emitterIds_[static_cast<std::size_t>(emitter)]);
  return occluders_.candidates(shaft, excluded);
}

double DirectLight::radiance(int emitter) const {
  return std::visit([](const auto& em) { return em.radiance; },
                    emitters_[static_cast<std::size_t>(emitter)]);
}

OccludedFactor DirectLight::factor(int emitter, const Vec3d& x, const Vec3d& n) const {
  const Emitter& e = emitters_[static_cast<std::size_t>(emitter)];
  const std::vector<int> near = candidates(emitter, std::span<const Vec3d>(&x, 1));
  if (const auto* p = std::get_if<PolygonEmitter>(&e))
    return occludedFactor(*p, x, n, occluders_, near);
  const DiscEmitter& d = std::get<DiscEmitter>(e);
  // The disc lies inside its circumscribed square: if nothing blocks any of
  // the square, nothing blocks the disc.
  if (!near.empty()) {
    const PolygonEmitter square = PolygonEmitter::fromVertices(emitterHull(e), d.radiance);
    if (visibleRegion(square, x, n, occluders_, near).visibility == Visibility::kFull)
      return {discFactor(d, x, n), Visibility::kFull};
    throw UnsupportedOcclusion(
        emitter,
        "is a disc emitter that another surface may shadow: exact occlusion of discs is "
        "not supported; give it as a polygon (e.g. 64 vertices)");
  }
  return {discFactor(d, x, n), Visibility::kFull};
}

double DirectLight::irradiance(const Vec3d& x, const Vec3d& n) const {
  double e = 0;
  for (std::size_t k = 0; k < emitters_.size(); ++k)
    e += radiance(static_cast<int>(k)) * factor(static_cast<int>(k), x, n).factor;
  return e;
}

std::vector<double> DirectLight::irradiance(std::span<const Vec3d> points,
                                            std::span<const Vec3d> normals) const {
  std::vector<double> out(points.size());
  parallelFor(std::size_t(0), points.size(), [&](std::size_t i) {
    out[i] = irradiance(points[i], normals.size() == 1 ? normals[0] : normals[i]);
  });
  return out;
}

}  // namespace isolux
