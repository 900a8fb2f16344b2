// Error of a reconstruction over a receiver face, against the exact kernel
// on a dense raster (issue "face reconstruction"; seed Sec. 6).
//
// Pixels are the centres of an n x n raster over the face's bounding
// rectangle that lie inside the polygon. With E the exact irradiance, P the
// reconstruction and E_max the largest exact pixel value, a pixel's
// relative error is |P - E| / max(E, floor E_max) (floor as for lines, 1e-3
// by default). The seed's metric is the percentage of pixels whose relative
// error exceeds 10% (its "more than 10% difference from the analytically
// generated image"; we take the difference relative to the exact value, so
// that dark regions count as much as bright ones, down to the floor).
#pragma once

#include <span>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/face_reconstruction.h"

namespace isolux {

struct FaceError {
  double percentOver10 = 0;  // % of pixels with relative error > 0.1
  double maxRelative = 0;
  double rmsRelative = 0;
  double peakPositionError = 0;  // m, reconstructed peak pixel to exact peak pixel
  double peakValueError = 0;     // |max P - max E| / max E
  int pixels = 0;
};

// The exact irradiance on the raster (computed once, reused for every
// method compared on the face).
struct FaceRaster {
  FaceFrame frame;
  int n = 0;
  std::vector<double> s, t, exact;  // pixels inside the polygon
};
FaceRaster exactRaster(std::span<const Emitter> emitters, std::span<const Vec3d> polygon, int n);

// Field: anything with double operator()(double s, double t) in the frame's
// local coordinates (FaceReconstruction, GradientField).
template <class Field>
FaceError measureFaceError(const Field& field, const FaceRaster& raster, double floor = 1e-3);

}  // namespace isolux

#include "sampling/face_error_impl.h"
