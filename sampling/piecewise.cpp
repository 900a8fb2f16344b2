#include "sampling/piecewise.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace isolux {

Segment Segment::linear(double t0, double t1, double e0, double e1) {
  Segment s;
  s.t0 = t0;
  s.t1 = t1;
  s.degree = 1;
  s.c = {e0, e1 - e0, 0};
  return s;
}

Segment Segment::quadraticThroughMidpoint(double t0, double t1, double e0, double em, double e1) {
  // P(0) = e0, P(1/2) = em, P(1) = e1.
  Segment s;
  s.t0 = t0;
  s.t1 = t1;
  s.degree = 2;
  s.c = {e0, 4 * em - 3 * e0 - e1, 2 * (e0 + e1) - 4 * em};
  return s;
}

Segment Segment::quadraticThrough(double t0, double t1, double e0, double tm, double em,
                                  double e1) {
  const double sm = (tm - t0) / (t1 - t0);
  Segment s;
  s.t0 = t0;
  s.t1 = t1;
  s.degree = 2;
  const double c2 = (em - e0 - (e1 - e0) * sm) / (sm * (sm - 1));
  s.c = {e0, e1 - e0 - c2, c2};
  return s;
}

double PiecewisePolynomial::operator()(double t) const {
  ISOLUX_DCHECK(!segments_.empty());
  // Segments are sorted: binary search on t1.
  auto it = std::lower_bound(segments_.begin(), segments_.end(), t,
                             [](const Segment& s, double x) { return s.t1 < x; });
  if (it == segments_.end()) it = segments_.end() - 1;
  const double clamped = std::clamp(t, it->t0, it->t1);
  return (*it)(clamped);
}

void PiecewisePolynomial::finish() {
  std::sort(segments_.begin(), segments_.end(),
            [](const Segment& a, const Segment& b) { return a.t0 < b.t0; });
  for (std::size_t i = 1; i < segments_.size(); ++i)
    ISOLUX_CHECK_LE(std::abs(segments_[i].t0 - segments_[i - 1].t1), 1e-12);
}

double PiecewisePolynomial::maxBound() const {
  double b = 0;
  for (const Segment& s : segments_)
    b = std::max(b, s.bound);
  return b;
}

std::vector<double> PiecewisePolynomial::knots() const {
  std::vector<double> k;
  for (const Segment& s : segments_) {
    if (k.empty()) k.push_back(s.t0);
    if (s.degree == 2) k.push_back(0.5 * (s.t0 + s.t1));
    k.push_back(s.t1);
  }
  return k;
}

}  // namespace isolux
