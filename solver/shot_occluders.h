// The occluders that may block light between one shooter of a radiosity
// solution and its receiving surfaces and elements, by shaft culling
// (meshing/shaft.h; Haines and Wallace, "Shaft culling for efficient
// ray-cast radiosity", 1991). Shared by the visibility strategies that need
// occlusion (solver/radiosity_visibility.h, solver/ray_visibility.h): a
// receiver with no candidate gets the plain kernel, whatever the strategy.
//
// A receiving surface that one surface in its shaft separates from the
// shooter (meshing/separator.h: a wall between two rooms) receives nothing
// from it at all, without a ray or a backprojection: rooms joined through
// doors are one zone (solver/zones.h), but most of their pairs of surfaces
// are kept apart by a single wall.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "meshing/occluders.h"
#include "meshing/separator.h"
#include "sampling/emitter.h"
#include "solver/radiosity_elements.h"
#include "solver/radiosity_visibility.h"

namespace isolux {

// Every surface as occluders with its index as id: a surface with holes as
// its triangles (occluders are simple polygons without holes).
OccluderSet radiosityOccluders(std::span<const RadiositySurface> surfaces);

// What every shot of one radiosity solution culls with, built once from its
// surfaces.
struct SceneCulling {
  explicit SceneCulling(std::span<const RadiositySurface> surfaces);
  OccluderSet occluders;                     // radiosityOccluders(surfaces)
  std::vector<std::vector<Vec3d>> outlines;  // each surface's outer loop, for surface shafts
  std::vector<Separator> separators;         // each surface's, by index (= occluder id)
  double eps = 0;                            // m, the separators' rounding (scene scale)
};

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
  // no candidates: ask only for those). A surface wholly behind the
  // shooter's plane (or in it, to within the culling's eps), or that one of
  // its candidates separates from the shooter, is hidden, with no
  // candidates.
  // Keeps a reference to the culling and a copy of the shooter.
  ShotOccluders(const PolygonEmitter& shooter, int shooterSurface, const ElementMesh& mesh,
                const SceneCulling& culling, std::span<const char> receivers = {});

  // Whether the whole of surface s is kept from the shooter by one surface
  // (then every factor to it is 0).
  bool hidden(std::size_t surface) const { return hidden_[surface] != 0; }
  // The candidates of surface s (empty: nothing blocks it, or it is
  // hidden).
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
  const SceneCulling& culling_;
  const OccluderSet& occluders_;
  std::vector<std::vector<int>> near_;
  std::vector<char> hidden_;
  bool anySeparates(std::span<const int> candidates, std::span<const Vec3d> receiver) const;
};

}  // namespace isolux
