// The occluders that may block light between one shooter of a radiosity
// solution and its receiving surfaces and elements, by shaft culling
// (meshing/shaft.h; Haines and Wallace, "Shaft culling for efficient
// ray-cast radiosity", 1991). Shared by the visibility strategies that need
// occlusion (solver/radiosity_visibility.h, solver/ray_visibility.h): a
// receiver with no candidate gets the plain kernel, whatever the strategy.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "meshing/occluders.h"
#include "sampling/emitter.h"
#include "solver/radiosity_elements.h"
#include "solver/radiosity_visibility.h"

namespace isolux {

// Every surface as occluders with its index as id: a surface with holes as
// its triangles (occluders are simple polygons without holes).
OccluderSet radiosityOccluders(std::span<const RadiositySurface> surfaces);

class ShotOccluders {
 public:
  // For every receiving surface s (not the shooter's, with elements): the
  // occluders in the shaft of the shooter and s's outer loop
  // (`outlines[s]`), less those whose plane has the shooter and s on one
  // side (a planar occluder there cannot cross a segment between them,
  // which a shaft alone does not see: a lamp just under a ceiling is in the
  // shaft of nearly every pair and blocks almost none). Surfaces in
  // parallel (TBB), the result independent of the thread count; only the
  // surfaces flagged in `receivers` when it is not empty (the others get
  // no candidates: ask only for those). Keeps a reference to the
  // occluders and a copy of the shooter.
  ShotOccluders(const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh,
                const OccluderSet& occluders, std::span<const std::vector<Vec3d>> outlines,
                std::span<const char> receivers = {});

  // The candidates of surface s (empty: nothing blocks it).
  const std::vector<int>& ofSurface(std::size_t surface) const { return near_[surface]; }
  // Those of the receiver's surface that may also block light between the
  // shooter and the receiver (the shaft of its extent, the same plane
  // test).
  std::vector<int> ofReceiver(const ReceivingPoint& receiver) const;
  // A cheaper, coarser test for the same receiver: false when no candidate
  // of its surface overlaps the box around the shooter and the receiver, or
  // every one that does has both on one side of its plane (then nothing
  // can block; true does not mean something does).
  bool mayBlock(const ReceivingPoint& receiver) const;

  const OccluderSet& occluders() const { return occluders_; }

 private:
  const PolygonEmitter shooter_;
  const Bounds shooterBounds_;
  const OccluderSet& occluders_;
  std::vector<std::vector<int>> near_;
};

}  // namespace isolux
