#include "pipeline/shadows.h"

#include <tbb/parallel_for.h>

#include "core/cancellation.h"
#include "core/parallel.h"
#include "pipeline/occlusion.h"

namespace isolux {

SolveShadows solveShadows(const Scene& scene, std::span<const Receiver> receivers,
                          std::span<const SurfaceSolution> solved, double tolerance,
                          const DiscontinuityOptions& events, const std::function<void()>& done) {
  std::vector<int> emitterSurfaces;
  const DirectLight light = directLightOf(scene, &emitterSurfaces);
  const std::vector<Rgb> radiances = scene.emitterRadiances();
  const std::optional<Rgb> chroma = sharedChromaticity(radiances);
  SolveShadows out;
  out.meshes.resize(receivers.size());
  out.counts.resize(receivers.size());
  std::vector<std::vector<DiscontinuityLine>> lines(receivers.size());
  ShadowedOptions options;
  options.tolerance = tolerance;
  options.events = events;
  withSceneErrors(scene, emitterSurfaces, [&] {
    parallelFor(std::size_t(0), receivers.size(), [&](std::size_t k) {
      throwIfCancelled();
      const Receiver& r = receivers[k];
      std::vector<int> ids(r.faces.begin(), r.faces.end());
      const ShadowedReceiver s =
          solveShadowedReceiver(light, {r.outer, r.holes, ids}, solved[k].field, options);
      if (s.shadowed) {
        out.meshes[k] = s.cells(light, radiances, chroma);
        SolveShadows::Counts& c = out.counts[k];
        c.shadowed = true;
        c.segments = s.mesh->counts().segments;
        c.faces = s.mesh->counts().faces;
        c.triangles = s.field.triangles.size();
        c.unresolved = s.field.unresolved;
        c.evaluations = out.meshes[k]->evaluations;
        for (const DiscontinuitySegment& seg : s.segments) {
          const ReceiverPlane& plane = s.mesh->receiver();
          lines[k].push_back({plane.toWorld(seg.a), plane.toWorld(seg.b),
                              static_cast<int>(seg.type), seg.extremal, seg.emitter, r.id});
        }
      }
      if (done) done();
    });
    return 0;
  });
  for (std::vector<DiscontinuityLine>& l : lines)
    out.lines.insert(out.lines.end(), l.begin(), l.end());
  return out;
}

}  // namespace isolux
