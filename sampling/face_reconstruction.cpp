#include "sampling/face_reconstruction.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {
// The most cells the bound refinement makes on one face.
constexpr std::size_t kMaxBoundCells = 40000;
}  // namespace

FaceFrame faceFrame(std::span<const Vec3d> polygon, const Vec3d* direction) {
  const std::size_t n = polygon.size();
  ISOLUX_CHECK_GE(n, 3u);
  std::size_t longest = 0;
  double longestLength = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const double l = lengthSquared(polygon[(i + 1) % n] - polygon[i]);
    if (l > longestLength) {
      longestLength = l;
      longest = i;
    }
  }
  FaceFrame f;
  f.normal = normalize(newellNormal(polygon));
  f.u = normalize(polygon[(longest + 1) % n] - polygon[longest]);
  if (direction) {
    const Vec3d inPlane = *direction - f.normal * dot(*direction, f.normal);
    if (length(inPlane) > 1e-6 * length(*direction)) f.u = normalize(inPlane);
  }
  f.v = cross(f.normal, f.u);
  const Vec3d& base = polygon[longest];
  double s0 = 0, s1 = 0, t0 = 0, t1 = 0;
  for (const Vec3d& p : polygon) {
    const double s = dot(p - base, f.u), t = dot(p - base, f.v);
    s0 = std::min(s0, s);
    s1 = std::max(s1, s);
    t0 = std::min(t0, t);
    t1 = std::max(t1, t);
  }
  f.origin = base + f.u * s0 + f.v * t0;
  f.width = s1 - s0;
  f.height = t1 - t0;
  return f;
}

namespace {

// The nodes of a line's segmentation: each segment's start, its midpoint
// when quadratic, and the last end.
void nodesOf(const PiecewisePolynomial& p, std::vector<double>& knots, std::vector<int>& degree,
             std::vector<int>& firstNode, std::vector<double>& nodes) {
  for (const Segment& s : p.segments()) {
    knots.push_back(s.t0);
    degree.push_back(s.degree);
    firstNode.push_back(static_cast<int>(nodes.size()));
    nodes.push_back(s.t0);
    if (s.degree == 2) nodes.push_back(0.5 * (s.t0 + s.t1));
  }
  knots.push_back(p.segments().back().t1);
  nodes.push_back(p.segments().back().t1);
}

// Lagrange weights on the nodes 0, 1 (degree 1) or 0, 1/2, 1 (degree 2).
void weights(int degree, double x, double (&w)[3]) {
  if (degree == 1) {
    w[0] = 1 - x;
    w[1] = x;
    w[2] = 0;
  } else {
    w[0] = 2 * (x - 0.5) * (x - 1);
    w[1] = -4 * x * (x - 1);
    w[2] = 2 * x * (x - 0.5);
  }
}

}  // namespace

int FaceReconstruction::locate(const std::vector<double>& knots, double x) {
  const auto it = std::upper_bound(knots.begin() + 1, knots.end() - 1, x);
  return static_cast<int>(it - knots.begin()) - 1;
}

double FaceReconstruction::operator()(double s, double t) const {
  s = std::clamp(s, 0.0, 1.0);
  t = std::clamp(t, 0.0, 1.0);
  const int i = locate(knotsU_, s), j = locate(knotsV_, t);
  double wu[3], wv[3];
  weights(degreeU_[i], (s - knotsU_[i]) / (knotsU_[i + 1] - knotsU_[i]), wu);
  weights(degreeV_[j], (t - knotsV_[j]) / (knotsV_[j + 1] - knotsV_[j]), wv);
  const std::size_t a0 = firstNodeU_[i], b0 = firstNodeV_[j], stride = nodesU_.size();
  double sum = 0;
  for (int b = 0; b <= degreeV_[j]; ++b) {
    double row = 0;
    for (int a = 0; a <= degreeU_[i]; ++a)
      row += wu[a] * values_[(b0 + b) * stride + a0 + a];
    sum += wv[b] * row;
  }
  return sum;
}

double FaceReconstruction::at(const Vec3d& p) const {
  double s, t;
  frame_.local(p, s, t);
  return (*this)(s, t);
}

void FaceReconstruction::at(std::span<const Vec3d> points, std::span<double> out) const {
  ISOLUX_CHECK_EQ(points.size(), out.size());
  parallelFor(tbb::blocked_range<std::size_t>(0, points.size(), 4096),
              [&](const tbb::blocked_range<std::size_t>& range) {
                for (std::size_t i = range.begin(); i != range.end(); ++i)
                  out[i] = at(points[i]);
              });
}

std::vector<Vec3d> FaceReconstruction::nodePoints() const {
  const std::size_t nu = nodesU_.size(), nv = nodesV_.size();
  std::vector<Vec3d> points;
  points.reserve(nu * nv);
  for (std::size_t b = 0; b < nv; ++b)
    for (std::size_t a = 0; a < nu; ++a)
      points.push_back(frame_.point(nodesU_[a], nodesV_[b]));
  return points;
}

FaceReconstruction FaceReconstruction::scaled(double k) const {
  ISOLUX_CHECK_GE(k, 0.0);
  FaceReconstruction r = *this;
  for (double& v : r.values_)
    v *= k;
  for (FaceCell& c : r.cells_)
    c.bound *= k;
  return r;
}

FaceReconstruction FaceReconstruction::withNodeValues(std::vector<double> values) const {
  ISOLUX_CHECK_EQ(values.size(), values_.size());
  FaceReconstruction r = *this;
  r.values_ = std::move(values);
  for (FaceCell& c : r.cells_) {
    c.bound = std::numeric_limits<double>::quiet_NaN();
    c.certified = false;
  }
  return r;
}

void FaceReconstruction::evaluateGrid(std::span<const Emitter> emitters) {
  const std::vector<Vec3d> points = nodePoints();
  values_.assign(points.size(), 0.0);
  std::vector<double> one(points.size());
  EvaluationCounter grid;
  const Vec3d normals[1] = {frame_.normal};
  for (const Emitter& e : emitters) {
    irradianceBatch(e, points, normals, one, grid);
    for (std::size_t k = 0; k < one.size(); ++k)
      values_[k] += one[k];
  }
  evaluations_ += grid.counts();
}

void FaceReconstruction::nodesOfIntervals(const std::vector<double>& knots,
                                          const std::vector<int>& degree,
                                          std::vector<int>& firstNode, std::vector<double>& nodes) {
  firstNode.clear();
  nodes.clear();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    firstNode.push_back(static_cast<int>(nodes.size()));
    nodes.push_back(knots[i]);
    if (degree[i] == 2) nodes.push_back(0.5 * (knots[i] + knots[i + 1]));
  }
  nodes.push_back(knots.back());
}

void FaceReconstruction::makeCells() {
  cells_.clear();
  for (std::size_t j = 0; j + 1 < knotsV_.size(); ++j) {
    for (std::size_t i = 0; i + 1 < knotsU_.size(); ++i) {
      FaceCell c;
      c.i = static_cast<int>(i);
      c.j = static_cast<int>(j);
      c.degreeU = degreeU_[i];
      c.degreeV = degreeV_[j];
      cells_.push_back(c);
    }
  }
}

FaceReconstruction reconstructFace(std::span<const Emitter> emitters,
                                   std::span<const Vec3d> polygon, const LineOptions& options,
                                   FaceLines lines, const Vec3d* direction) {
  FaceReconstruction r;
  const FaceFrame& f = r.frame_ = faceFrame(polygon, direction);

  // One-dimensional analysis along the two midlines (Fig. 5b).
  LineFunction lineU(emitters, f.point(0, 0.5), f.point(1, 0.5), f.normal);
  LineFunction lineV(emitters, f.point(0.5, 0), f.point(0.5, 1), f.normal);
  r.lineU_ = reconstructLine(lineU, options);
  r.lineV_ = reconstructLine(lineV, options);
  EvaluationCounts spent;
  if (lines == FaceLines::kThroughMaximum && r.lineU_.unimodal && r.lineV_.unimodal) {
    // The maximum (s*, t*) from the midlines' peaks; then the lines
    // through it, t = t* along u and s = s* along v.
    const double s = r.lineU_.critical.tPeak, t = r.lineV_.critical.tPeak;
    spent = r.lineU_.evaluations;
    spent += r.lineV_.evaluations;
    LineFunction peakU(emitters, f.point(0, t), f.point(1, t), f.normal);
    LineFunction peakV(emitters, f.point(s, 0), f.point(s, 1), f.normal);
    r.lineU_ = reconstructLine(peakU, options);
    r.lineV_ = reconstructLine(peakV, options);
  }
  nodesOf(r.lineU_.poly, r.knotsU_, r.degreeU_, r.firstNodeU_, r.nodesU_);
  nodesOf(r.lineV_.poly, r.knotsV_, r.degreeV_, r.firstNodeV_, r.nodesV_);
  r.evaluations_ = spent;
  r.evaluations_ += r.lineU_.evaluations;
  r.evaluations_ += r.lineV_.evaluations;
  // The tensor grid of nodes, then its cells halved until their certified
  // bounds meet the tolerance.
  r.evaluateGrid(emitters);
  r.makeCells();
  r.refineToBounds(emitters, options, kMaxBoundCells);
  return r;
}

namespace {

// The union of the parts' knots along one axis (merged within 1e-12), with
// each interval's highest degree among the parts, and its nodes.
void unionAxis(std::span<const FaceReconstruction> parts, bool alongU, std::vector<double>& knots,
               std::vector<int>& degrees, std::vector<int>& first, std::vector<double>& nodes) {
  std::vector<double> all;
  for (const FaceReconstruction& p : parts) {
    const std::vector<double>& k = alongU ? p.knotsU() : p.knotsV();
    all.insert(all.end(), k.begin(), k.end());
  }
  std::sort(all.begin(), all.end());
  for (double k : all)
    if (knots.empty() || k - knots.back() > 1e-12) knots.push_back(k);
  // The two ends are every part's ends (0 and 1): keep them exact.
  knots.front() = all.front();
  knots.back() = all.back();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double mid = 0.5 * (knots[i] + knots[i + 1]);
    int degree = 1;
    for (const FaceReconstruction& p : parts) {
      const std::vector<double>& k = alongU ? p.knotsU() : p.knotsV();
      const auto it = std::upper_bound(k.begin() + 1, k.end() - 1, mid);
      const std::size_t cell = static_cast<std::size_t>(it - k.begin()) - 1;
      const std::vector<FaceCell>& cells = p.cells();
      // Cells are row-major in v with (knots - 1) cells per row: the
      // degree along this axis is the same in every row (column).
      const std::size_t perRow = p.knotsU().size() - 1;
      const FaceCell& c = alongU ? cells[cell] : cells[cell * perRow];
      degree = std::max(degree, alongU ? c.degreeU : c.degreeV);
    }
    degrees.push_back(degree);
    first.push_back(static_cast<int>(nodes.size()));
    nodes.push_back(knots[i]);
    if (degree == 2) nodes.push_back(mid);
  }
  nodes.push_back(knots.back());
}

}  // namespace

FaceReconstruction sumOf(std::span<const FaceReconstruction> parts, double extraBound) {
  ISOLUX_CHECK(!parts.empty());
  ISOLUX_CHECK_GE(extraBound, 0.0);
  if (parts.size() == 1 && extraBound == 0) return parts[0];
  FaceReconstruction r;
  r.frame_ = parts[0].frame();
  r.lineU_ = parts[0].lineU();
  r.lineV_ = parts[0].lineV();
  for (const FaceReconstruction& p : parts)
    r.evaluations_ += p.evaluations();
  unionAxis(parts, true, r.knotsU_, r.degreeU_, r.firstNodeU_, r.nodesU_);
  unionAxis(parts, false, r.knotsV_, r.degreeV_, r.firstNodeV_, r.nodesV_);
  const std::size_t nu = r.nodesU_.size(), nv = r.nodesV_.size();
  r.values_.assign(nu * nv, 0.0);
  // Each part's interpolant at the union nodes: its cell and Lagrange
  // weights per axis once, then the tensor combination.
  struct AxisWeights {
    std::vector<int> first, degree;
    std::vector<std::array<double, 3>> w;
  };
  auto axisWeights = [](const std::vector<double>& nodes, const std::vector<double>& knots,
                        const std::vector<int>& degrees, const std::vector<int>& firstNode) {
    AxisWeights out;
    for (double x : nodes) {
      const int c = FaceReconstruction::locate(knots, x);
      double w[3];
      weights(degrees[c], (x - knots[c]) / (knots[c + 1] - knots[c]), w);
      out.first.push_back(firstNode[c]);
      out.degree.push_back(degrees[c]);
      out.w.push_back({w[0], w[1], w[2]});
    }
    return out;
  };
  for (const FaceReconstruction& p : parts) {
    const AxisWeights wu = axisWeights(r.nodesU_, p.knotsU_, p.degreeU_, p.firstNodeU_);
    const AxisWeights wv = axisWeights(r.nodesV_, p.knotsV_, p.degreeV_, p.firstNodeV_);
    const std::size_t stride = p.nodesU_.size();
    for (std::size_t b = 0; b < nv; ++b)
      for (std::size_t a = 0; a < nu; ++a) {
        double sum = 0;
        for (int jb = 0; jb <= wv.degree[b]; ++jb) {
          const double* row = &p.values_[(static_cast<std::size_t>(wv.first[b] + jb)) * stride +
                                         static_cast<std::size_t>(wu.first[a])];
          double rowSum = 0;
          for (int ja = 0; ja <= wu.degree[a]; ++ja)
            rowSum += wu.w[a][static_cast<std::size_t>(ja)] * row[ja];
          sum += wv.w[b][static_cast<std::size_t>(jb)] * rowSum;
        }
        r.values_[b * nu + a] += sum;
      }
  }
  r.makeCells();
  for (FaceCell& c : r.cells_) {
    const double s = 0.5 * (r.knotsU_[c.i] + r.knotsU_[c.i + 1]);
    const double t = 0.5 * (r.knotsV_[c.j] + r.knotsV_[c.j + 1]);
    double bound = extraBound;
    bool certified = true;
    for (const FaceReconstruction& p : parts) {
      const int i = FaceReconstruction::locate(p.knotsU_, s);
      const int j = FaceReconstruction::locate(p.knotsV_, t);
      const FaceCell& part = p.cells_[static_cast<std::size_t>(j) * (p.knotsU_.size() - 1) +
                                      static_cast<std::size_t>(i)];
      bound += part.bound;
      certified = certified && part.certified;
    }
    c.bound = bound;
    c.certified = certified;
  }
  return r;
}

FaceReconstruction uniformFace(std::span<const Emitter> emitters, std::span<const Vec3d> polygon,
                               int cellsU, int cellsV, int degree) {
  ISOLUX_CHECK(cellsU >= 1 && cellsV >= 1 && (degree == 1 || degree == 2));
  FaceReconstruction r;
  r.frame_ = faceFrame(polygon);
  auto axis = [degree](int cells, std::vector<double>& knots, std::vector<int>& degrees,
                       std::vector<int>& first, std::vector<double>& nodes) {
    for (int k = 0; k <= cells; ++k)
      knots.push_back(static_cast<double>(k) / cells);
    for (int k = 0; k < cells; ++k) {
      degrees.push_back(degree);
      first.push_back(static_cast<int>(nodes.size()));
      nodes.push_back(knots[k]);
      if (degree == 2) nodes.push_back(0.5 * (knots[k] + knots[k + 1]));
    }
    nodes.push_back(1.0);
  };
  axis(cellsU, r.knotsU_, r.degreeU_, r.firstNodeU_, r.nodesU_);
  axis(cellsV, r.knotsV_, r.degreeV_, r.firstNodeV_, r.nodesV_);
  r.evaluateGrid(emitters);
  r.makeCells();
  return r;
}

}  // namespace isolux
