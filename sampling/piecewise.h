// Piecewise polynomial reconstructions of E(t) on [0, 1] (seed Sec. 4.1:
// linear and quadratic pieces, a few multiplies to evaluate).
#pragma once

#include <array>
#include <vector>

namespace isolux {

// One piece on [t0, t1]. In the local coordinate s = (t - t0) / (t1 - t0),
// P(s) = c[0] + c[1] s + c[2] s^2 (c[2] = 0 for degree 1).
struct Segment {
  double t0 = 0, t1 = 0;
  int degree = 1;
  std::array<double, 3> c{};
  double bound = 0;  // bound on |E - P| over the segment, W/m^2 (see line_sampling.h)

  double operator()(double t) const {
    const double s = (t - t0) / (t1 - t0);
    return c[0] + s * (c[1] + s * c[2]);
  }
  // The segment through (t0, e0) and (t1, e1).
  static Segment linear(double t0, double t1, double e0, double e1);
  // The parabola through (t0, e0), (midpoint, em), (t1, e1).
  static Segment quadraticThroughMidpoint(double t0, double t1, double e0, double em, double e1);
  // The parabola through (t0, e0), (tm, em), (t1, e1), t0 < tm < t1.
  static Segment quadraticThrough(double t0, double t1, double e0, double tm, double em, double e1);
};

class PiecewisePolynomial {
 public:
  std::vector<Segment>& segments() { return segments_; }
  const std::vector<Segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }

  // P(t); t outside [first t0, last t1] is clamped.
  double operator()(double t) const;
  // Sorts segments by t0; checks that they tile [0, 1] without gaps.
  void finish();
  double maxBound() const;
  std::vector<double> knots() const;

 private:
  std::vector<Segment> segments_;
};

}  // namespace isolux
