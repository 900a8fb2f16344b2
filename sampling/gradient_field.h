// The "radiosity gradient" baseline (seed Sec. 2; Cohen et al. 1986): what
// element meshing does today. The face's bounding rectangle is split into
// elements, quadtree-style, wherever the values at an element's corners
// differ most, until an evaluation budget is spent; each element is
// bilinear in its four corner values (T-junctions are not mended, as in
// classic element meshing).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sampling/emitter.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {

class GradientField {
 public:
  struct Element {
    double s0, s1, t0, t1;
    double corner[4];  // values at (s0,t0), (s1,t0), (s1,t1), (s0,t1)
    int child = -1;    // first of four children, or -1 for a leaf
  };

  double operator()(double s, double t) const;
  const FaceFrame& frame() const { return frame_; }
  const EvaluationCounts& evaluations() const { return evaluations_; }
  std::size_t leaves() const;

 private:
  friend GradientField gradientFace(std::span<const Emitter>, std::span<const Vec3d>, int);
  FaceFrame frame_;
  std::vector<Element> elements_;  // elements_[0] is the root
  EvaluationCounts evaluations_;
};

// Starts from 2 x 2 elements and splits the leaf with the largest corner
// difference into four until `budget` value evaluations are spent (corner
// values shared between elements are evaluated once).
GradientField gradientFace(std::span<const Emitter> emitters, std::span<const Vec3d> polygon,
                           int budget);

}  // namespace isolux
