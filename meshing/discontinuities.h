// The discontinuities of direct light on a receiver's plane (Heckbert 1992,
// "Discontinuity meshing for radiosity"; Lischinski, Tampieri and Greenberg
// 1992): the traces on the receiver's plane of the critical surfaces
// between an emitter and the occluders in its shaft.
//
//  - EV: an emitter vertex v and an occluder edge that is a silhouette seen
//    from v. The wedge is the plane through v and the edge, beyond the edge;
//    its trace is the edge's central projection from v onto the receiver.
//  - VE: an occluder vertex w on the outline seen from an emitter edge, and
//    that edge: the trace is the edge's projection through w.
//  - D0: where an occluder touches or crosses the receiver's plane (the
//    irradiance itself jumps there).
//
// Extremal events (the umbra and penumbra boundaries) are those whose wedge
// plane supports the emitter; the others are interior events of the
// penumbra, where the irradiance's derivatives jump. EEE events (a wedge
// from three edges of two occluders and the emitter, a quadric surface) are
// not traced: see docs/occlusion.md for why the face classification and
// the penumbra's adaptive refinement keep the error bounded without them.
//
// Every trace is a segment on the receiver's plane in the receiver's frame
// (m); segments are clipped to the receiver's bounding rectangle enlarged by
// a margin, not to the polygon itself: the arrangement
// (discontinuity_mesh.h) intersects them with the receiver's boundary
// exactly.
#pragma once

#include <span>
#include <vector>

#include "core/geometry.h"
#include "core/vecmath.h"
#include "meshing/occluders.h"
#include "sampling/emitter.h"

namespace isolux {

enum class EventType { kEV, kVE, kD0 };
const char* eventName(EventType type);  // "EV", "VE", "D0"

struct DiscontinuitySegment {
  Vec2d a, b;  // in the receiver's frame, m
  EventType type = EventType::kEV;
  bool extremal = false;  // an umbra or penumbra boundary
  int emitter = -1;       // the caller's index of the emitter
  int occluder = -1;      // index into the OccluderSet
};

struct DiscontinuityOptions {
  // False: only the extremal events and the D0 lines (fewer faces; the
  // penumbra's refinement then finds the interior derivative jumps itself).
  bool interiorEvents = true;
  // True: only the parts of each trace that are real visual events, where
  // the line from the emitter through the event's feature to the receiver
  // meets no other occluder (discontinuities.cpp visibleParts). False (the
  // default): every trace whole. Off by default because it measured slower
  // where it should help: 100 random boxes under 4 emitters, 20x fewer
  // faces but 2x the time and 14x the unresolved triangles at the vertex
  // limit (BENCHMARKS.md, docs/occlusion.md).
  bool visibleOnly = false;
};

// The receiver: a planar polygon (outer loop counter-clockwise from its
// front, holes clockwise) and the frame its 2D coordinates are in (w along
// the front normal).
struct ReceiverPlane {
  Frame frame;
  std::vector<Vec2d> outer;
  std::vector<std::vector<Vec2d>> holes;

  static ReceiverPlane of(std::span<const Vec3d> outer,
                          std::span<const std::vector<Vec3d>> holes = {});
  Vec3d toWorld(const Vec2d& p) const { return frame.toWorld({p.x, p.y, 0}); }
};

// Every EV, VE and D0 trace of the emitter and the candidate occluders
// (indices into occluders.occluders(), typically those in the shaft of the
// emitter and the receiver, without either) on the receiver.
// `emitterIndex` is copied into the segments.
std::vector<DiscontinuitySegment> discontinuitySegments(const ReceiverPlane& receiver,
                                                        const PolygonEmitter& emitter,
                                                        int emitterIndex,
                                                        const OccluderSet& occluders,
                                                        std::span<const int> candidates,
                                                        const DiscontinuityOptions& options = {});

// D0 lines only (occluders touching or crossing the receiver's plane): they
// are discontinuities whatever the emitter.
std::vector<DiscontinuitySegment> contactSegments(const ReceiverPlane& receiver,
                                                  const OccluderSet& occluders,
                                                  std::span<const int> candidates);

}  // namespace isolux
