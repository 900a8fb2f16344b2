// Proven error bounds for the cells of a tensor-product reconstruction
// (seed Sec. 4.2 and 5). The seed carries the lines' bounds to every cell
// and notes this "is still not completely reliable"; here a cell's bound
// comes from bounds on E's second and third derivatives over the whole
// cell, taken from the geometry of the cell and the emitters, so that it
// holds at every point of the cell, not only on the lines.
//
// The argument (docs/line-sampling.md, "Faces"). For a point p of the
// receiver's plane (unit normal n) and a point q of an emitter (unit
// normal m, radiance L), E = L times the integral over the emitter's
// visible part of f = N M / r^4, with d = p - q, r = |d|, N = n . (q - p)
// and M = m . (p - q). Two facts make f's derivatives along the plane
// simple: the receiver's horizon clips every point of the plane alike (N
// depends on q alone), so the visible part does not move with p; and M is
// linear in p (M' = m . u along a unit direction u of the plane). Where
// the cell lies wholly in front of the emitter's plane and apart from the
// emitter, f is smooth, and with a = d . u, mu = m . u,
//   f_uu  = N M (24 a^2 r^-8 - 4 r^-6) - 8 N mu a r^-6
//   f_uuu = N M (72 a r^-8 - 192 a^3 r^-10) + 3 N mu (24 a^2 r^-8 - 4 r^-6).
// Each term is bounded over all pairs (p in the cell, q on the emitter):
// N and M by their largest values (or by r), r from below by the
// separation of the two along several directions, and a^p r^-k by its
// maximum over the offsets a the pairs allow with r^2 >= a^2 + b^2, b the
// separation across u (or, factored in x = a / r, each factor on the
// range of x the pairs allow). The integral is at most the area times
// that; a convex emitter large against its distance from the cell is
// bounded as pieces (triangles), each on its own. A linear (quadratic)
// interpolant along u then errs by at most h^2/8 max|E_uu|
// (h^3/(72 sqrt 3) max|E_uuu|) on every row; the tensor product adds the
// other axis' error times the first axis' Lebesgue constant (1 for
// linear, 5/4 for three equispaced nodes).
//
// A cell the emitter's plane crosses (one-sided emission: E has a kink
// there) is bounded by the range of E, [0, L A c_e c_r / r^2], against
// the range of P.
#pragma once

#include <span>

#include "core/vecmath.h"
#include "sampling/emitter.h"

namespace isolux {

struct FaceFrame;

// Bounds over one cell [s0, s1] x [t0, t1] of a face frame (local
// coordinates), for the sum of the emitters: W/m^2 per metre^k along the
// frame's u and v.
struct CellDerivativeBounds {
  // False when some emitter's plane crosses or touches the cell, or an
  // emitter touches it: then only `upper` holds.
  bool smooth = true;
  double uu = 0, vv = 0;    // max |E_uu|, |E_vv|
  double uuu = 0, vvv = 0;  // max |E_uuu|, |E_vvv|
  double upper = 0;         // max E over the cell (E >= 0)
};

CellDerivativeBounds cellDerivativeBounds(std::span<const Emitter> emitters, const FaceFrame& frame,
                                          double s0, double s1, double t0, double t1);

// A proven bound on |P - E| over the cell, W/m^2: P the tensor Lagrange
// interpolant of degrees degreeU, degreeV (1 or 2) on a cell of hu x hv
// metres, whose node values lie in [nodeMin, nodeMax]. The smaller of the
// derivative bound (when smooth) and the range bound.
double cellErrorBound(const CellDerivativeBounds& b, int degreeU, int degreeV, double hu, double hv,
                      double nodeMin, double nodeMax);

// The interpolation error along each axis alone (the terms of the
// derivative bound), W/m^2; +inf when the cell is not smooth.
struct CellAxisErrors {
  double u = 0, v = 0;
};
CellAxisErrors cellAxisErrors(const CellDerivativeBounds& b, int degreeU, int degreeV, double hu,
                              double hv);

// The smallest value of such an interpolant over its cell is at least
// this (its weights sum to 1 and their absolute values to at most
// Lambda_u Lambda_v).
double interpolantLowerBound(int degreeU, int degreeV, double nodeMin, double nodeMax);

}  // namespace isolux
