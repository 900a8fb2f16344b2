// Where a disc emitter's irradiance peaks on a receiver plane (seed Sec. 3.1).
#pragma once

#include <optional>

#include "core/geometry.h"
#include "core/quadratic.h"
#include "sampling/emitter.h"
#include "sampling/irradiance.h"

namespace isolux {

// The seed's Lemma 1: of the isolux spheres through the disc's rim (on each
// of which the axial irradiance E_w = (pi L / 2)(1 - s / R) is constant), the
// smallest that touches the receiver plane in front of the disc touches it
// at the maximum of E_w on that plane. Returns that tangency point, or
// nothing when the plane cuts the disc or lies behind it.
//
// E_w is the irradiance on a receiver parallel to the disc. For a parallel
// receiver this point is the exact maximum of E; for a tilted one it is the
// starting point of discMaximumOnPlane (the seed's Appendix A argues the
// receiver's cosine keeps the function unimodal, not that the maximum stays
// put).
std::optional<Vec3d> discIsoluxTangency(const DiscEmitter& disc, const Plane& receiver);

// The shared last step of the tangency constructions: of the spheres through
// the rim with centres c + s w (s among `candidates`), the smallest whose
// point of contact `touch(s)` lies in front of the disc, as its s.
template <class Touch>
std::optional<double> smallestSphereInFront(const DiscEmitter& disc,
                                            const QuadraticRoots& candidates, Touch touch) {
  std::optional<double> best;
  for (int i = 0; i < candidates.count; ++i) {
    const double s = candidates.root[i];
    // Only the part of a sphere in front of the disc carries its light; the
    // smallest such sphere (smallest s) has the highest E_w.
    if (dot(touch(s) - disc.center, disc.normal) > 0 && (!best || s < *best)) best = s;
  }
  return best;
}

struct PlaneMaximum {
  Vec3d point;        // position of the maximum of E on the plane
  double irradiance;  // E there, W/m^2
  int iterations;     // Newton iterations after the geometric start
};

// The maximum of E(x, receiver.normal) over the receiver plane: the isolux
// tangency point, polished by safeguarded Newton iterations on the exact
// gradient and Hessian (directional jets). Evaluations go to `counter`.
std::optional<PlaneMaximum> discMaximumOnPlane(const DiscEmitter& disc, const Plane& receiver,
                                               EvaluationCounter& counter);

}  // namespace isolux
