// Isolux lines: the level sets of a field's own cell interpolants, traced
// cell by cell in each cell's parametric coordinates, for DIR/isolux.vtp
// (io/isolux_vtp.h, docs/outputs.md). Not marching squares on a resampled
// grid: every vertex lies on the level of the interpolant the field file
// holds (what ParaView and `isolux probe` evaluate), to rounding.
//
// Cells are those of io/field_vtk.h, in VTK's node order and parametric
// coordinates (r, s): bilinear quads (VTK_QUAD), biquadratic quads
// (VTK_BIQUADRATIC_QUAD, also the mixed cells, solver/face_mesh.h), linear
// and quadratic triangles (VTK_TRIANGLE, VTK_QUADRATIC_TRIANGLE). Positions
// follow the same shape functions as the values (isoparametric, as VTK).
//
// Method, per level and cell: the crossings on each edge are the exact roots
// of the edge's polynomial (linear or quadratic in the edge parameter,
// core/quadratic.h); each crossing where the curve enters the cell is
// followed through the interior by a predictor-corrector (a step along the
// tangent, then Newton along the gradient onto P(r, s) = level), the step
// bounded by the curve's curvature so that the chord error is below
// `chordTolerance` of the cell's parametric size, until it leaves the cell
// at one of the exit crossings. Closed curves inside one cell (around a peak
// of a biquadratic cell) are found from the cell's interior extrema. In a
// bilinear cell with a saddle the trace follows the exact hyperbola, so it
// connects the crossings as the asymptotic decider does.
//
// Joining: two cells that share an edge (corners at the same two places,
// whether the nodes are shared, as in a tensor face, or doubled, as across
// the faces of a shadowed receiver's discontinuity mesh) and agree on its
// polynomial (the same three values at its ends and middle, to rounding)
// share its crossings, and their pieces are joined there into one polyline.
// Where neighbours disagree (a linear triangle beside a quadratic one on a
// shadowed receiver) the field itself is not continuous and the pieces stay
// separate polylines.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/vecmath.h"

namespace isolux {

enum class IsolineCellType { kBilinearQuad, kBiquadraticQuad, kLinearTriangle, kQuadraticTriangle };

struct IsolineCell {
  IsolineCellType type = IsolineCellType::kBilinearQuad;
  std::array<long long, 9> nodes{};  // point indices, VTK's order (4, 9, 3 or 6 used)
  int surfaceId = 0;
};

// The number of nodes a cell of `type` has.
int nodeCount(IsolineCellType type);

struct Isoline {
  double level = 0;  // the value on the line, in the field's unit
  int surfaceId = 0;
  std::vector<Vec3d> points;  // m; a closed line repeats its first point last
  bool closed = false;
};

struct IsolineStats {
  long long segments = 0;  // pieces traced inside single cells
  long long failures = 0;  // pieces abandoned (the trace lost the curve; none expected)
};

// The lines of every level over `cells`, whose nodes index `points` (m) and
// `values` (one per point). Levels in any order; lines come out level by
// level in the order given, deterministic for any thread count.
// chordTolerance: the polyline's largest distance from the curve, as a
// fraction of a cell's parametric size (1 for a quad's side).
std::vector<Isoline> traceIsolines(std::span<const Vec3d> points, std::span<const double> values,
                                   std::span<const IsolineCell> cells,
                                   std::span<const double> levels, double chordTolerance = 1e-3,
                                   IsolineStats* stats = nullptr);

// Round levels for a field whose values range over [low, high]: the
// multiples of a step from the 1-2-2.5-5 series (times a power of ten)
// strictly between max(low, 0) and high, the step chosen so that there are
// about 11 of them (8 to 15 for any range wide enough). Empty when high <= 0
// or the range is empty.
std::vector<double> roundLevels(double low, double high);

}  // namespace isolux
