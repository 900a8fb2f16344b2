// Shared helpers for the sampling tests: random configurations, rigid
// motions, and closed forms coded from their formulas.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"

namespace isolux::testing {

inline Vec3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const Vec3d v{g(rng), g(rng), g(rng)};
    const double l = length(v);
    if (l > 1e-6) return v / l;
  }
}

// A random rotation (as three orthonormal columns) from a random unit
// quaternion.
struct Rotation {
  Vec3d c0, c1, c2;
  Vec3d operator()(const Vec3d& v) const { return c0 * v.x + c1 * v.y + c2 * v.z; }
};
inline Rotation randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double q[4];
  double n = 0;
  for (double& x : q) {
    x = g(rng);
    n += x * x;
  }
  n = std::sqrt(n);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return {{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
          {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
          {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)}};
}

// A convex polygon with k vertices on an ellipse in the z = 0 plane, facing
// -z (counter-clockwise seen from below).
inline std::vector<Vec3d> randomConvexDown(std::mt19937_64& rng, int k, double size) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> angles(k);
  for (double& a : angles)
    a = 2 * std::numbers::pi * u(rng);
  std::sort(angles.begin(), angles.end());
  const double ax = size * (0.3 + u(rng)), ay = size * (0.3 + u(rng));
  std::vector<Vec3d> v;
  for (int i = k - 1; i >= 0; --i)  // clockwise seen from above = CCW from below
    v.push_back({ax * std::cos(angles[i]), ay * std::sin(angles[i]), 0});
  return v;
}

// Axis-aligned rectangle [x0, x1] x [y0, y1] at height z facing down.
inline std::vector<Vec3d> rectangleDown(double x0, double x1, double y0, double y1, double z) {
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};
}

// A square emitter of half-side `half` centred at (x, y) at height z,
// facing down, of radiance L.
inline PolygonEmitter squareLampDown(double x, double y, double z, double half, double radiance) {
  return PolygonEmitter::fromVertices(rectangleDown(x - half, x + half, y - half, y + half, z),
                                      radiance);
}

// The same rectangle facing up (+z), as a floor or a panel's top.
inline std::vector<Vec3d> rectangleUp(double x0, double x1, double y0, double y1, double z) {
  return {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
}

// Closed form: G = E / L at a point with normal +z at height h directly below
// a corner of an a x b rectangle parallel to its plane (the classic
// differential-element-to-parallel-rectangle form factor, times pi).
inline double cornerParallelFactor(double a, double b, double h) {
  const double A = a / h, B = b / h;
  const double sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
  return 0.5 * (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb));
}

// Signed corner factor for the superposition of quadrants: a rectangle
// [x0, x1] x [y0, y1] at height h above the origin, as a signed sum of four
// corner rectangles.
inline double parallelRectangleFactor(double x0, double x1, double y0, double y1, double h) {
  auto corner = [h](double x, double y) {
    const double s = (x < 0 ? -1.0 : 1.0) * (y < 0 ? -1.0 : 1.0);
    if (x == 0 || y == 0) return 0.0;
    return s * cornerParallelFactor(std::abs(x), std::abs(y), h);
  };
  return corner(x1, y1) - corner(x0, y1) - corner(x1, y0) + corner(x0, y0);
}

}  // namespace isolux::testing
