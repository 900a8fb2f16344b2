// FaceReconstruction::verifyCells: the whole-face check of the tensor
// product (face_reconstruction.h).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {

// Intervals split at their midpoints where `split` says, with their degree
// and line bound (and its peak) kept by both halves.
void splitIntervals(const std::vector<bool>& split, std::vector<double>& knots,
                    std::vector<int>& degree, std::vector<double>& bound,
                    std::vector<double>& peak) {
  std::vector<double> k{knots[0]}, b, p;
  std::vector<int> d;
  const bool withBounds = !bound.empty();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const int halves = split[i] ? 2 : 1;
    for (int h = 0; h < halves; ++h) {
      if (h == 0 && split[i]) k.push_back(0.5 * (knots[i] + knots[i + 1]));
      if (h == 1 || !split[i]) k.push_back(knots[i + 1]);
      d.push_back(degree[i]);
      if (withBounds) {
        b.push_back(bound[i]);
        p.push_back(peak[i]);
      }
    }
  }
  knots = std::move(k);
  degree = std::move(d);
  if (withBounds) {
    bound = std::move(b);
    peak = std::move(p);
  }
}

}  // namespace

std::size_t FaceReconstruction::verifyCells(std::span<const Emitter> emitters,
                                            const LineOptions& options, int rounds,
                                            std::size_t maxCells) {
  const Vec3d normals[1] = {frame_.normal};
  std::size_t missing = 0;
  for (int round = 0;; ++round) {
    // Two check points per cell, off its nodes, a quarter of the way in
    // from opposite corners: where the light falls to zero at a cell's
    // side (the line where an emitter's plane meets the receiver) the
    // relative error is largest next to that side, and a centre check
    // alone missed it (office walls under the panels' plane: 7% at 5%).
    constexpr int kChecks = 2;
    std::vector<Vec3d> points;
    std::vector<double> s, t;
    for (const FaceCell& c : cells_)
      for (const double x : {0.25, 0.75}) {
        s.push_back(knotsU_[c.i] + x * (knotsU_[c.i + 1] - knotsU_[c.i]));
        t.push_back(knotsV_[c.j] + x * (knotsV_[c.j + 1] - knotsV_[c.j]));
        points.push_back(frame_.point(s.back(), t.back()));
      }
    std::vector<double> exact(points.size(), 0.0), one(points.size());
    EvaluationCounter counter;
    for (const Emitter& e : emitters) {
      irradianceBatch(e, points, normals, one, counter);
      for (std::size_t k = 0; k < one.size(); ++k)
        exact[k] += one[k];
    }
    evaluations_ += counter.counts();
    const double peak = values_.empty() ? 0 : *std::max_element(values_.begin(), values_.end());
    std::vector<bool> splitU(knotsU_.size() - 1, false), splitV(knotsV_.size() - 1, false);
    missing = 0;
    for (std::size_t k = 0; k < cells_.size(); ++k) {
      bool passes = true;
      for (std::size_t q = kChecks * k; q < kChecks * (k + 1) && passes; ++q) {
        const double allowed = std::max(
            options.tolerance * std::max(exact[q], options.floor * peak), options.absolute);
        passes = std::abs((*this)(s[q], t[q]) - exact[q]) <= allowed;
      }
      if (passes) continue;
      ++missing;
      const FaceCell& c = cells_[k];
      // Intervals no shorter than the lines' own limit.
      if (knotsU_[c.i + 1] - knotsU_[c.i] > 2 * options.minLength) splitU[c.i] = true;
      if (knotsV_[c.j + 1] - knotsV_[c.j] > 2 * options.minLength) splitV[c.j] = true;
    }
    const auto count = [](const std::vector<bool>& v) {
      return static_cast<std::size_t>(std::count(v.begin(), v.end(), true));
    };
    const std::size_t newU = knotsU_.size() - 1 + count(splitU);
    const std::size_t newV = knotsV_.size() - 1 + count(splitV);
    if (missing == 0 || round == rounds || newU * newV == cells_.size() || newU * newV > maxCells)
      break;

    // The refined grid; nodes on old node lines keep their values.
    const std::vector<double> oldU = nodesU_, oldV = nodesV_, oldValues = values_;
    splitIntervals(splitU, knotsU_, degreeU_, boundU_, peakU_);
    splitIntervals(splitV, knotsV_, degreeV_, boundV_, peakV_);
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
    std::vector<double> freshValues(freshPoints.size(), 0.0), part(freshPoints.size());
    EvaluationCounter grid;
    for (const Emitter& e : emitters) {
      irradianceBatch(e, freshPoints, normals, part, grid);
      for (std::size_t k = 0; k < part.size(); ++k)
        freshValues[k] += part[k];
    }
    evaluations_ += grid.counts();
    for (std::size_t k = 0; k < fresh.size(); ++k)
      values_[fresh[k]] = freshValues[k];
    makeCells(!boundU_.empty());
  }
  return missing;
}

}  // namespace isolux
