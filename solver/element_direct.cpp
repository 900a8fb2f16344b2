#include "solver/element_direct.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <optional>
#include <variant>

#include "core/error.h"
#include "core/parallel.h"
#include "meshing/backprojection.h"
#include "sampling/irradiance.h"
#include "solver/direct.h"
#include "solver/monte_carlo.h"
#include "solver/ray_scene.h"
#include "solver/ray_visibility.h"
#include "solver/shadow_segment.h"

namespace isolux {

namespace {

// What one emitter does to one surface, decided once for all its vertices.
enum class Pair { kCulled, kClear, kShadowable };

// The shadow-ray rule for one emitter: its sub-patches and their centroids.
struct EmitterPatches {
  std::vector<SubPatch> patches;
  std::vector<Vec3d> centroids;
  Vec3d normal;
};

EmitterPatches patchesOf(const Emitter& emitter, int subdivisions) {
  EmitterPatches out;
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) {
    out.patches = subPatches(p->vertices, subdivisions);
    out.normal = p->normal;
  } else {
    // A disc as a 64-gon of its area: only which parts are hidden comes
    // from it; the unblocked kernel stays the disc's.
    const DiscEmitter& d = std::get<DiscEmitter>(emitter);
    out.patches = subPatches(discPolygon(d.center, d.normal, d.radius, 64), subdivisions);
    out.normal = d.normal;
  }
  for (const SubPatch& s : out.patches)
    out.centroids.push_back((s[0] + s[1] + s[2]) / 3.0);
  return out;
}

double kernel(const Emitter& emitter, const Vec3d& x, const Vec3d& n) {
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter))
    return polygonFactor(p->vertices, p->normal, x, n);
  return discFactor(std::get<DiscEmitter>(emitter), x, n);
}

// G of the sub-patches whose shadow ray from x is free (solver/
// ray_visibility.h kSubPatches); `unblocked` is the whole emitter's G.
// `rays` counts the rays traced.
double raysFactor(const EmitterPatches& e, double unblocked, const Vec3d& x, const Vec3d& n,
                  const RayScene& scene, double tolerance, std::uint64_t& rays) {
  thread_local std::vector<ShadowRay> segments;
  thread_local std::vector<std::size_t> patchOf;
  thread_local std::vector<std::uint8_t> blocked;
  segments.clear();
  patchOf.clear();
  for (std::size_t k = 0; k < e.centroids.size(); ++k) {
    const Vec3d d = e.centroids[k] - x;
    const double r = length(d);
    const double cosX = dot(n, d) / r, cosY = -dot(e.normal, d) / r;
    if (!(cosX > 0 && cosY > 0)) continue;
    segments.push_back(cutShadowSegment(x, e.centroids[k], cosX, cosY, tolerance));
    patchOf.push_back(k);
  }
  blocked.assign(segments.size(), 0);
  // Up to 256 segments RayScene traces them in this thread (no nested TBB
  // region that could run another vertex here and reuse the scratch);
  // the default 4 x 4 sub-patches per triangle stay far below.
  ISOLUX_CHECK_LE(segments.size(), std::size_t(256));
  scene.occluded(segments, blocked, {}, 0.0, true);
  rays += segments.size();
  const auto hidden = static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), 1));
  if (hidden == 0) return unblocked;
  // Integrate the smaller set: the free sub-patches, or the whole minus
  // the hidden ones.
  const bool fewHidden = 2 * hidden < e.patches.size();
  double sum = 0;
  std::size_t ray = 0;
  for (std::size_t k = 0; k < e.patches.size(); ++k) {
    const bool isHidden = ray < patchOf.size() && patchOf[ray] == k && blocked[ray++] != 0;
    if (isHidden == fewHidden) sum += polygonFactor(e.patches[k], e.normal, x, n);
  }
  return fewHidden ? std::max(0.0, unblocked - sum) : sum;
}

std::optional<RayScene> blockerScene(const OccluderSet& occluders) {
  std::vector<RayPolygon> polygons;
  for (const Occluder& o : occluders.occluders())
    polygons.push_back({o.vertices});
  return std::optional<RayScene>(std::in_place, polygons);
}

}  // namespace

ElementDirectResult elementDirect(std::span<const RadiositySurface> surfaces,
                                  const ElementMesh& mesh, const DirectLight& light,
                                  std::span<const Rgb> radiances,
                                  std::span<const std::vector<int>> ownIds,
                                  const ElementDirectOptions& options) {
  const std::size_t surfaceCount = mesh.surfaceCount();
  const std::span<const Emitter> emitters = light.emitters();
  ISOLUX_CHECK_EQ(surfaces.size(), surfaceCount);
  ISOLUX_CHECK_EQ(ownIds.size(), surfaceCount);
  ISOLUX_CHECK_EQ(radiances.size(), emitters.size());
  ISOLUX_CHECK_GE(options.subdivisions, 1);
  using Rule = ElementDirectOptions::Visibility;

  // The surface of every vertex (each surface has its own vertices), and
  // where its value is taken (see the header: boundary vertices just
  // inside).
  std::vector<int> surfaceOf(mesh.vertices.size(), -1);
  for (const RadiosityElement& e : mesh.elements)
    for (int v : e.vertices)
      surfaceOf[static_cast<std::size_t>(v)] = e.surface;
  const std::vector<Vec3d> at = vertexEvaluationPoints(mesh);

  // Every (surface, emitter) pair once: culled, clear of occluders, or
  // possibly shadowed.
  ElementDirectResult out;
  std::vector<Pair> pairs(surfaceCount * emitters.size(), Pair::kCulled);
  parallelFor(std::size_t(0), surfaceCount, [&](std::size_t s) {
    for (std::size_t e = 0; e < emitters.size(); ++e) {
      Pair& pair = pairs[s * emitters.size() + e];
      if (!canLight(emitters[e], surfaces[s].outer)) continue;
      pair = options.visibility == Rule::kNone ||
                     light.candidates(static_cast<int>(e), surfaces[s].outer, ownIds[s]).empty()
                 ? Pair::kClear
                 : Pair::kShadowable;
    }
  });
  for (std::size_t s = 0; s < surfaceCount; ++s)
    out.culledEmitters.push_back(static_cast<std::uint64_t>(std::count(
        pairs.begin() + static_cast<std::ptrdiff_t>(s * emitters.size()),
        pairs.begin() + static_cast<std::ptrdiff_t>((s + 1) * emitters.size()), Pair::kCulled)));

  std::optional<RayScene> scene;
  std::vector<EmitterPatches> patches;
  double tolerance = 0;
  if (options.visibility == Rule::kRays) {
    scene = blockerScene(light.occluders());
    double scale = 0;
    for (const Occluder& o : light.occluders().occluders())
      for (const Vec3d& p : o.vertices)
        scale = std::max(scale, maxAbsComponent(p));
    tolerance = shadowPlaneTolerance(scale);
    for (const Emitter& e : emitters)
      patches.push_back(patchesOf(e, options.subdivisions));
  }

  out.vertexIrradiance.assign(mesh.vertices.size(), Rgb{});
  std::vector<std::atomic<std::uint64_t>> evaluations(surfaceCount);
  std::atomic<std::uint64_t> rays{0}, backprojections{0};
  parallelFor(std::size_t(0), mesh.vertices.size(), [&](std::size_t v) {
    const int surface = surfaceOf[v];
    if (surface < 0) return;  // a corner of dropped zero-area triangles only
    const auto s = static_cast<std::size_t>(surface);
    const Vec3d& x = at[v];
    const Vec3d& n = mesh.normals[s];
    Rgb sum;
    std::uint64_t evaluated = 0, traced = 0, exact = 0;
    for (std::size_t e = 0; e < emitters.size(); ++e) {
      const Pair pair = pairs[s * emitters.size() + e];
      if (pair == Pair::kCulled) continue;
      ++evaluated;
      double g = 0;
      if (pair == Pair::kClear) {
        g = kernel(emitters[e], x, n);
      } else if (options.visibility == Rule::kRays) {
        const double unblocked = kernel(emitters[e], x, n);
        if (unblocked > 0) g = raysFactor(patches[e], unblocked, x, n, *scene, tolerance, traced);
      } else {
        ++exact;
        const std::vector<int> near =
            light.candidates(static_cast<int>(e), std::span<const Vec3d>(&x, 1), ownIds[s]);
        const auto* polygon = std::get_if<PolygonEmitter>(&emitters[e]);
        g = polygon ? occludedFactor(*polygon, x, n, light.occluders(), near).factor
                    : light.factor(static_cast<int>(e), x, n).factor;
      }
      sum = sum + radiances[e] * g;
    }
    out.vertexIrradiance[v] = sum;
    evaluations[s].fetch_add(evaluated, std::memory_order_relaxed);
    rays.fetch_add(traced, std::memory_order_relaxed);
    backprojections.fetch_add(exact, std::memory_order_relaxed);
  });
  for (const auto& e : evaluations)
    out.evaluations.push_back(e.load());
  out.shadowRays = rays.load();
  out.backprojections = backprojections.load();
  return out;
}

std::vector<Vec3d> vertexEvaluationPoints(const ElementMesh& mesh) {
  constexpr double kInward = 1e-6;
  std::map<std::pair<int, int>, int> edgeUses;
  for (const RadiosityElement& e : mesh.elements)
    for (std::size_t c = 0; c < 3; ++c) {
      const int a = e.vertices[c], b = e.vertices[(c + 1) % 3];
      ++edgeUses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<Vec3d> out = mesh.vertices;
  std::vector<bool> moved(out.size(), false);
  for (const RadiosityElement& e : mesh.elements)
    for (std::size_t c = 0; c < 3; ++c) {
      const int a = e.vertices[c], b = e.vertices[(c + 1) % 3];
      if (edgeUses[{std::min(a, b), std::max(a, b)}] != 1) continue;
      for (int v : {a, b}) {
        const auto i = static_cast<std::size_t>(v);
        if (moved[i]) continue;
        out[i] = mesh.vertices[i] + kInward * (e.centroid - mesh.vertices[i]);
        moved[i] = true;
      }
    }
  return out;
}

std::vector<Rgb> elementCentroidValues(const ElementMesh& mesh, std::span<const Rgb> vertexValues) {
  ISOLUX_CHECK_EQ(vertexValues.size(), mesh.vertices.size());
  std::vector<Rgb> out;
  out.reserve(mesh.elements.size());
  for (const RadiosityElement& e : mesh.elements) {
    Rgb sum;
    for (int v : e.vertices)
      sum = sum + vertexValues[static_cast<std::size_t>(v)];
    out.push_back(sum * (1.0 / 3.0));
  }
  return out;
}

}  // namespace isolux
