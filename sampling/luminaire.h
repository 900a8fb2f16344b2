// Direct light from a luminaire described by its candela table
// (sampling/photometry.h): the luminous opening as a planar emitter whose
// radiance depends on direction, integrated with a rigorous error bound
// that the tolerance controls (docs/luminaires.md).
//
// Units: positions in metres, intensity in cd, irradiance in lx (in a
// radiometric reading of the same numbers: W/sr and W/m^2).
//
// The luminaire's frame (core/geometry.h Frame): origin at the photometric
// centre, u the length axis (C0), v the width axis (C90), w up, so that the
// table's reference direction (the nadir, gamma = 0) is -w: the scene's
// `aim`. The opening lies in the plane w = 0, centred on the origin: a
// rectangle length x width along u and v, a disc, or a point.
//
// The model: the opening emits, in each direction w, the radiance
//   L(w) = I(w) / (A |cos theta_e|),   cos theta_e = w . (-w axis),
// from its front face (facing the nadir) into the lower half-space and from
// its back face into the upper one (the table's upward light, gamma > 90,
// leaves through the back). Then every point of the opening sends I(w) / A,
// the opening integrates to the table's intensity, and
//   E(x, n) = (1/A) integral over the opening of I(w(y)) max(0, n . (y - x)) / |y - x|^3 dA
//           = integral of L(w(y)) dG(y),
// with w(y) = unit(x - y) in the luminaire's frame and dG Lambert's
// differential factor (sampling/irradiance.h). Far away this tends to the
// point model I(w) cos theta_r / d^2.
//
// The method: adaptive cubature over the opening with interval bounds.
// Each cell of the opening is bounded twice from exact integrals of its
// geometry alone: I(w) ranges over [I-, I+] on the cone of directions from
// x to the cell, so the cell's share lies in [I- K, I+ K] / A, K the exact
// inverse-square factor (sampling/inverse_square_factor.h); and L ranges
// over [I- / c+, I+ / c-] (c the range of |cos theta_e| on the cone), so it
// lies in [L- G, L+ G], G Lambert's exact factor of the cell. The first is
// finite everywhere (edge-on included); the second is tight where the
// radiance is nearly uniform, exact for a Lambertian luminaire. [I-, I+] is
// the exact range of the table's bilinear interpolant over the box of
// angles that holds the cone (PhotometricDistribution::intensityRange), so
// the bounds hold for the interpolant itself, whatever its Lipschitz
// constant, without a smoothness assumption that a table (a downlight's
// cut-off) may break. The cell with the widest interval is halved until the
// summed widths are within `tolerance` of the summed lower bounds: the
// result (each cell's estimate, clamped into its interval) is then within
// tolerance x E of the interpolant's exact field. A disc's cells are polar;
// each lies between an inner and an outer convex quadrilateral, which bound
// its exact factors from below and above.
//
// Why this and not a polynomial fit with Arvo's irradiance tensors: a fit's
// residual bound on a table with a sharp cut-off needs a high degree, and
// the bound would be on the fit, not on the interpolant that photometry.h
// already defines (and integrates to the file's lumens). The interval
// bounds are first order in the cells' size (cost grows as the tolerance
// falls), but the estimates are second order, and the Lambertian case costs
// one cell.
//
// The far-field point model (E = I(w) max(0, n . (p - x)) / |p - x|^3, p the
// photometric centre) is used only where the first cells' bound already
// meets the tolerance and contains it (`pointModel` in the result): the
// bound, not a rule of thumb, decides.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "core/geometry.h"
#include "core/vecmath.h"
#include "sampling/photometry.h"

namespace isolux {

// The luminaire's frame from the scene's aim (the direction of gamma = 0,
// any nonzero length) and spin (degrees). With spin 0 the frame is the
// world's (u = x, v = y, w = z) turned by the shortest rotation that takes
// (0, 0, -1) to the aim; aimed straight up, by 180 degrees about x. The
// spin then turns u and v about w, counterclockwise seen from above the
// luminaire (looking along the aim): from C0 towards C90.
Frame luminaireFrame(const Vec3d& position, const Vec3d& aim, double spinDegrees);

struct LuminousOpening {
  enum class Shape { kPoint, kRectangle, kDisc };
  Shape shape = Shape::kPoint;
  double length = 0, width = 0;  // m; rectangle: along u and v; disc: length is the diameter
  double area() const;
};

struct LuminaireEmitter {
  std::shared_ptr<const PhotometricDistribution> distribution;
  Frame frame;  // luminaireFrame
  LuminousOpening opening;
  double scale = 1;  // multiplier x light loss factor, applied to every intensity
};

struct LuminaireSettings {
  double tolerance = 1e-3;        // relative, in (0, 1)
  std::size_t maxCells = 100000;  // then `converged` is false
  double floor = 0;               // lx: an absolute allowance, for points barely lit
  bool allowPointModel = true;
};

struct LuminaireIrradiance {
  double value = 0;         // lx
  double lower = 0;         // lx: the interpolant's exact field is in [lower, upper]
  double upper = 0;         // (up to the rounding of the exact factors, ~1e-14 relative)
  std::size_t cells = 0;    // opening cells evaluated
  bool pointModel = false;  // value is the far-field point model (within the bound)
  bool converged = true;    // upper - lower <= max(tolerance x lower, floor) (or both 0)
};

// E at x (normal n, unit) from the luminaire, unoccluded.
LuminaireIrradiance luminaireIrradiance(const LuminaireEmitter& luminaire, const Vec3d& x,
                                        const Vec3d& n, const LuminaireSettings& settings = {});

// E at x from the part of the opening inside `visible` alone: disjoint
// convex polygons on the opening's plane, in the luminaire's frame (their z
// is ignored), either orientation; they may reach beyond the opening (only
// their part on it counts), e.g. the triangles of the visible region that
// backprojection gives (solver/luminaire_light.h). The same cubature and
// bound: each cell's exact factors K and G are those of its inner and outer
// polygons' parts inside the pieces (the integrands are >= 0, so these
// still bound the cell's visible part from below and above), its range of
// directions the whole cell's. Never the point model. Not for a point
// opening (CHECKed).
LuminaireIrradiance visibleLuminaireIrradiance(const LuminaireEmitter& luminaire, const Vec3d& x,
                                               const Vec3d& n,
                                               std::span<const std::vector<Vec3d>> visible,
                                               const LuminaireSettings& settings = {});

// The same at many points, in parallel (TBB): out[i] at points[i], normals[i].
void luminaireIrradianceBatch(const LuminaireEmitter& luminaire, std::span<const Vec3d> points,
                              std::span<const Vec3d> normals, const LuminaireSettings& settings,
                              std::span<LuminaireIrradiance> out);

// The far-field point model alone (exact for a point opening), lx.
double pointModelIrradiance(const LuminaireEmitter& luminaire, const Vec3d& x, const Vec3d& n);

}  // namespace isolux
