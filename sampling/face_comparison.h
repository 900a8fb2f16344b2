// The seed's comparison of methods at equal cost on one receiver face
// (Sec. 6): the structured reconstruction, and uniform bilinear, uniform
// biquadratic and radiosity-gradient baselines given as many evaluations
// ("the same number of sample points as the structured solution, plus as
// many additional sample points as function evaluations used in the sample
// placement stage"; the gradient scheme gets at most as many).
#pragma once

#include <cstdint>
#include <span>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/face_error.h"
#include "sampling/line_sampling.h"

namespace isolux {

struct MethodResult {
  std::uint64_t evaluations = 0;
  std::size_t cells = 0;
  FaceError error;
  double seconds = 0;  // wall time of the reconstruction (not of the error raster)
};

struct FaceComparison {
  MethodResult structured, uniformLinear, uniformQuadratic, gradient;
  bool unimodalU = false, unimodalV = false;  // midlines' structure verified
};

// Cells per axis (cu along the frame's width w, cv along its height h) of a
// uniform degree-d grid of near-square cells with at least `evaluations`
// nodes: the equal-cost baseline's grid.
void uniformCellsFor(double evaluations, double w, double h, int degree, int& cu, int& cv);

// raster: pixels per side of the error raster (the issue asks >= 512).
FaceComparison compareOnFace(std::span<const Emitter> emitters, std::span<const Vec3d> polygon,
                             const LineOptions& options, int raster);

}  // namespace isolux
