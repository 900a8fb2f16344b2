// A certified minimum of the illuminance over a whole calculation surface,
// not only at grid points (EN 12464-1 reports E_min at the grid's points;
// the real minimum can lie between them).
//
// On each cell of the reconstruction the field P is a polynomial of degree
// at most 2 per axis (bilinear, biquadratic, mixed cells:
// sampling/face_reconstruction.h) or per triangle (linear and quadratic
// triangles of a shadowed receiver: solver/face_mesh.h), and the cell
// carries a bound b on |P - E|. Then over the cell
//     min P - b  <=  min E  <=  P(x) + b   for every x of the cell.
// min P is bracketed by branch and bound on the Bernstein form: the
// smallest Bernstein coefficient of a piece is at most P anywhere on it
// (the convex-hull property), and P at points of the piece is at least its
// minimum; pieces whose lower value is below the best upper one are halved
// (cells in four, triangles in four at their edge midpoints) until their
// gap is within 2 b plus 1e-4 of the value, or 16 halvings. Pieces of cells
// outside the polygon are dropped (each piece is clipped against it), and
// upper values are taken only at points inside it.
//
// Given the exact direct light (ExactDirect), the upper bound is also its
// value at the points of lowest P; given the emitters (MinimumRefinement),
// the cells that may hold the minimum are reconstructed finer until the
// interval is narrower than the tolerance.
//
// The reflected light, when given, adds [max(0, min - e), value + e] at the
// same points (min its field's smallest node value, e its error estimate,
// solver/indirect_field.h): an indicator, not a bound (the structured
// reconstruction's own cell bounds are proven, sampling/face_bounds.h).
// "Certified" means: given those bounds, the true minimum over the polygon
// lies in [lower, upper]. Irradiance is never
// negative, so `lower` is at least 0.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/face_reconstruction.h"
#include "solver/face_mesh.h"
#include "solver/indirect_field.h"

namespace isolux {

// The exact direct irradiance at a point of the surface, W/m^2
// (luminance): e.g. the kernel summed over the emitters, past occluders.
using ExactDirect = std::function<double(const Vec3d& point)>;

struct CertifiedMinimum {
  double lower = 0, upper = 0;   // W/m^2 (luminance): the true minimum lies between them
  Vec3d where;                   // a point of the polygon where `upper` was found
  std::size_t pieces = 0;        // cells and sub-cells examined
  std::size_t refinedCells = 0;  // cells reconstructed anew (MinimumRefinement)
};

// Over `polygon` (the face `field` reconstructs, counter-clockwise seen from
// its front), of field + reflected (may be null). With `exact`, the upper
// bound is also taken as the exact direct light at the points where the
// bounds put it lowest (any value of E is at least its minimum): then the
// interval is about one cell bound wide instead of two. None when some
// cell meeting the polygon has no bound (NaN).
std::optional<CertifiedMinimum> certifiedMinimum(const FaceReconstruction& field,
                                                 std::span<const Vec3d> polygon,
                                                 const IndirectField* reflected = nullptr,
                                                 const ExactDirect* exact = nullptr);

// Where the interval is still too wide: the cells that may hold the minimum
// (their lower value below the upper bound found) are reconstructed anew
// from the emitters, each on its part of the polygon at a finer tolerance
// (the seed's method as solveDirect runs it: lines through the maximum,
// then verifyCells), and the interval taken from those parts, with the
// new cells' (proven) bounds.
struct MinimumRefinement {
  std::span<const Emitter> emitters;  // those the field was reconstructed from
  double tolerance = 0.05;            // the field's; the parts get a quarter of it
  double target = 0;          // W/m^2: refine while upper - lower exceeds it (0: tolerance x upper)
  std::size_t maxCells = 64;  // refine no more cells than this (a flat minimum has many)
  int rounds = 2;             // at most this many refinements (each a quarter again)
};
std::optional<CertifiedMinimum> certifiedMinimum(const FaceReconstruction& field,
                                                 std::span<const Vec3d> polygon,
                                                 const IndirectField* reflected,
                                                 const ExactDirect* exact,
                                                 const MinimumRefinement& refinement);

// Over a shadowed receiver's triangles (which tile it), of the mesh's
// irradiance + reflected (may be null), each triangle's errorEstimate its
// bound; `exact` as above. None for an empty mesh or a NaN estimate.
std::optional<CertifiedMinimum> certifiedMinimum(const TriangleMesh& mesh,
                                                 const IndirectField* reflected = nullptr,
                                                 const ExactDirect* exact = nullptr);

}  // namespace isolux
