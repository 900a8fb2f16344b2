// Direct light over a scene's receiving surfaces: one tensor-product
// reconstruction of the irradiance per non-emitting planar polygon (seed
// Sec. 4.2, sampling/face_reconstruction.h), the irradiance of every emitter
// summed. No visibility: the caller guarantees that nothing blocks the light
// (solver/enclosure.h says when that holds).
//
// Colour: E_c = sum_e L_e,c G_e, where G_e is emitter e's geometric factor
// (its irradiance at unit radiance), so every channel shares one geometric
// reconstruction. The sample placement is chosen once per receiver, on the
// Rec. 709 luminance E_Y = sum_e Y(L_e) G_e; then
//  - when every emitter has the same chromaticity (L_e = Y(L_e) c for one
//    colour c, as in every grey scene), E_c = (c_c / Y(c)) E_Y exactly, and
//    each channel is the luminance reconstruction scaled, bounds included;
//  - otherwise each G_e is evaluated at the luminance grid's nodes and the
//    channels' node values are sum_e L_e,c G_e on that same grid. Their
//    cells carry no bound (NaN): the luminance reconstruction's grid and
//    bounds were made for E_Y.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/colour.h"
#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/face_reconstruction.h"
#include "solver/emitter_split.h"

namespace isolux {

// A receiving surface: a valid planar polygon, counter-clockwise seen from
// its front (the side that receives).
struct SurfaceInput {
  std::string name;
  std::vector<Vec3d> vertices;  // m
  double reflectance = 0;       // diffuse reflectance in [0, 1); carried, not used here
};

struct DirectOptions {
  enum Method { kStructured, kUniformLinear, kUniformQuadratic };
  Method method = kStructured;
  // Structured: the relative tolerance of the midline sampling
  // (LineOptions::tolerance, docs/line-sampling.md).
  double tolerance = 0.05;
  // Uniform methods: the number of samples (grid nodes) per face, at most;
  // each sample evaluates every emitter, so a face costs budget x emitters
  // evaluations at most (with one emitter, the two are the same). As in
  // `isolux line --budget`. The cells are chosen by uniformGrid().
  int budget = 0;
  // Structured: how the emitters lighting a receiver are grouped
  // (solver/emitter_split.h): dominant ones each on its own reconstruction,
  // minor ones merged, the weakest skipped. Uniform methods sum every
  // emitter on their one grid.
  EmitterSplitOptions split;
  // Structured: rounds of the whole-face check of each part
  // (FaceReconstruction::verifyCells; 0 = the seed's tensor product as it
  // is).
  int verifyRounds = 4;
  // Called as surfaces finish: `done` of `total` receivers. May be called
  // from several threads at once, and with `done` out of order; empty for
  // none.
  std::function<void(std::size_t done, std::size_t total)> progress;
};

// False when `emitter` cannot light any point of the receiving polygon
// (counter-clockwise from its front): every point of the emitter lies on
// or behind the receiver's plane (below every receiver point's horizon),
// or every receiver vertex lies on or behind the emitter's plane (one-sided
// emission), each within 1e-9 of the two polygons' size (edge-on pairs,
// such as ceiling panels and the ceiling they are set in, whose kernel is
// zero or rounding). Back-face and horizon culling of emitter-receiver
// pairs: such an emitter is left out of the receiver's reconstruction.
bool canLight(const Emitter& emitter, std::span<const Vec3d> receiver);

struct SurfaceSolution {
  // The irradiance's luminance E_Y (for a grey scene, the irradiance); its
  // cells' bounds are proven bounds on |P - E_Y| (sampling/face_bounds.h).
  FaceReconstruction field;
  // E_r, E_g, E_b on field's grid (see the header comment for their bounds).
  std::array<FaceReconstruction, 3> channels;
  // True when the channels are field scaled (one emitter chromaticity).
  bool sharedChromaticity = true;
  // Evaluations spent on the channels beyond field's own (the G_e at the
  // grid's nodes when chromaticities differ); 0 otherwise.
  EvaluationCounts channelEvaluations;
  double seconds = 0;  // wall-clock time of this surface's reconstruction
  // Emitters left out because they cannot light this receiver (canLight).
  std::size_t culledEmitters = 0;
  // How the others were grouped (structured method; indices into the
  // emitters given to solveDirect); its ranking evaluations are not in
  // field's.
  EmitterSplit split;
};

// One reconstruction per receiver, in order, each of the emitters' summed
// irradiance; the receivers are solved in parallel (TBB). Throws Cancelled
// (core/cancellation.h) if cancellation is requested: checked before each
// surface, so a request waits for the surfaces under way. `radiances[e]` is
// emitter e's colour; the emitters' own radiance must be its luminance
// (io/scene.h Scene::emitters() gives them so).
std::vector<SurfaceSolution> solveDirect(std::span<const Emitter> emitters,
                                         std::span<const Rgb> radiances,
                                         std::span<const SurfaceInput> receivers,
                                         const DirectOptions& options);
// The same with every emitter grey (its radiance in every channel).
std::vector<SurfaceSolution> solveDirect(std::span<const Emitter> emitters,
                                         std::span<const SurfaceInput> receivers,
                                         const DirectOptions& options);

// The common chromaticity of the radiances, as the factors c_c / Y(c)
// (exactly 1 for grey), or nothing when two radiances differ in
// chromaticity (relative difference beyond 1e-12).
std::optional<Rgb> sharedChromaticity(std::span<const Rgb> radiances);

// The uniform baseline's grid: cellsU x cellsV equal cells whose
// (cellsU d + 1)(cellsV d + 1) nodes (d the degree, 1 or 2) fit in
// `samples`, with cells as near square as the face's bounding rectangle
// (width x height, m) allows: the largest grid whose cell counts follow the
// aspect ratio; on a face too thin for that, one row of cells along the long
// side. samples >= (d + 1)^2.
struct UniformGrid {
  int cellsU = 1, cellsV = 1;
};
UniformGrid uniformGrid(double width, double height, int degree, long long samples);

}  // namespace isolux
