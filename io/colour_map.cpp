// Colour maps (io/colour_map.h): stop tables and linear interpolation.
#include "io/colour_map.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/error.h"

namespace isolux {

namespace {

// viridis at 0, 1/8, ..., 1 (the usual nine-colour palette, #440154 to #fde725).
constexpr Rgb8 kViridis[] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},
                             {44, 114, 142}, {33, 144, 140}, {39, 173, 129},
                             {93, 200, 99},  {170, 220, 50}, {253, 231, 37}};

// ColorBrewer RdBu, from the centre (white) outwards.
constexpr Rgb8 kOver[] = {
    {255, 255, 255}, {253, 219, 199}, {244, 165, 130}, {214, 96, 77}, {178, 24, 43}};
constexpr Rgb8 kUnder[] = {
    {255, 255, 255}, {209, 229, 240}, {146, 197, 222}, {67, 147, 195}, {33, 102, 172}};

// Stops equally spaced on [0, 1]; x already in [0, 1].
Rgb8 interpolate(std::span<const Rgb8> stops, double x) {
  const double position = x * static_cast<double>(stops.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(position), stops.size() - 2);
  const double w = position - static_cast<double>(k);
  Rgb8 c;
  for (int i = 0; i < 3; ++i) {
    const double value = (1 - w) * stops[k][i] + w * stops[k + 1][i];
    c[i] = static_cast<std::uint8_t>(std::lround(value));
  }
  return c;
}

}  // namespace

Rgb8 falseColour(double fraction) {
  if (std::isnan(fraction)) return kOutsideGrey;
  return interpolate(kViridis, std::clamp(fraction, 0.0, 1.0));
}

Rgb8 divergingColour(double relative, double saturation) {
  ISOLUX_CHECK(saturation > 0);
  if (std::isnan(relative)) return kOutsideGrey;
  const double x = std::min(std::abs(relative) / saturation, 1.0);
  return interpolate(relative >= 0 ? std::span<const Rgb8>(kOver) : std::span<const Rgb8>(kUnder),
                     x);
}

}  // namespace isolux
