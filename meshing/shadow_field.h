// The direct irradiance over a receiver with shadows: the discontinuity
// mesh's constrained Delaunay triangulation, refined until every triangle's
// interpolant is within the tolerance of the function at check points
// (seed Sec. 7's plan: structured sampling where the emitters are in full
// view, a bounded adaptive scheme in the penumbra).
//
// Each triangle lies in one face of the mesh, and the function is asked for
// its values face by face, so a jump across a D0 line (an occluder standing
// on the receiver) is kept, not smeared. Per triangle:
//  - faces in umbra of every emitter: zero, no samples;
//  - otherwise the values at the three vertices and the three edge
//    midpoints; if the linear interpolant matches the midpoints within the
//    tolerance the triangle is linear, else if the quadratic one (six nodes)
//    matches three interior check points it is quadratic, else the edges
//    whose midpoints miss are split and the triangulation refined.
// The tolerance is relative with a floor, as the seed's error metric
// (sampling/face_error.h): |error| <= tol * max(|E|, floor * E_max).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/geometry.h"
#include "meshing/discontinuity_mesh.h"

namespace isolux {

struct ShadowFieldOptions {
  double tolerance = 0.05;  // relative
  double floor = 1e-3;      // of E_max, where the relative tolerance stops
  double referenceMax = 0;  // a known upper bound of E_max (e.g. the unoccluded maximum)
  std::size_t maxVertices = 200000;
  double minEdge = 1e-5;  // of the receiver's diameter: edges shorter are not split
  // Of the receiver's diameter: triangles with a longer edge are also
  // checked near their corners (three more check points).
  double largeEdge = 1.0 / 16;
  int maxRounds = 40;
};

struct ShadowTriangle {
  // Nodes into ShadowField::points; three vertices (counter-clockwise), then
  // for quadratic triangles the midpoints of edges 01, 12, 20.
  std::array<int, 6> nodes{};
  std::array<double, 6> values{};  // the function at the nodes, in this triangle's face
  int degree = 1;
  int face = -1;             // the mesh face it lies in
  double errorEstimate = 0;  // the largest miss at its check points (W/m^2)
  bool resolved = true;      // false: at the size or vertex limit, tolerance not met
};

struct ShadowField {
  std::vector<Vec2d> points;  // the receiver's frame, m
  std::vector<ShadowTriangle> triangles;
  std::uint64_t evaluations = 0;  // calls of the function
  std::size_t unresolved = 0;
  int rounds = 0;
  double maxValue = 0;

  // The interpolated value at a point of the receiver (-1: off every
  // triangle: NaN). Linear search; for tests and probes.
  double at(const Vec2d& p) const;
};

// `value(face, point)` is the function in mesh face `face` at the receiver
// point (receiver frame), called from several threads at once (each
// round's new values are evaluated in parallel, TBB; the result does not
// depend on the threads); `umbra(face)` says it is identically zero there.
ShadowField reconstructShadowField(DiscontinuityMesh& mesh,
                                   const std::function<double(int face, const Vec2d& point)>& value,
                                   const std::function<bool(int face)>& umbra,
                                   const ShadowFieldOptions& options);

}  // namespace isolux
