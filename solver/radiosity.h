// Diffuse interreflection by progressive refinement (Cohen, Chen, Wallace
// and Greenberg, "A progressive refinement approach to fast radiosity image
// generation", SIGGRAPH 1988), on uniform polygon elements so that the
// exact kernel (sampling/irradiance.h) and exact visibility serve.
//
// Discretization (docs/radiosity.md): every surface is cut into small
// triangles (solver/radiosity_elements.h), each of one radiosity. The light
// a shooter j (a uniform polygon of unshot radiosity dB_j, W/m^2) sends to
// element i is the irradiance dE_i = dB_j F_ij at i's centroid, with
// F_ij = G_j(c_i, n_i) / pi the differential-area-to-polygon form factor:
// exact at the centroid (the kernel) and past occluders (the visibility
// strategy, solver/radiosity_visibility.h). Element i keeps dE_i, absorbs
// (1 - rho_i) dE_i A_i and adds rho_i dE_i to its own unshot radiosity.
// The shooter's flux that no element receives, dB_j (A_j - sum_i A_i F_ij),
// escapes (openings; in a closed room, the discretization's deficit).
//
// Shooting order: always the shooter with the most unshot power (the Rec.
// 709 luminance of its unshot flux), with up to shotsPerPass - 1 others of
// at least half its power in the same pass. Stop when, in every channel,
// the unshot flux left is at most `tolerance` times the flux put in.
//
// Energy balance (per channel, exact for the discretization): the flux put
// in (injected) equals absorbed + escaped + unshot, where every term is a
// sum over shots of the quantities above; the report gives the relative
// residual, which only rounding makes non-zero.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/colour.h"
#include "solver/indirect_field.h"
#include "solver/indirect_refinement.h"
#include "solver/radiosity_elements.h"
#include "solver/radiosity_visibility.h"

namespace isolux {

struct RadiosityOptions {
  double elementSize = 0.25;  // the longest element edge, m
  // Stop when unshot flux / injected flux <= tolerance in every channel.
  double tolerance = 1e-3;
  // A safety stop: at most this many shots (0: 1000 per shooter). Only a
  // reflectance very close to 1 gets there; the result then says
  // converged = false.
  long long maxShots = 0;
  // Shooters per pass: the strongest, and up to shotsPerPass - 1 more of
  // at least half its unshot power, shot in one parallel region over the
  // elements (a single shot is too short for a second thread to join;
  // BENCHMARKS.md). 1: classic progressive refinement, one at a time.
  int shotsPerPass = 8;
  // Called after each pass (and once before the first) with the ratio
  // unshot / injected flux reached (the worst channel; the solve stops at
  // `tolerance`) and the shots so far; empty for none. For progress
  // reports: the ratio falls roughly geometrically.
  std::function<void(double unshotRatio, long long shots)> progress;
  // The final gather's progress: the points gathered so far over the
  // refinement's budget of points (refinementPointBudget), in [0, 1],
  // called from the calling thread after each batch of shooters; it ends
  // below 1 when the refinement settles early. Empty for none.
  std::function<void(double fraction)> gatherProgress;
  // The fields: from the final gather of the converged radiosities,
  // refined where they are not linear (solver/indirect_refinement.h), or
  // (false) the classic area-weighted averages of the elements' centroid
  // values at their vertices, as element-meshing radiosity does.
  bool finalGather = true;
  // The gather's finer shooters near its points (GatherChildren,
  // solver/indirect_gather.h): each element cut into gatherSteps x
  // gatherSteps triangles of their own reflected radiosity rho (E_dir +
  // E_ind), E_dir at their centroids (the given direct light, or the
  // emitters' shots), E_ind the element's; gathered from within gatherNear
  // x the element's longest edge. 0: none. 4 x 4 against 2 x 2 (their
  // E_ind from 2 x 2 points either way): office 0.77% against 0.92% RMS in
  // the reflected light (bench/indirect_accuracy.cpp); a desk's leg 22 cm
  // from a partition sees the partition's shade under the desk top, the
  // west wall's top corner the north wall's dark band above the panels'
  // plane (docs/radiosity.md).
  int gatherSteps = 4;
  double gatherNear = 1.5;
  // Far elements taken as clusters in the final gather (GatherClusters,
  // solver/indirect_gather.h); opening 0: every element one by one.
  GatherClusters gatherClusters;
  // The pieces' E_ind gathered from the whole elements rather than their
  // element's: at the centroids of each reflecting element's
  // gatherIndirectSteps^2 triangles (the same cut, coarser), one gather
  // before the refinement's, each piece taking the value at the nearest of
  // its element's points (E_ind is smooth; the direct light that sets the
  // pieces apart is at their own centroids). Skipped when that gather would
  // cost more than 0.3 x refinement.maxFactors (a scene of many elements).
  bool gatherPieceIndirect = true;
  int gatherIndirectSteps = 2;
  // The near field's second pass over the refined fields' nodes
  // (NearField, solver/indirect_gather.h); depth 0: none.
  NearField nearField;
  // Each shooter's factors to every element are kept from its first shot
  // for its later ones, up to this many bytes in all (8 per element per
  // shooter: the office's 2,300 shooters 42 MB; the corridor's 8,872
  // elements would need 630 MB and keep the rows of those that shoot
  // first). The results are the same either way; a repeated shooter then
  // costs a pass over its row instead of its factors' kernels and rays.
  std::size_t factorCacheBytes = std::size_t(384) << 20;
  // The gather's refinement; minEdge 0: elementSize / 32.
  IndirectRefinementOptions refinement{.minEdge = 0};
  // Visibility; null: chooseVisibility(surfaces) (the enclosure test, else
  // shadow rays).
  std::shared_ptr<const ElementVisibility> visibility;
  // The final gather's; null: `visibility` when given, else
  // chooseVisibility(surfaces, 4) (shadow rays on 4 x 4 sub-patches).
  std::shared_ptr<const ElementVisibility> gatherVisibility;
};

// The direct irradiance on surface `surface` at `point` (W/m^2 per
// channel), e.g. the direct solver's reconstruction (solver/direct.h) or
// exact direct light (solver/direct_light.h). Called concurrently from TBB
// tasks, once per element at its centroid, and with the final gather's
// pieces (gatherSteps > 0) once per piece at its centroid.
using DirectIrradiance = std::function<Rgb(std::size_t surface, const Vec3d& point)>;

// Fluxes in W (per channel), summed over the whole solve.
struct EnergyBalance {
  // What was put in: without a DirectIrradiance, the emitters' flux
  // sum M A (M = pi L); with one, the first-bounce reflected flux
  // sum_i rho_i E_direct,i A_i.
  Rgb injected;
  Rgb absorbed;  // sum over shots and elements of (1 - rho_i) dE_i A_i
  Rgb escaped;   // sum over shots of dB_j (A_j - sum_i A_i F_ij)
  Rgb unshot;    // unshot flux left when the solve stopped
  // max over channels with injected > 0 of
  // |injected - (absorbed + escaped + unshot)| / injected.
  double relativeResidual() const;
};

struct IndirectSolution {
  ElementMesh mesh;
  // Per element, at its centroid, W/m^2 per channel:
  std::vector<Rgb> direct;     // direct irradiance E_dir (shot by the emitters, or given)
  std::vector<Rgb> indirect;   // reflected-light irradiance E_ind
  std::vector<Rgb> radiosity;  // B = M + rho (E_dir + E_ind) (M = pi L, emitters only)
  // Per surface: the smooth interpolant of E_ind (solver/indirect_field.h).
  std::vector<IndirectField> fields;
  EnergyBalance balance;
  long long shots = 0;
  // True when every reflectance is zero: no interreflection pass at all
  // (mesh, per-element values and fields empty; shots 0).
  bool skipped = false;
  bool converged = false;  // the tolerance was met (false only at maxShots)
  double unshotRatio = 0;  // max over channels of unshot / injected at the stop
  std::string visibility;  // the strategy's name
  double seconds = 0;      // wall-clock time, the gather included
  // The final gather (all 0 without it): the refinement's points, and
  // those gathered for the pieces' E_ind (RadiosityOptions::
  // gatherPieceIndirect: gatherSteps^2 per element, before the refinement).
  // The near field's second pass (RadiosityOptions::nearField): its
  // rounds and their nodes (evaluated, not gathered).
  struct Gather {
    std::size_t points = 0, pieces = 0, triangles = 0;
    int rounds = 0;
    std::size_t nearPoints = 0;
    int nearRounds = 0;
    bool converged = false;
    double seconds = 0;
    // Factors evaluated (elements, pieces, clusters) and clusters taken
    // whole (RadiosityOptions::gatherClusters), both gathers.
    std::size_t factors = 0, clusters = 0;
  } gather;
};

// Interreflection among `surfaces`.
//  - Without `direct` (null): every emitter surface first shoots its own
//    exitance M = pi L from its whole polygon (exact, no element
//    discretization of the source), so `direct` holds the exact direct
//    irradiance at the centroids and the balance covers all the light.
//  - With `direct`: the emitters do not shoot; every element starts with
//    the unshot radiosity rho_i E_direct(centroid_i) (the first bounce of
//    the caller's direct light), and the balance covers reflected light.
// Either way, emitter surfaces also reflect what reaches them.
IndirectSolution solveIndirect(std::span<const RadiositySurface> surfaces,
                               const RadiosityOptions& options,
                               const DirectIrradiance* direct = nullptr);

}  // namespace isolux
