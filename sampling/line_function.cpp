#include "sampling/line_function.h"

#include "core/polygon.h"

#include <cmath>

namespace isolux {

LineFunction::LineFunction(std::span<const Emitter> emitters, const Vec3d& from, const Vec3d& to,
                           const Vec3d& normal)
    : emitters_(emitters), from_(from), to_(to), direction_(to - from), normal_(normal) {}

LineSample LineFunction::sample(double t) {
  LineSample s{t, 0, 0, 0};
  for (const Emitter& e : emitters_) {
    const LineDerivatives d = irradianceAlongLine(e, from_, direction_, normal_, t);
    s.value += d.value;
    s.first += d.first;
    s.second += d.second;
  }
  counts_.derivatives += emitters_.size();
  return s;
}

double LineFunction::value(double t) {
  counts_.values += emitters_.size();
  return irradiance(emitters_, point(t), normal_);
}

LineSample LineSampler::at(double t) {
  auto it = std::lower_bound(cache_.begin(), cache_.end(), t,
                             [](const LineSample& s, double x) { return s.t < x; });
  if (it != cache_.end() && it->t == t) return *it;
  const LineSample s = f_.sample(t);
  maxValue_ = std::max(maxValue_, s.value);
  cache_.insert(it, s);
  return s;
}

std::optional<LineSample> LineSampler::nearest(double target, double lo, double hi) const {
  auto it = std::lower_bound(cache_.begin(), cache_.end(), lo,
                             [](const LineSample& s, double x) { return s.t < x; });
  std::optional<LineSample> best;
  for (; it != cache_.end() && it->t <= hi; ++it)
    if (!best || std::abs(it->t - target) < std::abs(best->t - target)) best = *it;
  return best;
}

std::vector<LineSample> LineSampler::samples() const {
  return cache_;
}

double LineFunction::exactValue(double t) const {
  return irradiance(emitters_, point(t), normal_);
}

bool expectUnimodal(std::span<const Emitter> emitters) {
  if (emitters.size() != 1) return false;
  if (const auto* p = std::get_if<PolygonEmitter>(&emitters[0])) return isConvex(p->vertices);
  return true;
}

}  // namespace isolux
