// Many emitters on one receiver: the few strongest as dominant, each with a
// reconstruction of its own, the rest merged into one simpler interpolant
// of their summed irradiance, the weakest skipped (seed Sec. 7: "a list of
// polynomial representations of the illumination due to the first few most
// powerful emitters, and then combining the subsequent less powerful
// emitters into a simpler interpolant").
//
// Why: one emitter's irradiance on a plane is unimodal, so its structured
// reconstruction finds the maximum and inflections and its bounds rest on
// convexity (seed Sec. 3 to 5). A sum of several is not: the midlines fall
// back to the generic scheme (docs/line-sampling.md), and every node of the
// tensor grid pays for every emitter. Dominant emitters keep the seed's
// structure; the minor ones contribute little, so their sum needs only an
// absolute allowance that is a small part of the budget.
//
// The budget (all in W/m^2 of the luminance). With tau the user's relative
// tolerance, E the total irradiance and L the lowest total found at the
// ranking points (an estimate of min E over the receiver, not a bound):
//  - skipped emitters: the weakest, while their summed upper bound U_S stays
//    within 0.1 tau L; U_S is added to every cell's bound;
//  - merged emitters: the next weakest, while their summed upper bound U_M
//    stays within `mergedShare` L; their interpolant is accepted at the
//    absolute allowance A_M = min(2 tau U_M, tau L / 2);
//  - the rest dominant, strongest first, at most `maxDominant` (the weakest
//    beyond that join the merged ones);
//  - every part's relative tolerance is tau_d = tau - (A_M + U_S) / L, so
//    that the errors add up to at most tau_d E + A_M + U_S <= tau E.
// Upper bounds are rigorous: an emitter of area A at least d from every
// receiver point gives at most L_e min(pi, A / d^2). The ranking is by the
// largest exact value at the ranking points (a 3 x 3 grid over the face's
// bounding rectangle and each emitter's foot point), counted.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/irradiance.h"

namespace isolux {

struct EmitterSplitOptions {
  enum Grouping {
    kDominantPlusMerged,  // the split above (the default)
    kSeparate,            // every emitter dominant, none merged or skipped
    kMerged,              // one reconstruction of every emitter summed
  };
  Grouping grouping = kDominantPlusMerged;
  double mergedShare = 0.1;  // U_M at most this fraction of L
  int maxDominant = 32;      // dominant emitters per receiver, at most
};

struct EmitterSplit {
  // Indices into the emitters given, dominant strongest first.
  std::vector<std::size_t> dominant, merged, skipped;
  double dominantTolerance = 0;  // tau_d, relative, for every part
  double mergedAbsolute = 0;     // A_M, W/m^2 (0 when nothing is merged)
  double skippedBound = 0;       // U_S, W/m^2
  double lowLevel = 0;           // L, W/m^2
  EvaluationCounts evaluations;  // spent ranking
};

// An upper bound of the irradiance (W/m^2) the emitter gives any point of
// the receiving polygon: L_e min(pi, A / d^2), d the distance between the
// two polygons' bounding boxes.
double irradianceUpperBound(const Emitter& emitter, std::span<const Vec3d> receiver);

// The split of `emitters` (every one able to light the receiver, canLight in
// solver/direct.h) for a receiving polygon at relative tolerance `tolerance`.
EmitterSplit splitEmitters(std::span<const Emitter> emitters, std::span<const Vec3d> receiver,
                           double tolerance, const EmitterSplitOptions& options);

}  // namespace isolux
