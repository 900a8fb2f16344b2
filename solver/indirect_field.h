// The indirect field of one surface: a coarse, smooth, bounded interpolant
// of the reflected-light irradiance E_ind that the radiosity solver
// (solver/radiosity.h) leaves on the surface's elements, for adding to the
// direct field at output.
//
// Construction, two ways:
//  - on the elements (the classic Gouraud reconstruction, and the element
//    baseline's): the value at each mesh vertex is the area-weighted
//    average of the values of the elements around it;
//  - on any triangulation of the surface with node values given: the
//    final gather's refined triangles (solver/indirect_refinement.h).
// Inside a triangle the field is the linear interpolant of its three node
// values: it is bounded by the smallest and largest node values (and
// element values), channel by channel (no overshoot, never negative), and
// continuous across triangles that share their edges.
//
// Error estimate (an indicator, not a bound), on the elements: at each
// element's centroid
// the field is the mean of the element's vertex values, which the solver's
// collocation says should be the element's own value E_e; the estimate is
// the largest |E_e - field(centroid_e)| over the surface's elements, in the
// luminance (W/m^2). It is zero for a uniform field, small where E_ind is
// close to linear across an element's neighbours, and grows with curvature
// and with the boundary, where vertex averages are one-sided. It does not
// include the discretization error of the element values themselves (their
// collocation at centroids; docs/radiosity.md). On a given triangulation
// the estimate is given too (the gather's, at triangle centroids).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "core/colour.h"
#include "core/geometry.h"
#include "core/vecmath.h"
#include "solver/radiosity_elements.h"

namespace isolux {

class IndirectField {
 public:
  // Zero everywhere (a surface with no elements, or a skipped solve).
  IndirectField() = default;
  // The interpolant of `elementValues` (one per element of the whole mesh,
  // W/m^2 per channel) over surface `surface`'s elements.
  IndirectField(const ElementMesh& mesh, std::size_t surface, std::span<const Rgb> elementValues);
  // The linear interpolant of `values` (W/m^2 per channel) at `points`
  // (coordinates in `frame`, whose w axis is the surface's front normal)
  // over `triangles` (counter-clockwise, indices into points), with the
  // surface's dark feet (ElementMesh::darkFeet) and the error estimate
  // given (W/m^2, luminance).
  IndirectField(const Frame& frame, std::vector<Vec2d> points, std::vector<Rgb> values,
                std::vector<std::array<int, 3>> triangles,
                std::span<const std::vector<Vec3d>> darkFeet, double errorEstimate);

  // E_ind at a point of the surface (W/m^2 per channel). A point off the
  // surface's plane is projected onto it; a point strictly inside one of
  // the surface's dark feet (ElementMesh::darkFeet: a closed object's foot,
  // which no light reaches) gets 0; a point outside every element
  // (rounding at the boundary, or a point in a hole) takes the value at the
  // nearest point of the nearest element.
  Rgb channelsAt(const Vec3d& point) const;
  // Its Rec. 709 luminance (for a grey scene, the irradiance).
  double at(const Vec3d& point) const { return luminance(channelsAt(point)); }

  // The estimate described above, W/m^2 (luminance).
  double errorEstimate() const { return errorEstimate_; }
  // The bounds every value lies in, channel by channel.
  Rgb lower() const { return lower_; }
  Rgb upper() const { return upper_; }
  bool empty() const { return triangles_.empty(); }

 private:
  Rgb interpolate(std::size_t triangle, const Vec2d& p, bool clamp) const;
  // The dark feet into dark_ (and 0 into the bounds); the buckets.
  void addDarkFeet(std::span<const std::vector<Vec3d>> feet);
  void buildBuckets();

  Frame frame_;
  std::vector<Vec2d> points_;                  // the surface's vertices in the frame
  std::vector<Rgb> values_;                    // at those vertices
  std::vector<std::array<int, 3>> triangles_;  // local vertex indices
  std::vector<std::vector<Vec2d>> dark_;       // the dark feet in the frame
  // A uniform grid of buckets over the bounding rectangle, each holding the
  // triangles whose box meets it.
  Vec2d lowerCorner_, cellSize_;
  int cellsU_ = 0, cellsV_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;
  Rgb lower_, upper_;
  double errorEstimate_ = 0;
};

}  // namespace isolux
