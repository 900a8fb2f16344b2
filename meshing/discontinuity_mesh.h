// The discontinuity mesh of one receiver: the receiver's boundary and the
// discontinuity segments of its emitters (discontinuities.h) inserted into a
// CGAL Arrangement_2 with exact constructions, each face knowing whether it
// lies on the receiver and, per emitter, whether it is lit, in penumbra or
// in umbra. CGAL stays inside the .cpp; this interface speaks doubles.
//
// Face data lives in the arrangement's extended DCEL and is kept current by
// an arrangement observer: a face split by a new segment hands its data to
// both parts, marked unclassified, so the data is never stale.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry.h"
#include "meshing/backprojection.h"
#include "meshing/discontinuities.h"

namespace isolux {

enum class Region : std::uint8_t { kLit, kPenumbra, kUmbra };
const char* regionName(Region region);  // "lit", "penumbra", "umbra"

// A face of the mesh on the receiver.
struct MeshFace {
  Vec2d interior;               // a point strictly inside, in the receiver's frame (m)
  std::vector<Region> regions;  // per emitter, after classify()
  double area = 0;              // m^2
  // The face's region over all emitters: lit if lit by every one, umbra if
  // in umbra of every one, penumbra otherwise.
  Region combined() const;
};

struct MeshCounts {
  std::size_t vertices = 0, edges = 0, faces = 0;  // faces on the receiver
  std::size_t segments = 0;                        // segments inserted (zero-length ones dropped)
  std::size_t droppedSegments = 0;
};

class EmitterRegions;

class DiscontinuityMesh {
 public:
  // The arrangement of the receiver's boundary and the segments (receiver
  // frame). Zero-length segments (after conversion to exact points) are
  // dropped before insertion. `emitters` is the number of emitters whose
  // regions each face will hold.
  DiscontinuityMesh(const ReceiverPlane& receiver, std::span<const DiscontinuitySegment> segments,
                    int emitters);
  ~DiscontinuityMesh();
  DiscontinuityMesh(DiscontinuityMesh&&) noexcept;
  DiscontinuityMesh& operator=(DiscontinuityMesh&&) noexcept;

  // CGAL's own validity check of the arrangement (is_valid()).
  bool valid() const;
  MeshCounts counts() const;

  // The faces on the receiver, in a fixed order.
  std::span<const MeshFace> faces() const;

  // Sets every face's region per emitter from the visibility of each
  // emitter at the face's interior point (lit: kFull, penumbra: kPartial,
  // umbra: kNone). Faces whose emitter is below the horizon or behind count
  // as lit (nothing blocks; the kernel gives their zero).
  //
  // A face's region for an emitter changes only across that emitter's
  // extremal events and the D0 lines (an interior event lies inside the
  // penumbra, with penumbra on both sides). So per emitter the mesh of
  // those segments alone is built and classified, a few faces, and every
  // face of this mesh takes the region of the face that holds its interior
  // point: the visibility is computed once per region, not once per face.
  // Emitters are classified in parallel (TBB): `visibility` is called from
  // several threads at once; the result does not depend on them.
  void classify(const std::function<Visibility(int emitter, const Vec3d& point)>& visibility);
  // The same from regions classified beforehand (they need only the
  // segments, so they can be found while this mesh is built).
  void classify(const EmitterRegions& regions);
  // The same at every face's own interior point (the oracle of the tests).
  void classifyEachFace(
      const std::function<Visibility(int emitter, const Vec3d& point)>& visibility);

  // The face holding a point of the receiver (receiver frame), or -1 if the
  // point is off the receiver; a point on an edge gets one of the faces
  // beside it.
  int locate(const Vec2d& point) const;

  // A constrained Delaunay triangulation of the receiver whose constraints
  // are the mesh's edges: every triangle lies in one face. Triangles as
  // vertex index triples into `points`, counter-clockwise.
  struct Triangulation {
    std::vector<Vec2d> points;
    std::vector<std::array<int, 3>> triangles;
    std::vector<int> face;  // per triangle, the index of its face
  };
  const Triangulation& triangulation() const;

  const ReceiverPlane& receiver() const;

  // The exact arrangement and triangulation, for meshing/*.cpp only
  // (meshing/discontinuity_mesh_impl.h); refinement (shadow_field.h)
  // inserts points into the triangulation.
  struct Impl;
  Impl& implementation() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Per emitter, the regions (lit, penumbra, umbra) of a receiver: the mesh of
// that emitter's extremal events and the D0 lines alone, each of its faces
// classified at its interior point (see DiscontinuityMesh::classify).
// Emitters are classified in parallel (TBB): `visibility` is called from
// several threads at once, and kept to classify points off these meshes'
// faces later (it must outlive this object); an exception is rethrown for
// the lowest emitter that raised one.
class EmitterRegions {
 public:
  EmitterRegions(const ReceiverPlane& receiver, std::span<const DiscontinuitySegment> segments,
                 int emitters,
                 std::function<Visibility(int emitter, const Vec3d& point)> visibility);
  ~EmitterRegions();
  EmitterRegions(EmitterRegions&&) noexcept;
  EmitterRegions& operator=(EmitterRegions&&) noexcept;

  int emitters() const { return static_cast<int>(meshes_.size()); }
  // The region of `emitter` at a receiver point (receiver frame).
  Region at(int emitter, const Vec2d& point) const;

 private:
  ReceiverPlane receiver_;
  std::vector<DiscontinuityMesh> meshes_;
  std::function<Visibility(int emitter, const Vec3d& point)> visibility_;
};

}  // namespace isolux
