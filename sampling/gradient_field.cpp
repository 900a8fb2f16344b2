#include "sampling/gradient_field.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <utility>

#include "core/error.h"

namespace isolux {

double GradientField::operator()(double s, double t) const {
  s = std::clamp(s, 0.0, 1.0);
  t = std::clamp(t, 0.0, 1.0);
  const Element* e = &elements_[0];
  while (e->child >= 0) {
    const double sm = 0.5 * (e->s0 + e->s1), tm = 0.5 * (e->t0 + e->t1);
    e = &elements_[e->child + (s >= sm ? 1 : 0) + (t >= tm ? 2 : 0)];
  }
  const double x = (s - e->s0) / (e->s1 - e->s0), y = (t - e->t0) / (e->t1 - e->t0);
  return (1 - y) * ((1 - x) * e->corner[0] + x * e->corner[1]) +
         y * ((1 - x) * e->corner[3] + x * e->corner[2]);
}

std::size_t GradientField::leaves() const {
  return static_cast<std::size_t>(std::count_if(elements_.begin(), elements_.end(),
                                                [](const Element& e) { return e.child < 0; }));
}

GradientField gradientFace(std::span<const Emitter> emitters, std::span<const Vec3d> polygon,
                           int budget) {
  ISOLUX_CHECK_GE(budget, 9);
  GradientField g;
  g.frame_ = faceFrame(polygon);
  // Vertex values, each evaluated once (the split points are exact binary
  // fractions, so they are exact keys).
  std::map<std::pair<double, double>, double> values;
  auto value = [&](double s, double t) {
    auto [it, fresh] = values.try_emplace({s, t}, 0.0);
    if (fresh) {
      for (const Emitter& e : emitters)
        it->second += irradiance(e, g.frame_.point(s, t), g.frame_.normal);
      g.evaluations_.values += emitters.size();
    }
    return it->second;
  };
  auto make = [&](double s0, double s1, double t0, double t1) {
    GradientField::Element e{
        s0, s1, t0, t1, {value(s0, t0), value(s1, t0), value(s1, t1), value(s0, t1)}};
    return e;
  };
  auto difference = [](const GradientField::Element& e) {
    const auto [lo, hi] = std::minmax_element(std::begin(e.corner), std::end(e.corner));
    return *hi - *lo;
  };
  using Entry = std::pair<double, int>;  // corner difference, element
  std::priority_queue<Entry> queue;
  auto split = [&](int index) {
    const GradientField::Element parent = g.elements_[index];
    const double sm = 0.5 * (parent.s0 + parent.s1), tm = 0.5 * (parent.t0 + parent.t1);
    const int first = static_cast<int>(g.elements_.size());
    g.elements_[index].child = first;
    // Children in the order operator() expects: +1 for the right half,
    // +2 for the upper half.
    g.elements_.push_back(make(parent.s0, sm, parent.t0, tm));
    g.elements_.push_back(make(sm, parent.s1, parent.t0, tm));
    g.elements_.push_back(make(parent.s0, sm, tm, parent.t1));
    g.elements_.push_back(make(sm, parent.s1, tm, parent.t1));
    for (int k = 0; k < 4; ++k)
      queue.push({difference(g.elements_[first + k]), first + k});
  };
  g.elements_.push_back(make(0, 1, 0, 1));
  split(0);
  // Each split costs at most 5 new vertices.
  const auto limit = static_cast<std::uint64_t>(budget) * std::max<std::size_t>(emitters.size(), 1);
  // Elements narrower than 2^-30 of the face are not split: at a true
  // discontinuity (an emitter piercing the receiver's plane) the corner
  // difference never shrinks, and splitting would go on forever.
  while (!queue.empty() && g.evaluations_.values + 5 * emitters.size() <= limit) {
    const int index = queue.top().second;
    queue.pop();
    const GradientField::Element& e = g.elements_[index];
    if (e.s1 - e.s0 < 0x1p-30 || e.t1 - e.t0 < 0x1p-30) continue;
    split(index);
  }
  return g;
}

}  // namespace isolux
