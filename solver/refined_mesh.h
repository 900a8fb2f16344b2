// The cell meshes of a receiver (solver/face_mesh.h) refined for a field
// added at their nodes, so that the written field carries it: the
// reflected light (solver/indirect_field.h) is added at the nodes of the
// direct light's mesh, and that mesh follows the direct light only. A
// ceiling that no lamp reaches is one cell (the office's, 8 x 6 m), and the
// shadows of its panels in the reflected light were lost between its four
// corners.
//
// Refinement never changes the direct part: a cell is cut into cells of the
// same degrees whose node values are the parent's own interpolant there
// (the restriction of a bilinear, biquadratic or mixed polynomial to a
// sub-rectangle, or of a linear or quadratic triangle to a sub-triangle, is
// in the same space), so the direct field written is the same function.
//
// Criterion: a cell is cut while the added field g differs from the
// interpolant of g at the cell's own nodes (its shape functions: bilinear
// or 9-node biquadratic, linear or quadratic triangle) by more than the
// tolerance (AddedTolerance) at check points inside it, and the cell is
// longer than `minEdge`. Tensor cells: an n x m lattice of interior points, at
// least 3 x 3 (quarters) and at most 1/32 of the face's longer side apart,
// so a feature of g wider than that is seen in any cell; triangles: the
// edge midpoints and the centroid, or for quadratic ones the centroid and
// (1/2, 1/4, 1/4) with its turns. An estimate, not a bound: g can differ
// more between the check points. Across a jump of g (a footprint's edge,
// solver/element_footprints.h) cells go down to minEdge, and a quadratic
// cell overshoots there, within minEdge of the jump.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>
#include <vector>

#include "core/vecmath.h"
#include "sampling/face_reconstruction.h"
#include "solver/face_mesh.h"

namespace isolux {

// The added field at a point of the face, in the unit of the tolerance.
using AddedField = std::function<double(const Vec3d&)>;

// How far the written g may be from g at a check point: max(absolute,
// relative x (direct + g)), direct the field already in the cell there
// (the reconstruction, or the parent triangle's interpolant), in g's unit.
// The relative part holds the total that is written to a fraction of
// itself where it is small (a ceiling inside a hung panel's outline gets
// 7 lx through the slit beside 170 lx outside it); the absolute part is
// the floor where the total is near 0.
struct AddedTolerance {
  double absolute = 0;
  double relative = 0;
  // Whether `miss` (of g there) is beyond it; `direct()` gives the direct
  // field there, asked only when the absolute part does not settle it.
  template <class Direct>
  bool missed(double miss, double g, const Direct& direct) const {
    return miss > absolute && miss > relative * std::abs(direct() + g);
  }
};

// The knots of a refined tensor grid, local coordinates in [0, 1],
// increasing, every knot of the reconstruction among them.
struct RefinedGrid {
  std::vector<double> s, t;
};

// The refinement of `field`'s grid for `added` (see above); minEdge in
// metres. Inserting a knot cuts every cell of its column or row (the grid
// stays a tensor product, as io/field_lookup.h expects). Where g needs
// nothing, the grid is the reconstruction's own.
RefinedGrid refineGrid(const FaceReconstruction& field, const AddedField& added,
                       const AddedTolerance& tolerance, double minEdge);

// faceMesh(field, polygon) on the refined grid: each cell has the degrees,
// node count and bound of the cell of faceMesh(field, polygon) it lies in,
// and node values from that cell's own interpolant (so the old nodes keep
// their values exactly). Equal to faceMesh when the grid has no new knot.
FaceMesh faceMesh(const FaceReconstruction& field, std::span<const Vec3d> polygon,
                  const RefinedGrid& grid);

// `mesh` with its triangles cut in four (at edge midpoints) as the
// criterion asks; new nodes take the parent's shape functions' values
// (irradiance and channels), cells keep their parent's region, emitter and
// error estimate. New nodes on an edge are shared by the two triangles of
// the edge when both are cut; otherwise a node lies on its neighbour's edge
// (the field may step there by at most the tolerance).
TriangleMesh refineTriangles(const TriangleMesh& mesh, const AddedField& added,
                             const AddedTolerance& tolerance, double minEdge);

// Each node of `mesh` moved a hair (1e-6 of the way) towards the centroid of
// the first cell that uses it: where a field added at the nodes should be
// read. Nodes are doubled across the faces of a discontinuity mesh, and the
// added field may jump there too (the reflected light at a box's foot,
// solver/element_footprints.h); a node exactly on the line would take
// either side's value.
std::vector<Vec3d> pointsInsideCells(const TriangleMesh& mesh);

}  // namespace isolux
