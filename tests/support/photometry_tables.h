// Known luminous intensity distributions, with their flux in closed form,
// tabulated on the grids of every LM-63 / EULUMDAT symmetry: the oracle of
// the photometry tests (tests/sampling/photometry_test.cpp) and the source
// of the files the reader tests write (tests/io/photometry_files.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "sampling/photometry.h"

namespace isolux::testing {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180;

// first, first + step, ..., last (last included; `last - first` a multiple of step).
inline std::vector<double> angleRange(double first, double last, double step) {
  std::vector<double> out;
  const int n = int(std::lround((last - first) / step));
  for (int i = 0; i <= n; ++i)
    out.push_back(first + i * step);
  return out;
}

// A table as the shared distribution a luminaire holds.
inline std::shared_ptr<const PhotometricDistribution> distributionOf(const CandelaTable& t) {
  return std::make_shared<const PhotometricDistribution>(t);
}

// The table of f(horizontal, vertical) (degrees) on the given knots.
inline CandelaTable tabulate(PhotometricType type, const std::vector<double>& horizontal,
                             const std::vector<double>& vertical,
                             const std::function<double(double, double)>& f) {
  CandelaTable t;
  t.type = type;
  t.horizontalDegrees = horizontal;
  t.verticalDegrees = vertical;
  for (double h : horizontal)
    for (double v : vertical)
      t.candela.push_back(f(h, v));
  return t;
}

// Luminaires of the near-field tests and benchmarks (sampling/luminaire.h):
// no symmetry, light above and below the opening, one value at each pole
// (as a measured luminaire has).
inline CandelaTable asymmetricTable() {
  return tabulate(PhotometricType::kC, angleRange(0, 355, 5), angleRange(0, 180, 2.5),
                  [](double c, double g) {
                    const double s = 1 + 0.5 * std::cos(g * kDeg);
                    const double lobe = 1 + 0.8 * std::sin(g * kDeg) * std::cos((c - 30) * kDeg);
                    return 800 * s * s * lobe * lobe;
                  });
}

// A narrow downlight: a cut-off at 30 degrees, none of it upwards.
inline CandelaTable downlightTable() {
  return tabulate(PhotometricType::kC, {0}, angleRange(0, 90, 2.5), [](double, double g) {
    return g < 30 ? 2000 * std::pow(std::cos(g * 3 * kDeg), 2) : 0.0;
  });
}

// A type B floodlight, laterally symmetric.
inline CandelaTable floodlightTable() {
  return tabulate(PhotometricType::kB, angleRange(0, 90, 5), angleRange(-90, 90, 5),
                  [](double h, double v) {
                    return 1500 * std::pow(std::cos(h * kDeg), 3) * std::cos(v * kDeg) *
                           (1.2 + 0.8 * std::sin(v * kDeg));
                  });
}

// A type C distribution with a symmetry, its value, its exact flux, and the
// horizontal range its reduced table covers.
struct KnownDistribution {
  std::string name;
  PhotometricSymmetry symmetry;
  double firstC, lastC;                           // the reduced table's horizontal range
  double firstGamma, lastGamma;                   // vertical range
  std::function<double(double, double)> candela;  // (C, gamma) in degrees -> cd
  double lumens;                                  // exact, of the continuous function
};

// Every type C symmetry, with distributions that have exactly that symmetry
// (and no more), so that a wrong mirror changes both values and flux:
//   down(g) = cos g on [0, 90];  updown(g) = (1 + cos(g) / 2)^2 on [0, 180];
//   flux of down(g) a(C) = (1/2) int a,  of updown(g) a(C) = (13/6) int a.
inline std::vector<KnownDistribution> knownTypeCDistributions(double i0 = 1000) {
  const auto down = [](double g) { return std::cos(g * kDeg); };
  const auto updown = [](double g) {
    const double s = 1 + 0.5 * std::cos(g * kDeg);
    return s * s;
  };
  // int_0^2pi (1 + 0.8 cos x)^2 dx = 2 pi + 0.64 pi;  of 1 + 0.6 cos^2 = 2.6 pi.
  const double lobe = 2.64 * kPi, quad = 2.6 * kPi;
  const auto lobeAt = [](double c) {
    const double s = 1 + 0.8 * std::cos(c * kDeg);
    return s * s;
  };
  return {
      {"rotational", PhotometricSymmetry::kRotational, 0, 0, 0, 180,
       [=](double, double g) { return i0 * updown(g); }, i0 * 13.0 / 6 * 2 * kPi},
      {"quadrant", PhotometricSymmetry::kQuadrant, 0, 90, 0, 90,
       [=](double c, double g) {
         const double k = std::cos(c * kDeg);
         return i0 * down(g) * (1 + 0.6 * k * k);
       },
       i0 * 0.5 * quad},
      {"bilateral 0-180", PhotometricSymmetry::kBilateral0To180, 0, 180, 0, 90,
       [=](double c, double g) { return i0 * down(g) * lobeAt(c); }, i0 * 0.5 * lobe},
      {"bilateral 90-270", PhotometricSymmetry::kBilateral90To270, 90, 270, 0, 180,
       [=](double c, double g) { return i0 * updown(g) * lobeAt(c - 90); }, i0 * 13.0 / 6 * lobe},
      {"none", PhotometricSymmetry::kNone, 0, 360, 0, 180,
       [=](double c, double g) { return i0 * updown(g) * lobeAt(c - 30); }, i0 * 13.0 / 6 * lobe},
      {"none, upward only", PhotometricSymmetry::kNone, 0, 360, 90, 180,
       [=](double c, double g) { return i0 * std::max(0.0, -down(g)) * lobeAt(c - 30); },
       i0 * 0.5 * lobe},
  };
}

}  // namespace isolux::testing
