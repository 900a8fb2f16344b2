// Colour maps for the images of `isolux reproduce` (docs/outputs.md).
//
// falseColour: viridis (van der Walt and Smith, matplotlib 2.0), a
// perceptually uniform map whose lightness rises monotonically from dark
// purple (0) through blue and green to yellow (1), readable in grey scale
// and by colour-blind viewers. Coded as its nine standard sRGB stops at 0,
// 1/8, ..., 1 with linear interpolation between them.
//
// divergingColour: signed relative errors, white at 0, red where the
// reconstruction over-estimates (positive), blue where it under-estimates
// (negative), each side ColorBrewer's RdBu ramp (five stops, linear
// interpolation), saturating at |error| = saturation (default 0.1, the
// seed's 10% metric).
//
// Both return kOutsideGrey for NaN (pixels outside the receiver polygon).
#pragma once

#include <array>
#include <cstdint>

namespace isolux {

using Rgb8 = std::array<std::uint8_t, 3>;

inline constexpr Rgb8 kOutsideGrey = {128, 128, 128};

// fraction = value / max, clamped to [0, 1].
Rgb8 falseColour(double fraction);

// relative = (P - E) / max(E, floor E_max); saturation > 0.
Rgb8 divergingColour(double relative, double saturation = 0.1);

}  // namespace isolux
