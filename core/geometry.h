// Planes and orthonormal frames.
#pragma once

#include <algorithm>
#include <span>

#include "core/vecmath.h"

namespace isolux {

struct Vec2d {
  double x = 0, y = 0;
};

// The plane {p : dot(normal, p) = offset} with a unit normal.
struct Plane {
  Vec3d normal;
  double offset = 0;

  static Plane throughPoint(const Vec3d& unitNormal, const Vec3d& point) {
    return {unitNormal, dot(unitNormal, point)};
  }
  double signedDistance(const Vec3d& p) const { return dot(normal, p) - offset; }
};

// The largest and the smallest signed distance of `points` from `plane`
// (-1e300 and 1e300 for none).
inline double highest(std::span<const Vec3d> points, const Plane& plane) {
  double h = -1e300;
  for (const Vec3d& p : points)
    h = std::max(h, plane.signedDistance(p));
  return h;
}
inline double lowest(std::span<const Vec3d> points, const Plane& plane) {
  double l = 1e300;
  for (const Vec3d& p : points)
    l = std::min(l, plane.signedDistance(p));
  return l;
}

// A right-handed orthonormal frame: origin plus axes u, v, w (w the normal of
// the (u, v) plane).
struct Frame {
  Vec3d origin, u, v, w;

  // Any frame whose w axis is the unit vector `normal`.
  static Frame fromNormal(const Vec3d& origin, const Vec3d& normal) {
    Frame f{origin, {}, {}, normal};
    orthonormalBasis(normal, f.u, f.v);
    return f;
  }
  Vec3d toLocal(const Vec3d& p) const {
    const Vec3d d = p - origin;
    return {dot(d, u), dot(d, v), dot(d, w)};
  }
  Vec3d toWorld(const Vec3d& local) const {
    return origin + local.x * u + local.y * v + local.z * w;
  }
};

}  // namespace isolux
