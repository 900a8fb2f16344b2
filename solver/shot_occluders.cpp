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

SceneCulling::SceneCulling(std::span<const RadiositySurface> surfaces)
    : occluders(radiosityOccluders(surfaces)) {
  Bounds scene;
  for (const RadiositySurface& s : surfaces) {
    outlines.push_back(s.outer);
    // A surface that blocks nothing separates nothing: it keeps the
    // default separator, which never separates.
    separators.push_back(s.blocks ? Separator(s.outer, s.holes) : Separator());
    for (const Vec3d& p : s.outer)
      scene.extend(p);
  }
  eps = separatorTolerance(scene);
}

ShotOccluders::ShotOccluders(const PolygonEmitter& shooter, int shooterSurface,
                             const ElementMesh& mesh, const SceneCulling& culling,
                             std::span<const char> receivers)
    : shooter_(shooter),
      shooterBounds_(Bounds::of(shooter.vertices)),
      culling_(culling),
      occluders_(culling.occluders),
      near_(mesh.surfaceCount()),
      hidden_(mesh.surfaceCount(), 0) {
  const OccluderSet& occluders = culling.occluders;
  const Plane shooterPlane = Plane::throughPoint(shooter.normal, shooter.vertices[0]);
  parallelFor(std::size_t(0), mesh.surfaceCount(), [&](std::size_t s) {
    if (static_cast<int>(s) == shooterSurface || mesh.elementsOf(s).empty()) return;
    if (!receivers.empty() && !receivers[s]) return;
    const std::span<const Vec3d> outline = culling.outlines[s];
    // Wholly behind the shooter's plane, or in it to within rounding
    // (a floor beside another): the kernel is 0 there (at most of the order
    // eps / distance, far below any tolerance).
    if (highest(outline, shooterPlane) <= culling.eps) {
      hidden_[s] = 1;
      return;
    }
    const Shaft shaft(shooter.vertices, outline);
    const int excluded[] = {shooterSurface, static_cast<int>(s)};
    std::vector<int>& near = near_[s];
    for (int k : occluders.candidates(shaft, excluded))
      if (!onOneSide(occluders.plane(k), shooter.vertices, outline)) near.push_back(k);
    if (anySeparates(near, outline)) {
      hidden_[s] = 1;
      near.clear();
    }
  });
}

bool ShotOccluders::anySeparates(std::span<const int> candidates,
                                 std::span<const Vec3d> receiver) const {
  // A surface with holes is several occluders of one id (usually in a
  // row): try each id once where they are.
  int last = -1;
  for (int k : candidates) {
    const int id = occluders_.occluders()[static_cast<std::size_t>(k)].id;
    if (id == last) continue;
    last = id;
    if (culling_.separators[static_cast<std::size_t>(id)].separates(shooter_.vertices, receiver,
                                                                    culling_.eps))
      return true;
  }
  return false;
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
