// The uniform baselines the seed compares structured sampling against
// (Sec. 6), and the dense error measurement every comparison uses.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sampling/line_sampling.h"

namespace isolux {

LineReconstruction uniformLinear(LineFunction& f, int samples) {
  ISOLUX_CHECK_GE(samples, 2);
  LineReconstruction r;
  std::vector<double> v(samples);
  for (int i = 0; i < samples; ++i)
    v[i] = f.value(static_cast<double>(i) / (samples - 1));
  for (int i = 0; i + 1 < samples; ++i) {
    r.poly.segments().push_back(Segment::linear(static_cast<double>(i) / (samples - 1),
                                                static_cast<double>(i + 1) / (samples - 1), v[i],
                                                v[i + 1]));
  }
  r.peak = *std::max_element(v.begin(), v.end());
  r.poly.finish();
  r.evaluations = f.counts();
  return r;
}

LineReconstruction uniformQuadratic(LineFunction& f, int samples) {
  ISOLUX_CHECK_GE(samples, 3);
  ISOLUX_CHECK_EQ(samples % 2, 1);
  LineReconstruction r;
  std::vector<double> v(samples);
  for (int i = 0; i < samples; ++i)
    v[i] = f.value(static_cast<double>(i) / (samples - 1));
  for (int i = 0; i + 2 < samples; i += 2) {
    r.poly.segments().push_back(Segment::quadraticThroughMidpoint(
        static_cast<double>(i) / (samples - 1), static_cast<double>(i + 2) / (samples - 1), v[i],
        v[i + 1], v[i + 2]));
  }
  r.peak = *std::max_element(v.begin(), v.end());
  r.poly.finish();
  r.evaluations = f.counts();
  return r;
}

LineError measureLineError(const LineFunction& f, const PiecewisePolynomial& p, double floor,
                           int points) {
  std::vector<double> ts;
  for (int i = 0; i <= points; ++i)
    ts.push_back(static_cast<double>(i) / points);
  for (const Segment& s : p.segments()) {
    ts.push_back(s.t0);
    ts.push_back(0.5 * (s.t0 + s.t1));
    ts.push_back(0.25 * (3 * s.t0 + s.t1));
    ts.push_back(0.25 * (s.t0 + 3 * s.t1));
  }
  std::vector<double> exact(ts.size());
  double peak = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    exact[i] = f.exactValue(ts[i]);
    peak = std::max(peak, exact[i]);
  }
  LineError e;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const double d = std::abs(p(ts[i]) - exact[i]);
    const double rel = d / std::max({exact[i], floor * peak, 1e-300});
    e.maxAbsolute = std::max(e.maxAbsolute, d);
    if (rel > e.maxRelative) {
      e.maxRelative = rel;
      e.tAtMaxRelative = ts[i];
    }
  }
  return e;
}

std::vector<double> segmentErrors(const LineFunction& f, const PiecewisePolynomial& p,
                                  int pointsPerSegment) {
  std::vector<double> errors;
  for (const Segment& s : p.segments()) {
    double worst = 0;
    for (int i = 0; i <= pointsPerSegment; ++i) {
      const double t = s.t0 + (s.t1 - s.t0) * i / pointsPerSegment;
      worst = std::max(worst, std::abs(s(t) - f.exactValue(t)));
    }
    errors.push_back(worst);
  }
  return errors;
}

}  // namespace isolux
