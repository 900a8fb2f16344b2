// Direct light over one receiver in a scene with occluders (seed
// Sec. 7): the discontinuity mesh of every emitter whose shaft to the
// receiver holds an occluder, each face classified by backprojection, and
// the irradiance reconstructed on the mesh's refined triangulation
// (meshing/shadow_field.h):
//  - in faces lit by every emitter the values come from the seed's
//    structured sampling of the unoccluded irradiance over the whole
//    receiver (sampling/face_reconstruction.h) - no kernel evaluation;
//  - in the other faces from the exact kernel per emitter: unoccluded where
//    the face is lit by it, backprojection where it is in its penumbra,
//    zero where in its umbra.
// A receiver no occluder shadows is simply the structured reconstruction.
//
// EEE events are not traced. A lit face is exact without them (light
// starts to be blocked at an EV or VE event of one occluder); an umbra face
// may hide light seen through a gap between two occluders, so umbra faces
// are sampled like penumbra unless one occluder (one connected group of
// polygons) alone is in the emitter's shaft.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/colour.h"
#include "meshing/candidate_tiles.h"
#include "meshing/discontinuity_mesh.h"
#include "meshing/shadow_field.h"
#include "sampling/face_reconstruction.h"
#include "solver/direct_light.h"
#include "solver/face_mesh.h"

namespace isolux {

struct ShadowedOptions {
  double tolerance = 0.05;  // relative, as everywhere
  DiscontinuityOptions events;
};

struct ShadowedReceiver {
  FaceReconstruction unoccluded;  // the structured reconstruction, emitters summed
  bool shadowed = false;          // some emitter's shaft holds an occluder
  // When shadowed:
  std::optional<DiscontinuityMesh> mesh;
  ShadowField field;
  std::vector<DiscontinuitySegment> segments;
  std::vector<int> shadowingEmitters;        // emitters with occluders in their shafts
  std::uint64_t exactEvaluations = 0;        // kernel or backprojection calls in shadowed faces
  std::vector<std::vector<int>> candidates;  // per emitter, the occluders in its shaft
  std::vector<bool> singleGroup;             // per emitter: one connected occluder at most
  // Per emitter: one candidate covers its whole shaft to the receiver
  // (DirectLight::separated): umbra everywhere, no events traced.
  std::vector<bool> separated;
  // Per mesh face and emitter (face * emitters + emitter): 1 where one
  // connected group alone hides the emitter from the face's interior point.
  // That group's umbra is bounded by its extremal events, all in the mesh,
  // so the whole face is dark: no exact value is needed there.
  std::vector<char> hidden;
  // Per polygon emitter with candidates: those culled per tile of the
  // receiver, so that each exact value culls a short list (they refer to
  // the DirectLight's occluders: `exact` must be given the same light).
  std::vector<CandidateTiles> tiles;
  // Wall-clock seconds of each phase (for report.json and profiling).
  struct Timings {
    double candidates = 0, segments = 0, mesh = 0, classify = 0, field = 0;
  } seconds;

  // The irradiance at a point of the receiver (W/m^2).
  double at(const Vec3d& p) const;

  // The exact irradiance in mesh face `face` at receiver point q (receiver
  // frame), per emitter summed with each emitter's weight (radiance per
  // unit of the emitter's own radiance): weights[e] = 1 gives the
  // luminance the reconstruction was refined on.
  double exact(const DirectLight& light, std::span<const double> weights, int face,
               const Vec2d& q) const;

  // The triangles as cells for writers (shadowed receivers only). Channel c
  // of a node: with `chroma`, chroma[c] x the luminance (exact when every
  // emitter shares one chromaticity); otherwise (chroma empty) the exact
  // irradiance per channel at the node, each emitter weighted by
  // radiances[e][c] / its luminance.
  TriangleMesh cells(const DirectLight& light, std::span<const Rgb> radiances,
                     const std::optional<Rgb>& chroma) const;
};

// A receiving region and the occluder ids of its faces (they never block
// their own light).
struct ShadowedInput {
  std::span<const Vec3d> outer;
  std::span<const std::vector<Vec3d>> holes = {};
  std::span<const int> ids = {};
};

// `unoccluded`: the structured reconstruction of the receiver, every
// emitter summed, as solveDirect gives it.
ShadowedReceiver solveShadowedReceiver(const DirectLight& light, const ShadowedInput& receiver,
                                       FaceReconstruction unoccluded,
                                       const ShadowedOptions& options);
// The same, reconstructing the unoccluded field itself (as solveDirect does).
ShadowedReceiver solveShadowedReceiver(const DirectLight& light, std::span<const Vec3d> receiver,
                                       int receiverId, const ShadowedOptions& options);

}  // namespace isolux
