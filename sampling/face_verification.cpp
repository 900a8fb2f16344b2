// The refinement of a tensor-product reconstruction (face_reconstruction.h):
// halving knot intervals until the cells' certified bounds meet the
// tolerance (refineToBounds), and the whole-face check of cells whose bound
// is not certified (verifyCells).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "sampling/face_bounds.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {

// Intervals split at their midpoints where `split` says, each half keeping
// its interval's degree.
void splitIntervals(const std::vector<bool>& split, std::vector<double>& knots,
                    std::vector<int>& degree) {
  std::vector<double> k{knots[0]};
  std::vector<int> d;
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    if (split[i]) {
      k.push_back(0.5 * (knots[i] + knots[i + 1]));
      d.push_back(degree[i]);
    }
    k.push_back(knots[i + 1]);
    d.push_back(degree[i]);
  }
  knots = std::move(k);
  degree = std::move(d);
}

std::size_t countTrue(const std::vector<bool>& v) {
  return static_cast<std::size_t>(std::count(v.begin(), v.end(), true));
}

// The sum over emitters of E at points of the face's plane, counted.
std::vector<double> exactAt(std::span<const Emitter> emitters, const std::vector<Vec3d>& points,
                            const Vec3d& normal, EvaluationCounts& counts) {
  const Vec3d normals[1] = {normal};
  std::vector<double> sum(points.size(), 0.0), one(points.size());
  EvaluationCounter counter;
  for (const Emitter& e : emitters) {
    irradianceBatch(e, points, normals, one, counter);
    for (std::size_t k = 0; k < one.size(); ++k)
      sum[k] += one[k];
  }
  counts += counter.counts();
  return sum;
}

// The most rounds of halving refineToBounds does.
constexpr int kMaxBoundRounds = 24;

}  // namespace

void FaceReconstruction::certifyCells(
    std::span<const Emitter> emitters, const LineOptions& options, std::vector<bool>* splitU,
    std::vector<bool>* splitV, std::map<std::array<double, 4>, CellDerivativeBounds>* cache) {
  if (splitU) splitU->assign(knotsU_.size() - 1, false);
  if (splitV) splitV->assign(knotsV_.size() - 1, false);
  const double peak = values_.empty() ? 0 : *std::max_element(values_.begin(), values_.end());
  // The derivative bounds of every cell: from the cache, else computed (in
  // parallel; they are pure geometry, no evaluation).
  auto extent = [&](const FaceCell& c) {
    return std::array<double, 4>{knotsU_[c.i], knotsU_[c.i + 1], knotsV_[c.j], knotsV_[c.j + 1]};
  };
  std::vector<CellDerivativeBounds> derivatives(cells_.size());
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const auto it = cache ? cache->find(extent(cells_[k])) : decltype(cache->end()){};
    if (cache && it != cache->end()) {
      derivatives[k] = it->second;
    } else {
      missing.push_back(k);
    }
  }
  parallelFor(std::size_t{0}, missing.size(), [&](std::size_t n) {
    const std::array<double, 4> x = extent(cells_[missing[n]]);
    derivatives[missing[n]] = cellDerivativeBounds(emitters, frame_, x[0], x[1], x[2], x[3]);
  });
  if (cache)
    for (std::size_t k : missing)
      (*cache)[extent(cells_[k])] = derivatives[k];
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    FaceCell& c = cells_[k];
    const double s0 = knotsU_[c.i], s1 = knotsU_[c.i + 1];
    const double t0 = knotsV_[c.j], t1 = knotsV_[c.j + 1];
    double lo = INFINITY, hi = -INFINITY;
    for (int b = 0; b <= c.degreeV; ++b)
      for (int a = 0; a <= c.degreeU; ++a) {
        const double x = node(firstNodeU_[c.i] + a, firstNodeV_[c.j] + b);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    const CellDerivativeBounds& d = derivatives[k];
    const double hu = (s1 - s0) * frame_.width, hv = (t1 - t0) * frame_.height;
    c.bound = cellErrorBound(d, c.degreeU, c.degreeV, hu, hv, lo, hi);
    c.certified = true;
    if (!splitU) continue;
    // The rule of the lines (line_sampling.h), against a lower bound on E
    // over the cell: P's smallest value less the bound.
    const double lower =
        std::max(0.0, interpolantLowerBound(c.degreeU, c.degreeV, lo, hi) - c.bound);
    const double allowed =
        std::max(options.tolerance * std::max(lower, options.floor * peak), options.absolute);
    if (c.bound <= allowed) continue;
    // Halve the axis whose error dominates, and the other too when it
    // alone takes more than half the allowance; both across a kink.
    const CellAxisErrors e = cellAxisErrors(d, c.degreeU, c.degreeV, hu, hv);
    const bool alongU = e.u >= e.v || e.u > 0.5 * allowed;
    const bool alongV = e.v >= e.u || e.v > 0.5 * allowed;
    if (alongU && s1 - s0 > 2 * options.minLength) (*splitU)[c.i] = true;
    if (alongV && t1 - t0 > 2 * options.minLength) (*splitV)[c.j] = true;
  }
}

void FaceReconstruction::refineToBounds(std::span<const Emitter> emitters,
                                        const LineOptions& options, std::size_t maxCells) {
  std::vector<bool> splitU, splitV;
  std::map<std::array<double, 4>, CellDerivativeBounds> cache;
  for (int round = 0;; ++round) {
    certifyCells(emitters, options, &splitU, &splitV, &cache);
    const std::size_t newU = knotsU_.size() - 1 + countTrue(splitU);
    const std::size_t newV = knotsV_.size() - 1 + countTrue(splitV);
    if (newU * newV == cells_.size() || round == kMaxBoundRounds || newU * newV > maxCells) break;
    splitAndEvaluate(emitters, splitU, splitV);
    makeCells();
  }
}

void FaceReconstruction::splitAndEvaluate(std::span<const Emitter> emitters,
                                          const std::vector<bool>& splitU,
                                          const std::vector<bool>& splitV) {
  // The refined grid; nodes on old node lines keep their values.
  const std::vector<double> oldU = nodesU_, oldV = nodesV_, oldValues = values_;
  splitIntervals(splitU, knotsU_, degreeU_);
  splitIntervals(splitV, knotsV_, degreeV_);
  nodesOfIntervals(knotsU_, degreeU_, firstNodeU_, nodesU_);
  nodesOfIntervals(knotsV_, degreeV_, firstNodeV_, nodesV_);
  auto oldIndex = [](const std::vector<double>& old, double x) -> long {
    const auto it = std::lower_bound(old.begin(), old.end(), x);
    return it != old.end() && *it == x ? static_cast<long>(it - old.begin()) : -1;
  };
  const std::size_t nu = nodesU_.size(), nv = nodesV_.size();
  values_.assign(nu * nv, 0.0);
  std::vector<std::size_t> fresh;
  std::vector<Vec3d> freshPoints;
  for (std::size_t b = 0; b < nv; ++b) {
    const long ob = oldIndex(oldV, nodesV_[b]);
    for (std::size_t a = 0; a < nu; ++a) {
      const long oa = oldIndex(oldU, nodesU_[a]);
      if (oa >= 0 && ob >= 0) {
        values_[b * nu + a] =
            oldValues[static_cast<std::size_t>(ob) * oldU.size() + static_cast<std::size_t>(oa)];
      } else {
        fresh.push_back(b * nu + a);
        freshPoints.push_back(frame_.point(nodesU_[a], nodesV_[b]));
      }
    }
  }
  const std::vector<double> freshValues =
      exactAt(emitters, freshPoints, frame_.normal, evaluations_);
  for (std::size_t k = 0; k < fresh.size(); ++k)
    values_[fresh[k]] = freshValues[k];
}

std::size_t FaceReconstruction::verifyCells(std::span<const Emitter> emitters,
                                            const LineOptions& options, int rounds,
                                            std::size_t maxCells) {
  std::size_t missing = 0;
  bool refined = false;
  for (int round = 0;; ++round) {
    // Two check points per uncertified cell, off its nodes, a quarter of
    // the way in from opposite corners: where the light falls to zero at a
    // cell's side (the line where an emitter's plane meets the receiver)
    // the relative error is largest next to that side.
    constexpr int kChecks = 2;
    std::vector<Vec3d> points;
    std::vector<double> s, t;
    std::vector<std::size_t> checked;
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      const FaceCell& c = cells_[k];
      if (c.certified) continue;
      checked.push_back(k);
      for (const double x : {0.25, 0.75}) {
        s.push_back(knotsU_[c.i] + x * (knotsU_[c.i + 1] - knotsU_[c.i]));
        t.push_back(knotsV_[c.j] + x * (knotsV_[c.j + 1] - knotsV_[c.j]));
        points.push_back(frame_.point(s.back(), t.back()));
      }
    }
    missing = 0;
    if (checked.empty()) break;
    const std::vector<double> exact = exactAt(emitters, points, frame_.normal, evaluations_);
    const double peak = values_.empty() ? 0 : *std::max_element(values_.begin(), values_.end());
    std::vector<bool> splitU(knotsU_.size() - 1, false), splitV(knotsV_.size() - 1, false);
    for (std::size_t n = 0; n < checked.size(); ++n) {
      bool passes = true;
      for (std::size_t q = kChecks * n; q < kChecks * (n + 1) && passes; ++q) {
        const double allowed = std::max(
            options.tolerance * std::max(exact[q], options.floor * peak), options.absolute);
        passes = std::abs((*this)(s[q], t[q]) - exact[q]) <= allowed;
      }
      if (passes) continue;
      ++missing;
      const FaceCell& c = cells_[checked[n]];
      // Intervals no shorter than the lines' own limit.
      if (knotsU_[c.i + 1] - knotsU_[c.i] > 2 * options.minLength) splitU[c.i] = true;
      if (knotsV_[c.j + 1] - knotsV_[c.j] > 2 * options.minLength) splitV[c.j] = true;
    }
    const std::size_t newU = knotsU_.size() - 1 + countTrue(splitU);
    const std::size_t newV = knotsV_.size() - 1 + countTrue(splitV);
    if (missing == 0 || round == rounds || newU * newV == cells_.size() || newU * newV > maxCells)
      break;
    splitAndEvaluate(emitters, splitU, splitV);
    makeCells();
    refined = true;
  }
  if (refined) certifyCells(emitters, options);
  return missing;
}

}  // namespace isolux
