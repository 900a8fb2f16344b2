// The Embree wrapper (solver/ray_scene.h). The only file that includes
// Embree's headers.
#include "solver/ray_scene.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "core/triangulate.h"

namespace isolux {

namespace {

constexpr std::size_t kBlock = 256;  // rays handed to Embree's stream interface at once

struct PolygonPlane {
  Vec3d anchor;  // a vertex of the polygon
  Vec3d normal;  // unit front normal, or zero for a polygon of zero area
};

// Our context: Embree's, then the polygons to pass through. Embree hands
// the filter a pointer to the base, which is the first member.
struct IgnoreContext {
  RTCIntersectContext base;
  const std::vector<int>* triangleToPolygon;
  std::span<const int> ignore;
};

void ignoreFilter(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const IgnoreContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned triangle = RTCHitN_primID(args->hit, args->N, i);
    const int polygon = (*context->triangleToPolygon)[triangle];
    if (std::find(context->ignore.begin(), context->ignore.end(), polygon) != context->ignore.end())
      args->valid[i] = 0;
  }
}

}  // namespace

struct RayScene::State {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<int> triangleToPolygon;
  std::vector<PolygonPlane> planes;
  std::atomic<bool> failed{false};
  std::mutex errorMutex;
  std::string firstError;

  ~State() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  // Embree's error callback: records, never throws.
  static void record(void* self, RTCError code, const char* message) {
    auto* state = static_cast<State*>(self);
    const std::lock_guard lock(state->errorMutex);
    if (state->firstError.empty())
      state->firstError = "error " + std::to_string(static_cast<int>(code)) + ": " +
                          (message ? message : "(no message)");
    state->failed.store(true, std::memory_order_release);
  }

  // Throws the first recorded error, if any; `what` names the call.
  void check(const char* what) {
    if (!failed.load(std::memory_order_acquire)) return;
    const std::lock_guard lock(errorMutex);
    throw std::runtime_error(std::string("Embree: ") + what + " failed: " + firstError);
  }

  void initContext(IgnoreContext& c, std::span<const int> ignore, bool coherent) const {
    rtcInitIntersectContext(&c.base);
    c.base.flags =
        coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    c.triangleToPolygon = &triangleToPolygon;
    c.ignore = ignore;
    if (!ignore.empty()) c.base.filter = &ignoreFilter;
  }

  // Our hit from Embree's: distance and point again in double, on the plane.
  RayHit hitOf(const Ray& ray, const RTCRayHit& r) const {
    RayHit out;
    if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    out.polygon = triangleToPolygon[r.hit.primID];
    const PolygonPlane& plane = planes[static_cast<std::size_t>(out.polygon)];
    out.normal = plane.normal;
    out.t = r.ray.tfar;
    const double facing = dot(plane.normal, ray.direction);
    if (facing != 0) {
      const double t = dot(plane.normal, plane.anchor - ray.origin) / facing;
      if (std::isfinite(t)) out.t = std::clamp(t, ray.tMin, ray.tMax);
    }
    out.point = ray.origin + out.t * ray.direction;
    return out;
  }
};

namespace {

void toEmbree(const Ray& ray, RTCRay& r) {
  r.org_x = static_cast<float>(ray.origin.x);
  r.org_y = static_cast<float>(ray.origin.y);
  r.org_z = static_cast<float>(ray.origin.z);
  r.dir_x = static_cast<float>(ray.direction.x);
  r.dir_y = static_cast<float>(ray.direction.y);
  r.dir_z = static_cast<float>(ray.direction.z);
  r.tnear = static_cast<float>(ray.tMin);
  r.tfar = std::isfinite(ray.tMax) ? static_cast<float>(ray.tMax)
                                   : std::numeric_limits<float>::infinity();
  r.time = 0;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
}

void toEmbree(const Ray& ray, RTCRayHit& r) {
  toEmbree(ray, r.ray);
  r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  r.hit.primID = RTC_INVALID_GEOMETRY_ID;
  r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

}  // namespace

RayScene::RayScene(std::span<const RayPolygon> polygons) : state_(std::make_unique<State>()) {
  State& s = *state_;
  // Triangles first, in double, with each one's polygon.
  std::vector<Vec3d> vertices;
  std::vector<Triangle> triangles;
  s.planes.resize(polygons.size());
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const RayPolygon& polygon = polygons[k];
    const auto first = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), polygon.outer.begin(), polygon.outer.end());
    for (const auto& hole : polygon.holes)
      vertices.insert(vertices.end(), hole.begin(), hole.end());
    const Vec3d n = newellNormal(polygon.outer);
    const double area2 = length(n);
    s.planes[k] = {polygon.outer.empty() ? Vec3d{} : polygon.outer[0],
                   area2 > 0 && std::isfinite(area2) ? n / area2 : Vec3d{}};
    for (Triangle t : triangulatePolygon(polygon.outer, polygon.holes)) {
      for (int& v : t)
        v += first;
      triangles.push_back(t);
      s.triangleToPolygon.push_back(static_cast<int>(k));
    }
  }

  s.device = rtcNewDevice(nullptr);
  if (!s.device) {
    throw std::runtime_error("Embree: rtcNewDevice failed: error " +
                             std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))));
  }
  rtcSetDeviceErrorFunction(s.device, &State::record, &s);
  s.scene = rtcNewScene(s.device);
  s.check("rtcNewScene");
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);
  if (!triangles.empty()) {
    RTCGeometry geometry = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    s.check("rtcNewGeometry");
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          vertices.size()));
    auto* i = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             triangles.size()));
    if (!v || !i) {
      rtcReleaseGeometry(geometry);
      s.check("rtcSetNewGeometryBuffer");
      throw std::runtime_error("Embree: rtcSetNewGeometryBuffer returned no buffer");
    }
    for (std::size_t k = 0; k < vertices.size(); ++k) {
      v[3 * k] = static_cast<float>(vertices[k].x);
      v[3 * k + 1] = static_cast<float>(vertices[k].y);
      v[3 * k + 2] = static_cast<float>(vertices[k].z);
    }
    for (std::size_t k = 0; k < triangles.size(); ++k)
      for (int c = 0; c < 3; ++c)
        i[3 * k + c] = static_cast<unsigned>(triangles[k][c]);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(s.scene, geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it now
    s.check("building the triangle geometry");
  }
  rtcCommitScene(s.scene);
  s.check("rtcCommitScene");
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

std::size_t RayScene::polygonCount() const {
  return state_->planes.size();
}

RayHit RayScene::intersect(const Ray& ray, std::span<const int> ignore) const {
  RayHit hit;
  intersect(std::span(&ray, 1), std::span(&hit, 1), ignore);
  return hit;
}

void RayScene::intersect(std::span<const Ray> rays, std::span<RayHit> hits,
                         std::span<const int> ignore, bool coherent) const {
  ISOLUX_CHECK_EQ(rays.size(), hits.size());
  State& s = *state_;
  parallelFor(tbb::blocked_range<std::size_t>(0, rays.size(), kBlock),
              [&](const tbb::blocked_range<std::size_t>& range) {
                IgnoreContext context;
                s.initContext(context, ignore, coherent);
                RTCRayHit block[kBlock];
                for (std::size_t b = range.begin(); b < range.end(); b += kBlock) {
                  const std::size_t m = std::min(kBlock, range.end() - b);
                  for (std::size_t k = 0; k < m; ++k)
                    toEmbree(rays[b + k], block[k]);
                  rtcIntersect1M(s.scene, &context.base, block, static_cast<unsigned>(m),
                                 sizeof(RTCRayHit));
                  for (std::size_t k = 0; k < m; ++k)
                    hits[b + k] = s.hitOf(rays[b + k], block[k]);
                }
              });
  s.check("rtcIntersect1M");
}

void RayScene::occluded(std::span<const ShadowRay> segments, std::span<std::uint8_t> blocked,
                        std::span<const int> ignore, double endGap, bool coherent) const {
  ISOLUX_CHECK_EQ(segments.size(), blocked.size());
  ISOLUX_CHECK(endGap >= 0 && endGap < 0.5);
  State& s = *state_;
  auto trace = [&](const tbb::blocked_range<std::size_t>& range) {
    IgnoreContext context;
    s.initContext(context, ignore, coherent);
    RTCRay block[kBlock];
    for (std::size_t b = range.begin(); b < range.end(); b += kBlock) {
      const std::size_t m = std::min(kBlock, range.end() - b);
      for (std::size_t k = 0; k < m; ++k) {
        const ShadowRay& g = segments[b + k];
        toEmbree(Ray{g.from, g.to - g.from, endGap, 1 - endGap}, block[k]);
      }
      rtcOccluded1M(s.scene, &context.base, block, static_cast<unsigned>(m), sizeof(RTCRay));
      // Embree marks a blocked ray by setting tfar to -infinity.
      for (std::size_t k = 0; k < m; ++k)
        blocked[b + k] = block[k].tfar < 0 ? 1 : 0;
    }
  };
  // One block needs no task (and a caller inside a TBB task, as
  // solver/ray_visibility.cpp's, no nested parallel region).
  const tbb::blocked_range<std::size_t> all(0, segments.size(), kBlock);
  if (segments.size() <= kBlock) {
    trace(all);
  } else {
    parallelFor(all, trace);
  }
  s.check("rtcOccluded1M");
}

bool RayScene::occluded(const ShadowRay& segment, std::span<const int> ignore,
                        double endGap) const {
  std::uint8_t blocked = 0;
  occluded(std::span(&segment, 1), std::span(&blocked, 1), ignore, endGap);
  return blocked != 0;
}

}  // namespace isolux
