// Tensor-product reconstruction of the irradiance over a planar receiver
// face (seed Sec. 4.2): one-dimensional structured sampling along the two
// midlines of a bounding rectangle aligned with the face's longest edge,
// then the tensor product of the two final segmentations, with bilinear,
// biquadratic or mixed quadratic/linear cells.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "core/vecmath.h"
#include "sampling/emitter.h"
#include "sampling/face_bounds.h"
#include "sampling/line_sampling.h"

namespace isolux {

// The face's bounding rectangle: origin at a corner, u along the longest
// edge, v = normal x u, extents in metres. Local coordinates (s, t) in
// [0, 1]^2 map to origin + s width u + t height v.
struct FaceFrame {
  Vec3d origin, u, v, normal;
  double width = 0, height = 0;

  Vec3d point(double s, double t) const { return origin + u * (s * width) + v * (t * height); }
  // (s, t) of a point of the face's plane.
  void local(const Vec3d& p, double& s, double& t) const {
    const Vec3d d = p - origin;
    s = dot(d, u) / width;
    t = dot(d, v) / height;
  }
};

// The frame of a valid planar polygon (counter-clockwise seen from its
// front; core/polygon.h): u along its longest edge, or along `direction`
// (projected into the polygon's plane) when one is given and not normal to
// the plane.
FaceFrame faceFrame(std::span<const Vec3d> polygon, const Vec3d* direction = nullptr);

// Which lines the one-dimensional analyses run on: the bounding rectangle's
// midlines (seed Sec. 4.2, Fig. 5b), or the two lines through the
// two-dimensional maximum that the midlines' maxima give (Sec. 4.2:
// "unimodality allows us to find the one dimensional maxima in two
// orthogonal directions, and immediately determine the overall two
// dimensional maximum"). For one emitter whose peak lies far off the
// midlines, the midlines see only the far side of its lobe and the tensor
// grid is too coarse at the peak; the lines through the peak see its
// structure. Used when both midlines are unimodal, else the midlines stay.
enum class FaceLines { kMidlines, kThroughMaximum };

// One cell of the tensor product: [knotsU[i], knotsU[i + 1]] x
// [knotsV[j], knotsV[j + 1]] with 2 or 3 nodes per axis.
struct FaceCell {
  int i = 0, j = 0;
  int degreeU = 1, degreeV = 1;
  // A bound on |P - E| over the whole cell, W/m^2 (sampling/face_bounds.h);
  // NaN when not known (FaceReconstruction::withNodeValues), 0 for the
  // uniform baseline, which carries none.
  double bound = 0;
  // True when `bound` is proven (face_bounds.h), as reconstructFace's are.
  bool certified = false;
};

class FaceReconstruction {
 public:
  // P at local (s, t), clamped to [0, 1]^2. A few multiplies after a binary
  // search per axis.
  double operator()(double s, double t) const;
  // P at a point of the face's plane.
  double at(const Vec3d& p) const;
  // P at many points of the face's plane (out[i] for points[i]), in
  // parallel (TBB).
  void at(std::span<const Vec3d> points, std::span<double> out) const;

  const FaceFrame& frame() const { return frame_; }
  const std::vector<double>& knotsU() const { return knotsU_; }
  const std::vector<double>& knotsV() const { return knotsV_; }
  const std::vector<FaceCell>& cells() const { return cells_; }
  // The one-dimensional analyses along the midlines.
  const LineReconstruction& lineU() const { return lineU_; }
  const LineReconstruction& lineV() const { return lineV_; }
  // Everything spent: both midlines (critical points included, as in the
  // seed) and the tensor grid.
  const EvaluationCounts& evaluations() const { return evaluations_; }
  // The node grid: nodesU x nodesV values, row-major in v.
  const std::vector<double>& nodesU() const { return nodesU_; }
  const std::vector<double>& nodesV() const { return nodesV_; }
  double node(std::size_t a, std::size_t b) const { return values_[b * nodesU_.size() + a]; }
  // The 3D points of the node grid, in the order of the values (row-major
  // in v): where a field on the same grid must be evaluated.
  std::vector<Vec3d> nodePoints() const;

  // Same grid, other fields (for colour, where E_c = L_c x G shares the
  // geometry of the luminance's reconstruction, docs/outputs.md):
  // - scaled(k): every node value and every cell bound times k >= 0. Exact
  //   for a field that is k times this one (one emitter chromaticity), so
  //   the bounds stay what they were, scaled.
  // - withNodeValues(v): the node values v (nodePoints() order) of another
  //   field on this grid; its cells carry no bound (NaN), since the grid
  //   was placed for this field, not for that one. Evaluation counts are
  //   this reconstruction's; the caller counts the new values.
  FaceReconstruction scaled(double k) const;
  FaceReconstruction withNodeValues(std::vector<double> values) const;

  // A check of the whole face (sampling/face_verification.cpp) for cells
  // whose bound is not certified (reconstructFace's all are: for them this
  // costs nothing). Each round evaluates the exact kernel at two
  // points per cell off its nodes (a quarter of the way in from two
  // opposite corners) and halves the knot intervals of the
  // cells that miss options' rule (relative with its floor, or within the
  // absolute allowance), re-evaluating only new nodes; halves keep their
  // interval's degree and line bound. Stops when every cell passes, after
  // `rounds` refinements (each followed by a check), or when the cells
  // would exceed `maxCells`; after a refinement every cell gets a
  // certified bound. Evaluations are counted in evaluations(). Returns how
  // many cells still miss.
  std::size_t verifyCells(std::span<const Emitter> emitters, const LineOptions& options, int rounds,
                          std::size_t maxCells = 200000);

 private:
  friend FaceReconstruction reconstructFace(std::span<const Emitter>, std::span<const Vec3d>,
                                            const LineOptions&, FaceLines, const Vec3d*);
  friend FaceReconstruction uniformFace(std::span<const Emitter>, std::span<const Vec3d>, int, int,
                                        int);
  friend FaceReconstruction sumOf(std::span<const FaceReconstruction>, double);
  void evaluateGrid(std::span<const Emitter> emitters);
  // Cells of the knot grid, without bounds.
  void makeCells();
  // Certified bounds for every cell (face_bounds.h); returns, per knot
  // interval, whether a cell of it misses options' rule and that axis
  // should be halved.
  // `cache`: the cells' derivative bounds by their extents, kept between
  // the rounds of refineToBounds (cells no split touched keep theirs).
  void certifyCells(std::span<const Emitter> emitters, const LineOptions& options,
                    std::vector<bool>* splitU = nullptr, std::vector<bool>* splitV = nullptr,
                    std::map<std::array<double, 4>, CellDerivativeBounds>* cache = nullptr);
  // Halve the cells until their certified bounds meet options' rule, the
  // cells would exceed maxCells, or intervals reach options.minLength
  // (face_verification.cpp).
  void refineToBounds(std::span<const Emitter> emitters, const LineOptions& options,
                      std::size_t maxCells);
  // Halve the knot intervals marked, keeping their degree; evaluate only
  // the new nodes.
  void splitAndEvaluate(std::span<const Emitter> emitters, const std::vector<bool>& splitU,
                        const std::vector<bool>& splitV);
  // Nodes and first-node indices of the knot intervals and their degrees.
  static void nodesOfIntervals(const std::vector<double>& knots, const std::vector<int>& degree,
                               std::vector<int>& firstNode, std::vector<double>& nodes);
  static int locate(const std::vector<double>& knots, double x);

  FaceFrame frame_;
  std::vector<double> knotsU_, knotsV_, nodesU_, nodesV_, values_;
  std::vector<int> degreeU_, degreeV_, firstNodeU_, firstNodeV_;
  std::vector<FaceCell> cells_;
  LineReconstruction lineU_, lineV_;
  EvaluationCounts evaluations_;
};

// The structured reconstruction over a face, for the given emitters (their
// irradiance summed). options.tolerance applies to the lines and to the
// cells: the tensor grid of the lines' segmentations is halved where a
// cell's certified bound misses options' rule (relative to the cell's
// smallest E, with the floor, or the absolute allowance), so that
// |P - E| <= tolerance max(E, floor E_peak) everywhere on the face unless
// the refinement stopped at its limits.
// `direction`: the frame's u axis (faceFrame), e.g. along the line where
// an emitter's plane meets the receiver's, where the irradiance has a kink
// (it falls to zero there): cells aligned with it resolve it, cells at an
// angle to it do not (Cornell box's red wall, a triangle whose longest
// edge is a diagonal: 45% error 1 cm under the light's plane).
FaceReconstruction reconstructFace(std::span<const Emitter> emitters,
                                   std::span<const Vec3d> polygon, const LineOptions& options,
                                   FaceLines lines = FaceLines::kMidlines,
                                   const Vec3d* direction = nullptr);

// The sum of reconstructions of one face (the same polygon, so the same
// frame), as one reconstruction on the union of their knots: each union
// interval takes the highest degree any part has there, so every part,
// being a polynomial of at most that degree per axis on the union cell, is
// reproduced exactly by the cell's Lagrange interpolation and the sum is
// the sum of the parts to rounding (knots closer than 1e-12 are merged).
// No kernel evaluation: node values are the parts' interpolants. A cell's
// bound is the sum of the parts' bounds on the cells that contain it, plus
// `extraBound` (W/m^2; an allowance for light left out of every part), NaN
// if a part's is. Evaluations are the parts' summed; lineU()/lineV() are
// the first part's. parts must not be empty.
FaceReconstruction sumOf(std::span<const FaceReconstruction> parts, double extraBound = 0);

// The uniform baseline: cellsU x cellsV equal cells, bilinear (degree 1) or
// biquadratic (degree 2); (cellsU d + 1)(cellsV d + 1) value evaluations.
// Cells carry no bound (0).
FaceReconstruction uniformFace(std::span<const Emitter> emitters, std::span<const Vec3d> polygon,
                               int cellsU, int cellsV, int degree);

}  // namespace isolux
