// Template definitions for sampling/face_error.h.
#pragma once

#include <algorithm>
#include <cmath>

namespace isolux {

template <class Field>
FaceError measureFaceError(const Field& field, const FaceRaster& raster, double floor) {
  FaceError e;
  const std::size_t count = raster.exact.size();
  e.pixels = static_cast<int>(count);
  if (count == 0) return e;
  double exactMax = 0, approxMax = -1;
  std::size_t exactArg = 0, approxArg = 0;
  std::vector<double> approx(count);
  for (std::size_t k = 0; k < count; ++k) {
    // Through the point, where the field can (its frame may differ from the
    // raster's: FaceReconstruction's u can follow an emitter's plane).
    if constexpr (requires { field.at(raster.frame.point(0.0, 0.0)); }) {
      approx[k] = field.at(raster.frame.point(raster.s[k], raster.t[k]));
    } else {
      approx[k] = field(raster.s[k], raster.t[k]);
    }
    if (raster.exact[k] > exactMax) {
      exactMax = raster.exact[k];
      exactArg = k;
    }
    if (approx[k] > approxMax) {
      approxMax = approx[k];
      approxArg = k;
    }
  }
  int over = 0;
  double sum2 = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double rel = std::abs(approx[k] - raster.exact[k]) /
                       std::max({raster.exact[k], floor * exactMax, 1e-300});
    over += rel > 0.1;
    sum2 += rel * rel;
    e.maxRelative = std::max(e.maxRelative, rel);
  }
  e.percentOver10 = 100.0 * over / static_cast<double>(count);
  e.rmsRelative = std::sqrt(sum2 / static_cast<double>(count));
  e.peakPositionError = length(raster.frame.point(raster.s[approxArg], raster.t[approxArg]) -
                               raster.frame.point(raster.s[exactArg], raster.t[exactArg]));
  e.peakValueError = exactMax > 0 ? std::abs(approxMax - exactMax) / exactMax : 0;
  return e;
}

}  // namespace isolux
