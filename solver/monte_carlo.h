// A Monte Carlo reference for direct irradiance with occlusion: uniform area
// sampling of every emitter and Embree shadow rays (solver/ray_scene.h),
// against which the exact backprojection (solver/direct_light.h) can be
// cross-checked by anyone (`isolux irradiance --reference montecarlo`).
//
// For an emitter of area A and radiance L, with y uniform on the emitter,
//   E ~ (1/N) sum_i L A cos(theta_x) cos(theta_y) / r^2 V(x, y_i),
// cosines clamped at 0 (the receiver's horizon, one-sided emission) and
// V = 0 when any blocking surface meets the open segment (x, y). The
// standard error of each emitter's mean is s / sqrt(N) with s the sample
// standard deviation; emitters are independent estimates, so the total's
// standard error is the root of the sum of their squares.
//
// Deterministic: sample i of emitter e at point p comes from a counter-based
// generator (SplitMix64's output function on a key hashed from the seed, p,
// e and i), and each point's sums run in sample order, so the results are
// the same run to run and whatever the number of threads.
//
// Shadow rays ignore no surface: x usually lies on its receiver polygon and
// y always lies on the emitter's polygon, so each segment is shortened at
// both ends before it is traced. A single relative gap is not enough near
// grazing angles: Embree works in single precision, so a surface through an
// end point is only known to within a few float ulps of the scene's size,
// and a segment leaving that surface at angle theta is that close to it over
// a length of (ulps / sin theta). Each end is therefore cut by the larger of
// a relative gap and the length over which the segment is within
// kPlaneTolerance x (scene size) of the end's plane (receiver normal n at x,
// emitter normal at y). A blocker closer than that to an end point (about
// 1.5e-5 of the scene's size, measured off the plane) is missed; the light
// it would block is of measure nearly zero.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "solver/ray_scene.h"

namespace isolux {

struct MonteCarloSettings {
  std::uint64_t samples = 4096;  // N, per emitter and per point; >= 2
  std::uint64_t seed = 1;
};

struct MonteCarloEstimate {
  double irradiance = 0;     // E, W/m^2 (lx in photometric scenes)
  double standardError = 0;  // of E, same unit
};

// Counter-based uniform numbers in [0, 1): unit(c) depends only on the key
// and the counter c, so any sample can be drawn in any order or thread.
class CounterRandom {
 public:
  // The stream of one (seed, point, emitter).
  CounterRandom(std::uint64_t seed, std::uint64_t point, std::uint64_t emitter);
  double unit(std::uint64_t counter) const;

 private:
  std::uint64_t key_;
};

// Uniform points on an emitter: a polygon is triangulated (core/
// triangulate.h) and a triangle is picked with probability proportional to
// its area; a disc is sampled exactly (polar, r = R sqrt(u)).
class EmitterAreaSampler {
 public:
  explicit EmitterAreaSampler(const Emitter& emitter);
  double area() const { return area_; }  // m^2
  double radiance() const { return radiance_; }
  const Vec3d& normal() const { return normal_; }
  // The point for three uniforms in [0, 1).
  Vec3d sample(double u1, double u2, double u3) const;

 private:
  std::vector<std::array<Vec3d, 3>> triangles_;  // empty for a disc
  std::vector<double> cumulativeArea_;           // m^2, one per triangle
  Vec3d center_, u_, v_;                         // a disc's centre and in-plane basis
  double radius_ = 0, area_ = 0, radiance_ = 0;
  Vec3d normal_;
};

// The vertices of a regular polygon approximating a disc for shadow rays
// (a disc is not a RayScene primitive): `count` vertices on a circle whose
// radius makes the polygon's area the disc's, counter-clockwise seen from
// the front.
std::vector<Vec3d> discPolygon(const Vec3d& center, const Vec3d& normal, double radius,
                               int count = 256);

// The shadow-ray rule above, shared with the path tracer (solver/
// path_tracer.h). `tolerance` (m) is how far off an end's plane a blocker
// must be to count: kPlaneTolerance times the scene's size.
double shadowPlaneTolerance(double sceneScale, const Vec3d& x);
// The segment from x to y (r = |y - x|, cosX and cosY > 0 the cosines of
// the segment with x's and y's planes' normals) shortened at each end by
// the larger of a tiny relative gap and the length over which it stays
// within `tolerance` of that end's plane, at most a quarter of it.
ShadowRay shadowSegment(const Vec3d& x, const Vec3d& y, double r, double cosX, double cosY,
                        double tolerance);

class MonteCarloDirect {
 public:
  // `emitters` are sampled; `blockers` are every surface that may block
  // light (planar polygons, emitters included: a lamp's back blocks
  // another's light). Builds the Embree scene once.
  MonteCarloDirect(std::vector<Emitter> emitters, std::span<const std::vector<Vec3d>> blockers);

  // E and its standard error at each point (normals.size() is points.size()
  // or 1), summed over the emitters. Point i uses the random streams of
  // index i. In parallel (TBB), deterministic.
  std::vector<MonteCarloEstimate> irradiance(std::span<const Vec3d> points,
                                             std::span<const Vec3d> normals,
                                             const MonteCarloSettings& settings) const;
  // One emitter's share at one point, using the streams of `pointIndex`.
  MonteCarloEstimate emitterIrradiance(int emitter, const Vec3d& x, const Vec3d& n,
                                       std::uint64_t pointIndex,
                                       const MonteCarloSettings& settings) const;

  // Of `samples` uniform emitter points above x's horizon and facing x
  // (cosines > 0), how many the shadow rays find blocked; `tested` receives
  // how many were traced (the others contribute no light).
  std::uint64_t blockedSamples(int emitter, const Vec3d& x, const Vec3d& n,
                               const MonteCarloSettings& settings,
                               std::uint64_t* tested = nullptr) const;

  std::size_t emitterCount() const { return samplers_.size(); }

 private:
  struct Chunk;
  // Draws samples [first, first + count) of one emitter at x: the
  // unshadowed contributions and the shadow rays of those that are > 0.
  void drawChunk(int emitter, const Vec3d& x, const Vec3d& n, const CounterRandom& random,
                 std::uint64_t first, std::uint64_t count, Chunk& chunk) const;

  std::vector<EmitterAreaSampler> samplers_;
  RayScene rays_;
  double sceneScale_ = 0;  // m: the largest absolute coordinate of any blocker
};

}  // namespace isolux
