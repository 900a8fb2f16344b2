#include "solver/shadowed_direct.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <optional>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "core/cancellation.h"
#include "core/parallel.h"
#include "sampling/irradiance.h"
#include "sampling/line_sampling.h"
#include "solver/direct.h"

namespace isolux {

namespace {

// Connected groups of occluders (polygons sharing an edge) among `members`.
int groupCount(const OccluderSet& occluders, std::span<const int> members) {
  std::vector<int> groups;
  for (int k : members)
    groups.push_back(occluders.group(k));
  std::sort(groups.begin(), groups.end());
  return static_cast<int>(std::unique(groups.begin(), groups.end()) - groups.begin());
}

// Seconds since `start`, restarting it.
double lap(std::chrono::steady_clock::time_point& start) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - start).count();
  start = now;
  return s;
}

}  // namespace

double ShadowedReceiver::at(const Vec3d& p) const {
  if (!shadowed) return unoccluded.at(p);
  const Vec3d l = mesh->receiver().frame.toLocal(p);
  return field.at({l.x, l.y});
}

double ShadowedReceiver::exact(const DirectLight& light, std::span<const double> weights, int face,
                               const Vec2d& q) const {
  const MeshFace& f = mesh->faces()[static_cast<std::size_t>(face)];
  const ReceiverPlane& plane = mesh->receiver();
  const Vec3d p = plane.toWorld(q), n = plane.frame.w;
  double sum = 0;
  for (std::size_t e = 0; e < light.emitters().size(); ++e) {
    if (weights[e] == 0) continue;
    const Emitter& em = light.emitters()[e];
    const Region r = f.regions[e];
    if (r == Region::kUmbra &&
        (singleGroup[e] || separated[e] ||
         hidden[static_cast<std::size_t>(face) * light.emitters().size() + e]))
      continue;
    double g;
    if (r == Region::kLit) {
      g = irradiance(em, p, n) / light.radiance(static_cast<int>(e));
    } else if (const auto* polygon = std::get_if<PolygonEmitter>(&em)) {
      // Only what can block this point: its tile's candidates (a few of
      // them, in a room full of desks). Their projection culls them against
      // the point's own pyramid as it clips them, so a shaft of the point's
      // would only repeat that test.
      g = occludedFactor(*polygon, p, n, light.occluders(), tiles[e].near(q)).factor;
    } else {
      g = light.factor(static_cast<int>(e), p, n).factor;
    }
    sum += weights[e] * light.radiance(static_cast<int>(e)) * g;
  }
  return sum;
}

TriangleMesh ShadowedReceiver::cells(const DirectLight& light, std::span<const Rgb> radiances,
                                     const std::optional<Rgb>& chroma) const {
  TriangleMesh out;
  out.evaluations = unoccluded.evaluations().total() + field.evaluations;
  const ReceiverPlane& plane = mesh->receiver();
  // Per channel, each emitter's weight relative to its luminance.
  std::array<std::vector<double>, 3> weights;
  for (int c = 0; c < 3; ++c)
    for (std::size_t e = 0; e < radiances.size(); ++e) {
      const double l = luminance(radiances[e]);
      weights[static_cast<std::size_t>(c)].push_back(l > 0 ? radiances[e][c] / l : 0);
    }
  std::map<std::pair<int, int>, int> nodeOf;  // (point, face) -> node
  for (const ShadowTriangle& t : field.triangles) {
    TriangleMeshCell cell;
    cell.nodeCount = t.degree == 1 ? 3 : 6;
    cell.errorEstimate = t.errorEstimate;
    const MeshFace& face = mesh->faces()[static_cast<std::size_t>(t.face)];
    cell.region = static_cast<int>(face.combined());
    for (std::size_t e = 0; e < face.regions.size(); ++e) {
      if (face.regions[e] != Region::kLit) {
        cell.emitter = static_cast<int>(e);
        break;
      }
    }
    for (int k = 0; k < cell.nodeCount; ++k) {
      const int point = t.nodes[static_cast<std::size_t>(k)];
      // Midpoint nodes of quadratic triangles are their own; corners are
      // shared within the face.
      const std::pair<int, int> key{point,
                                    k < 3 ? t.face : -1 - static_cast<int>(out.cells.size())};
      auto it = nodeOf.find(key);
      if (it == nodeOf.end()) {
        it = nodeOf.emplace(key, static_cast<int>(out.positions.size())).first;
        const double v = t.values[static_cast<std::size_t>(k)];
        const Vec2d& q = field.points[static_cast<std::size_t>(point)];
        out.positions.push_back(plane.toWorld(q));
        out.irradiance.push_back(v);
        for (int c = 0; c < 3; ++c) {
          const std::size_t ch = static_cast<std::size_t>(c);
          out.channels[ch].push_back(chroma ? (*chroma)[c] * v
                                            : exact(light, weights[ch], t.face, q));
        }
      }
      cell.nodes[static_cast<std::size_t>(k)] = it->second;
    }
    out.cells.push_back(cell);
  }
  return out;
}

ShadowedReceiver solveShadowedReceiver(const DirectLight& light, std::span<const Vec3d> receiver,
                                       int receiverId, const ShadowedOptions& options) {
  DirectOptions direct;
  direct.tolerance = options.tolerance;
  const SurfaceInput input{"", {receiver.begin(), receiver.end()}, 0};
  const int ids[] = {receiverId};
  return solveShadowedReceiver(light, {receiver, {}, ids},
                               solveDirect(light.emitters(), {&input, 1}, direct)[0].field,
                               options);
}

ShadowedReceiver solveShadowedReceiver(const DirectLight& light, const ShadowedInput& receiver,
                                       FaceReconstruction unoccluded,
                                       const ShadowedOptions& options) {
  ShadowedReceiver out{std::move(unoccluded), false, {}, {}, {}, {}, 0, {}, {}, {}, {}, {}, {}};
  auto clock = std::chrono::steady_clock::now();

  const std::size_t emitterCount = light.emitters().size();
  out.candidates.resize(emitterCount);
  out.singleGroup.resize(emitterCount);
  out.separated.resize(emitterCount);
  for (std::size_t e = 0; e < emitterCount; ++e) {
    // An emitter that cannot light the receiver casts no shadow on it.
    if (!canLight(light.emitters()[e], receiver.outer)) continue;
    out.candidates[e] = light.candidates(static_cast<int>(e), receiver.outer, receiver.ids);
    out.singleGroup[e] = groupCount(light.occluders(), out.candidates[e]) <= 1;
    // Hidden whole by one occluder (another room's panel behind a wall):
    // its single region, the whole receiver, is umbra; nothing to trace.
    out.separated[e] = !out.candidates[e].empty() &&
                       light.separated(static_cast<int>(e), receiver.outer, out.candidates[e]);
    if (!out.candidates[e].empty()) out.shadowingEmitters.push_back(static_cast<int>(e));
  }
  out.seconds.candidates = lap(clock);
  if (out.shadowingEmitters.empty()) return out;
  out.shadowed = true;

  // The mesh of every shadowing emitter's events.
  const ReceiverPlane plane = ReceiverPlane::of(receiver.outer, receiver.holes);
  for (int e : out.shadowingEmitters) {
    throwIfCancelled();  // each emitter's events: many occluders' traces
    if (out.separated[static_cast<std::size_t>(e)]) continue;
    const Emitter& em = light.emitters()[static_cast<std::size_t>(e)];
    const std::vector<int>& near = out.candidates[static_cast<std::size_t>(e)];
    // A disc's events are not traced: it must not be shadowed anywhere on
    // the receiver (its faces are classified point by point, which throws).
    std::vector<DiscontinuitySegment> s =
        std::holds_alternative<PolygonEmitter>(em)
            ? discontinuitySegments(plane, std::get<PolygonEmitter>(em), e, light.occluders(), near,
                                    options.events)
            : contactSegments(plane, light.occluders(), near);
    out.segments.insert(out.segments.end(), s.begin(), s.end());
  }
  out.seconds.segments = lap(clock);
  out.tiles.resize(emitterCount);
  for (int e : out.shadowingEmitters)
    if (const auto* polygon =
            std::get_if<PolygonEmitter>(&light.emitters()[static_cast<std::size_t>(e)]);
        polygon && !out.separated[static_cast<std::size_t>(e)])
      out.tiles[static_cast<std::size_t>(e)] = CandidateTiles(
          plane, polygon->vertices, light.occluders(), out.candidates[static_cast<std::size_t>(e)]);
  const Vec3d n = plane.frame.w;
  auto visibility = [&](int e, const Vec3d& p) {
    const std::vector<int>& near = out.candidates[static_cast<std::size_t>(e)];
    if (near.empty()) return Visibility::kFull;
    if (out.separated[static_cast<std::size_t>(e)]) return Visibility::kNone;
    const Emitter& em = light.emitters()[static_cast<std::size_t>(e)];
    // The fragment method's visibility (its areas decide, at 1e-12 of the
    // emitter's) with the candidates of the point's tile: interior points
    // lie well inside their faces.
    if (const auto* polygon = std::get_if<PolygonEmitter>(&em)) {
      const Vec3d l = plane.frame.toLocal(p);
      return occludedFactor(*polygon, p, n, light.occluders(),
                            out.tiles[static_cast<std::size_t>(e)].near({l.x, l.y}))
          .visibility;
    }
    return light.factor(e, p, n).visibility;  // throws for a shadowed disc
  };
  // The mesh (a serial CGAL arrangement and triangulation) and the regions
  // per emitter (their own coarse meshes, classified in parallel) need only
  // the segments: they are built at the same time. seconds.mesh is the
  // time of both; the regions' exception, if any, is rethrown after the
  // mesh is done.
  std::optional<EmitterRegions> regions;
  std::exception_ptr regionsFailed;
  parallelInvoke([&] { out.mesh.emplace(plane, out.segments, static_cast<int>(emitterCount)); },
                 [&] {
                   try {
                     regions.emplace(plane, out.segments, static_cast<int>(emitterCount),
                                     visibility);
                   } catch (...) {
                     regionsFailed = std::current_exception();
                   }
                 });
  if (regionsFailed) std::rethrow_exception(regionsFailed);
  out.seconds.mesh = lap(clock);
  DiscontinuityMesh& mesh = *out.mesh;
  mesh.classify(*regions);

  // Umbra faces hidden by one group alone (EEE events, between two groups,
  // are not traced: an umbra of several groups together may have light
  // through a gap somewhere inside the face, and is refined like penumbra).
  // Events clipped to their visible parts may lack a group's umbra
  // boundary where another group hides it: then only singleGroup decides.
  out.hidden.assign(mesh.faces().size() * emitterCount, 0);
  if (!options.events.visibleOnly) {
    parallelFor(std::size_t{0}, mesh.faces().size(), [&](std::size_t i) {
      throwIfCancelled();
      thread_local std::vector<int> members;
      const MeshFace& f = mesh.faces()[i];
      const Vec3d p = plane.toWorld(f.interior);
      for (std::size_t e = 0; e < emitterCount; ++e) {
        const auto* polygon = std::get_if<PolygonEmitter>(&light.emitters()[e]);
        if (f.regions[e] != Region::kUmbra || out.singleGroup[e] || out.separated[e] ||
            polygon == nullptr)
          continue;
        // The tile's candidates, one group after the other (each group's
        // polygons in index order).
        const std::span<const int> near = out.tiles[e].near(f.interior);
        std::vector<int> groups;
        for (int k : near)
          groups.push_back(light.occluders().group(k));
        std::sort(groups.begin(), groups.end());
        groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
        for (int g : groups) {
          members.clear();
          for (int k : near)
            if (light.occluders().group(k) == g) members.push_back(k);
          if (occludedFactor(*polygon, p, n, light.occluders(), members).visibility ==
              Visibility::kNone) {
            out.hidden[i * emitterCount + e] = 1;
            break;
          }
        }
      }
    });
  }
  out.seconds.classify = lap(clock);

  const std::vector<double> ones(emitterCount, 1.0);
  // Called from several threads at once (reconstructShadowField).
  std::atomic<std::uint64_t> exactCount{0};
  auto value = [&](int face, const Vec2d& q) {
    const MeshFace& f = mesh.faces()[static_cast<std::size_t>(face)];
    if (f.combined() == Region::kLit) return out.unoccluded.at(plane.toWorld(q));
    exactCount.fetch_add(1, std::memory_order_relaxed);
    return out.exact(light, ones, face, q);
  };
  auto umbra = [&](int face) {
    const MeshFace& f = mesh.faces()[static_cast<std::size_t>(face)];
    for (std::size_t e = 0; e < emitterCount; ++e)
      if (f.regions[e] != Region::kUmbra ||
          !(out.singleGroup[e] || out.separated[e] ||
            out.hidden[static_cast<std::size_t>(face) * emitterCount + e]))
        return false;
    return true;
  };
  ShadowFieldOptions fieldOptions;
  fieldOptions.tolerance = options.tolerance;
  double peak = 0;
  for (std::size_t a = 0; a < out.unoccluded.nodesU().size(); ++a)
    for (std::size_t b = 0; b < out.unoccluded.nodesV().size(); ++b)
      peak = std::max(peak, out.unoccluded.node(a, b));
  fieldOptions.referenceMax = peak;
  out.field = reconstructShadowField(mesh, value, umbra, fieldOptions);
  out.exactEvaluations = exactCount.load();
  out.seconds.field = lap(clock);
  return out;
}

}  // namespace isolux
