// A path-traced Monte Carlo reference for the total irradiance (direct plus
// diffusely interreflected light) at given points, per RGB channel and for
// the Rec. 709 luminance, with standard errors (`isolux irradiance
// --reference pathtrace`, `isolux reference`).
//
// The estimator (Kajiya 1986, with next-event estimation): a path starts at
// the query point x_0 with normal n_0 and throughput T = 1. At each vertex
// x_k, every emitter e is sampled once by area (EmitterAreaSampler, as the
// direct reference, solver/monte_carlo.h) and its light
//   T L_e A_e cos(theta_x) cos(theta_y) / r^2 V
// is added: to the direct part at k = 0, to the indirect part after. Then a
// direction is drawn cosine-weighted about n_k; the closest surface hit
// (Embree, solver/ray_scene.h) becomes x_{k+1}, and T *= rho (its diffuse
// reflectance per channel): with the pdf cos / pi, pi L_in = rho E(x_{k+1})
// per sample, so T stays the product of reflectances. Emitters reflect like
// any surface; their emission is never added at a hit (next-event
// estimation counts it, so nothing is counted twice). A path ends when it
// escapes (no hit), reaches a surface's back (surfaces are one-sided: the
// back neither reflects nor emits), or by Russian roulette: from
// `rouletteAfter` bounces on it survives with probability q = the largest
// channel of T and then T /= q, which keeps the estimate unbiased. An
// optional `maxBounces` truncates paths (biased low by the light of longer
// paths: use it to look at one bounce at a time).
//
// Standard errors: the samples (paths) of one point are independent, so
// each quantity's standard error is s / sqrt(N), s its sample standard
// deviation over the paths (direct, indirect and total each from their own
// per-path values).
//
// Deterministic: path s of point i draws every number from CounterRandom
// (seed, i, s) at counters fixed by the vertex and the use; paths are
// traced in fixed chunks whose sums are combined in chunk order, so results
// do not depend on the number of threads.
//
// Luminaires (tabulated photometry, sampling/luminaire.h) are sampled by
// next-event estimation too, once per vertex each: a point y uniform on the
// luminous opening (area A; a point opening is a point light), whose
// radiance towards x is L(w) = I(w) / (A |cos theta_e|), so that
//   L A cos(theta_x) |cos theta_e| / r^2 = I(w) cos(theta_x) / r^2,
// w the direction from y to x in the luminaire's frame, times the
// luminaire's scale (multiplier x light loss factor), grey (the same in
// every channel: the photometric scene's lx). The front face lights the
// half-space below the opening, the back face the one above, as the
// kernel's model says; the opening is not a surface: paths do not hit it
// and it blocks nothing (a housing is the scene's geometry). Its shadow
// ray is cut at y as at an emitter, with |cos theta_e| against the
// opening's plane (a recessed opening lies in its ceiling's plane).
//
// Rays start on surfaces; Embree is single precision. Shadow rays follow
// the direct reference's rule (shadowSegment). A bounce ray starts at
// t = tolerance / max(cos, 1/16): off its own plane by the tolerance (1/16
// of it at grazing angles), so it never hits the plane it leaves.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/colour.h"
#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/luminaire.h"
#include "solver/monte_carlo.h"
#include "solver/ray_scene.h"

namespace isolux {

// A surface paths can hit: a planar polygon, counter-clockwise seen from
// its front, with its diffuse reflectance per channel (each in [0, 1)).
struct PathSurface {
  std::vector<Vec3d> vertices;  // m
  Rgb reflectance;
};

// An emitter sampled by next-event estimation: its geometry (the scalar
// radiance in `shape` is ignored) and its radiance per channel.
struct PathEmitter {
  Emitter shape;
  Rgb radiance;  // W/(m^2 sr) per channel
};

struct PathTracerSettings {
  std::uint64_t samples = 1024;  // paths per point, >= 2
  std::uint64_t seed = 1;
  int maxBounces = -1;    // bounces after the query point; -1: no limit (roulette ends paths)
  int rouletteAfter = 3;  // bounces before Russian roulette starts
};

// Means and standard errors of one part of the irradiance, W/m^2 per
// channel (lx for the luminance of a photometric scene).
struct PathPart {
  Rgb value, standardError;
  double luminance = 0, luminanceError = 0;
};

struct PathEstimate {
  PathPart direct;    // next-event estimation at the query point
  PathPart indirect;  // everything after the first bounce
  PathPart total;     // their sum, with its own standard error (from the per-path sums)
};

class PathTracer {
 public:
  // `surfaces` are everything a path can hit or a shadow ray be blocked by
  // (emitters included, with their reflectance); `emitters` and
  // `luminaires` are sampled. Builds the Embree scene once.
  PathTracer(std::vector<PathEmitter> emitters, std::span<const PathSurface> surfaces,
             std::vector<LuminaireEmitter> luminaires = {});

  // The estimate at each point (normals.size() is points.size() or 1, unit
  // front normals). Point i uses the random streams of index i. In
  // parallel (TBB), deterministic.
  std::vector<PathEstimate> irradiance(std::span<const Vec3d> points,
                                       std::span<const Vec3d> normals,
                                       const PathTracerSettings& settings) const;

  std::size_t emitterCount() const { return emitters_.size(); }
  std::size_t luminaireCount() const { return luminaires_.size(); }

 private:
  struct Moments;
  // Paths [first, first + count) of point `pointIndex`, their moments.
  Moments traceChunk(const Vec3d& x, const Vec3d& n, std::uint64_t pointIndex, std::uint64_t first,
                     std::uint64_t count, const PathTracerSettings& settings) const;

  std::vector<EmitterAreaSampler> samplers_;
  std::vector<Rgb> emitters_;  // radiance per channel, one per sampler
  std::vector<LuminaireEmitter> luminaires_;
  std::vector<Rgb> reflectance_;  // per surface
  RayScene rays_;
  double sceneScale_ = 0;  // m: the largest absolute coordinate of any surface
};

}  // namespace isolux
