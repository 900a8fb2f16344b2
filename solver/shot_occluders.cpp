#include "solver/shot_occluders.h"

#include <tbb/parallel_for.h>

#include "core/parallel.h"
#include "core/triangulate.h"
#include "meshing/shaft.h"

namespace isolux {

namespace {

// True when every point of `a` and of `b` lies on one side of the plane (or
// on it): a planar occluder in that plane cannot cross a segment between
// them.
bool onOneSide(const Plane& plane, std::span<const Vec3d> a, std::span<const Vec3d> b) {
  bool below = false, above = false;
  for (const auto points : {a, b})
    for (const Vec3d& p : points) {
      const double d = plane.signedDistance(p);
      below = below || d < 0;
      above = above || d > 0;
    }
  return !(below && above);
}

}  // namespace

OccluderSet radiosityOccluders(std::span<const RadiositySurface> surfaces) {
  std::vector<Occluder> occluders;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const RadiositySurface& surface = surfaces[s];
    if (!surface.blocks) continue;
    const int id = static_cast<int>(s);
    if (surface.holes.empty()) {
      occluders.push_back({surface.outer, id});
      continue;
    }
    std::vector<Vec3d> corners = surface.outer;
    for (const auto& hole : surface.holes)
      corners.insert(corners.end(), hole.begin(), hole.end());
    for (const Triangle& t : triangulatePolygon(surface.outer, surface.holes))
      occluders.push_back(
          {{corners[static_cast<std::size_t>(t[0])], corners[static_cast<std::size_t>(t[1])],
            corners[static_cast<std::size_t>(t[2])]},
           id});
  }
  return OccluderSet(std::move(occluders));
}

ShotOccluders::ShotOccluders(const PolygonEmitter& shooter, int shooterSurface,
                             const ElementMesh& mesh, const OccluderSet& occluders,
                             std::span<const std::vector<Vec3d>> outlines,
                             std::span<const char> receivers)
    : shooter_(shooter),
      shooterBounds_(Bounds::of(shooter.vertices)),
      occluders_(occluders),
      near_(mesh.surfaceCount()) {
  parallelFor(std::size_t(0), mesh.surfaceCount(), [&](std::size_t s) {
    if (static_cast<int>(s) == shooterSurface || mesh.elementsOf(s).empty()) return;
    if (!receivers.empty() && !receivers[s]) return;
    const Shaft shaft(shooter.vertices, outlines[s]);
    const int excluded[] = {shooterSurface, static_cast<int>(s)};
    for (int k : occluders.candidates(shaft, excluded))
      if (!onOneSide(occluders.plane(k), shooter.vertices, outlines[s])) near_[s].push_back(k);
  });
}

std::vector<int> ShotOccluders::ofReceiver(const ReceivingPoint& receiver) const {
  std::vector<int> closer;
  const std::vector<int>& near = near_[static_cast<std::size_t>(receiver.surface)];
  if (near.empty()) return closer;
  // Most elements of a partly shadowed surface are still in full light.
  const std::span<const Vec3d> corners = receiver.extent;
  const Shaft shaft(shooter_.vertices, corners);
  for (int k : near)
    if (!onOneSide(occluders_.plane(k), shooter_.vertices, corners) &&
        shaft.mayIntersect(occluders_.occluders()[static_cast<std::size_t>(k)].vertices,
                           occluders_.bounds(k)))
      closer.push_back(k);
  return closer;
}

bool ShotOccluders::mayBlock(const ReceivingPoint& receiver) const {
  const std::vector<int>& near = near_[static_cast<std::size_t>(receiver.surface)];
  if (near.empty()) return false;
  const std::span<const Vec3d> corners = receiver.extent;
  Bounds box = shooterBounds_;
  for (const Vec3d& c : corners)
    box.extend(c);
  for (int k : near)
    if (occluders_.bounds(k).overlaps(box) &&
        !onOneSide(occluders_.plane(k), shooter_.vertices, corners))
      return true;
  return false;
}

}  // namespace isolux
