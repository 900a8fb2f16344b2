// Ray queries against the scene's planar polygons, on Embree 3 (the only
// file that includes Embree is solver/ray_scene.cpp).
//
// A RayScene owns one Embree device and one scene (RTC_SCENE_FLAG_ROBUST),
// built once from polygons (triangulated by solver/triangulate.h; every
// triangle maps back to its polygon's index, which is our surface id) and
// committed in the constructor; after that it only answers queries, from
// any number of threads at once. Move-only.
//
// Embree works in single precision. Hits are found by Embree, then the
// distance and hit point are recomputed in double on the hit polygon's
// plane, so that hit points lie on the plane to double rounding.
//
// Errors: Embree's error callback only records the error (an exception must
// not unwind through Embree's C frames); every call that can fail is
// checked afterwards and a recorded error is thrown from our own code as
// std::runtime_error("Embree: ...").
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "core/vecmath.h"

namespace isolux {

// A planar polygon region: the outer loop counter-clockwise seen from the
// front, optional holes. Views only: the data need to live only during
// RayScene's construction.
struct RayPolygon {
  std::span<const Vec3d> outer;
  std::span<const std::vector<Vec3d>> holes = {};
};

// The half-line origin + t direction, t in [tMin, tMax]. direction must be
// non-zero; t is in units of its length (metres for a unit direction).
struct Ray {
  Vec3d origin, direction;
  double tMin = 0, tMax = std::numeric_limits<double>::infinity();
};

struct RayHit {
  int polygon = -1;  // the polygon's index in the constructor's list; -1: no hit
  double t = 0;      // the ray parameter of the hit (metres for a unit direction)
  Vec3d point;       // origin + t direction, on the polygon's plane
  Vec3d normal;      // the polygon's unit front normal (not turned towards the ray)
  bool hit() const { return polygon >= 0; }
};

// A shadow ray: the open segment between two points.
struct ShadowRay {
  Vec3d from, to;
};

class RayScene {
 public:
  // Builds and commits the scene. Polygons of zero area are kept in the
  // numbering but can never be hit. Throws std::runtime_error if Embree
  // fails (device creation, build).
  explicit RayScene(std::span<const RayPolygon> polygons);
  ~RayScene();
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  std::size_t polygonCount() const;

  // The closest hit along one ray, or a RayHit with polygon -1. Polygons
  // in `ignore` (indices) are passed through, e.g. the surface the ray
  // starts on.
  RayHit intersect(const Ray& ray, std::span<const int> ignore = {}) const;
  // The closest hit of every ray: hits[i] for rays[i] (same size). In
  // parallel (TBB, blocks of rays given to Embree's stream interface);
  // `coherent` tells Embree the rays are neighbours (camera rays).
  void intersect(std::span<const Ray> rays, std::span<RayHit> hits,
                 std::span<const int> ignore = {}, bool coherent = false) const;

  // Shadow rays: blocked[i] = 1 when a polygon not in `ignore` meets
  // segments[i] strictly between its ends, else 0. The ends themselves are
  // excluded by a relative margin `endGap` of the segment's length on each
  // side (so a segment between points on two surfaces is not blocked by
  // those surfaces, even without ignoring them, unless it grazes them).
  // In parallel (TBB) above 256 segments, in the calling thread up to
  // that; thread-safe. `coherent` tells Embree the segments
  // are neighbours (one origin, nearby directions: 23% faster for the
  // shadow rays of solver/ray_visibility.h).
  void occluded(std::span<const ShadowRay> segments, std::span<std::uint8_t> blocked,
                std::span<const int> ignore = {}, double endGap = 1e-6,
                bool coherent = false) const;
  bool occluded(const ShadowRay& segment, std::span<const int> ignore = {},
                double endGap = 1e-6) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace isolux
