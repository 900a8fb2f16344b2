#include "solver/final_gather.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <numbers>
#include <numeric>
#include <utility>
#include <vector>

#include "core/cancellation.h"
#include "core/parallel.h"
#include "solver/indirect_gather.h"
#include "solver/indirect_refinement.h"
#include "solver/ray_visibility.h"

namespace isolux {

namespace {

constexpr double kPi = std::numbers::pi;

// Shadow rays per shooter triangle in the final gather: 4 x 4 sub-patches,
// also on each piece near a point (solver/indirect_gather.h). Fewer rays
// darken the ceiling inside the panels' outlines (it sees the far walls'
// top bands through narrow slits), and fewer per piece than per element
// let thin blockers through (bench/indirect_accuracy.cpp measures both).
// The gather builds its own ray scene and occluder set, once per solve.
constexpr int kGatherSubdivisions = 4;

// The pieces' own gather (RadiosityOptions::gatherPieceIndirect) runs while
// it costs at most this share of the refinement's factor budget.
constexpr double kPieceFactorShare = 0.3;

// E_dir at points of the surfaces: the given direct light, or the emitters'
// shots (the first `emitters` shooters) through the visibility.
std::vector<Rgb> directAt(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                          std::span<const Shooter> shooters, std::size_t emitters,
                          const ElementVisibility& visibility, const DirectIrradiance* direct,
                          std::span<const Vec3d> points, std::span<const int> on) {
  std::vector<Rgb> out(points.size());
  if (direct) {
    parallelFor(std::size_t(0), points.size(), [&](std::size_t q) {
      throwIfCancelled();  // exact direct light: tens of thousands of points
      out[q] = (*direct)(static_cast<std::size_t>(on[q]), points[q]);
    });
    return out;
  }
  for (std::size_t k = 0; k < emitters; ++k) {
    const Shooter& emitter = shooters[k];
    const Rgb exitance = surfaces[static_cast<std::size_t>(emitter.surface)].radiance * kPi;
    const auto shot = visibility.shot(emitter.polygon, emitter.surface, mesh);
    parallelFor(std::size_t(0), points.size(), [&](std::size_t q) {
      const ReceivingPoint receiver{points[q], mesh.normals[static_cast<std::size_t>(on[q])], on[q],
                                    points.subspan(q, 1)};
      const double f = shot->factorAt(receiver) / kPi;
      if (f > 0) out[q] += exitance * f;
    });
  }
  return out;
}

// Points of the given elements, steps^2 each (the centroids of their
// subPatches, in its order), and the surface each lies on.
struct ElementPoints {
  std::vector<Vec3d> points;
  std::vector<int> on;
};
ElementPoints elementPoints(const ElementMesh& mesh, std::span<const std::size_t> elements,
                            int steps) {
  const auto per = static_cast<std::size_t>(steps * steps);
  ElementPoints out;
  out.points.resize(elements.size() * per);
  out.on.resize(out.points.size());
  parallelFor(std::size_t(0), elements.size(), [&](std::size_t k) {
    const std::size_t i = elements[k];
    const auto c = mesh.corners(mesh.elements[i]);
    const std::vector<SubPatch> patches = subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, steps);
    for (std::size_t m = 0; m < per; ++m) {
      out.points[k * per + m] = (patches[m][0] + patches[m][1] + patches[m][2]) / 3.0;
      out.on[k * per + m] = mesh.elements[i].surface;
    }
  });
  return out;
}

// The gather's pieces of every element (steps^2 each, in subPatches
// order): their centroids and the direct irradiance there (directAt).
struct Pieces {
  std::vector<Vec3d> centroids;
  std::vector<int> surfaces;
  std::vector<Rgb> direct;  // W/m^2 per channel
};
Pieces piecesOf(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                std::span<const Shooter> shooters, std::size_t emitters,
                const ElementVisibility& visibility, const DirectIrradiance* direct, int steps) {
  std::vector<std::size_t> all(mesh.elements.size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  ElementPoints points = elementPoints(mesh, all, steps);
  Pieces out;
  out.centroids = std::move(points.points);
  out.surfaces = std::move(points.on);
  out.direct =
      directAt(surfaces, mesh, shooters, emitters, visibility, direct, out.centroids, out.surfaces);
  return out;
}

// The final gather, stage by stage: the elements' reflected radiosities,
// the pieces near the points (their E_dir, and E_ind the element's or
// gathered), the gather with its progress and near field, then the
// refinement of its fields.
class FinalGather {
 public:
  FinalGather(std::span<const RadiositySurface> surfaces, const Shooters& shooters,
              const std::shared_ptr<const ElementVisibility>& visibility,
              const DirectIrradiance* direct, const RadiosityOptions& options,
              IndirectSolution& out)
      : surfaces_(surfaces),
        mesh_(out.mesh),
        shooters_(shooters),
        visibility_(visibility),
        direct_(direct),
        options_(options),
        out_(out),
        elements_(out.mesh.elements.size()) {}

  void run();

 private:
  std::vector<Rgb> reflectedLight() const;
  std::shared_ptr<const ElementVisibility> gatherVisibility() const;
  GatherChildren pieces();
  void gatherPieceIndirect(const Pieces& pieces, GatherChildren& children);
  IndirectRefinementOptions refinementOptions() const;
  void reportProgress(IndirectGather& gather, const IndirectRefinementOptions& refinement) const;
  FieldCorrection nearField(const IndirectGather& gather) const;
  std::vector<Rgb> fineRadiosity(std::span<const Vec3d> points, std::span<const int> on,
                                 std::span<const IndirectField> fields) const;

  const Rgb& reflectanceOf(std::size_t i) const {
    return surfaces_[static_cast<std::size_t>(mesh_.elements[i].surface)].reflectance;
  }

  std::span<const RadiositySurface> surfaces_;
  const ElementMesh& mesh_;
  const Shooters& shooters_;
  const std::shared_ptr<const ElementVisibility>& visibility_;
  const DirectIrradiance* direct_;
  const RadiosityOptions& options_;
  IndirectSolution& out_;
  const std::size_t elements_;
  std::vector<Rgb> reflected_;  // per element, rho (E_dir + E_ind), W/m^2 per channel
  std::shared_ptr<const ElementVisibility> gatherVisibility_;
  // The pieces' own gather (gatherPieceIndirect), 0 without it.
  std::size_t piecePoints_ = 0, pieceFactors_ = 0, pieceClusters_ = 0;
};

void FinalGather::run() {
  const auto start = std::chrono::steady_clock::now();
  reflected_ = reflectedLight();
  gatherVisibility_ = gatherVisibility();
  GatherChildren children = options_.gatherSteps > 0 ? pieces() : GatherChildren{};
  IndirectGather gather(mesh_, reflected_, *gatherVisibility_, std::move(children),
                        options_.gatherClusters);
  const IndirectRefinementOptions refinement = refinementOptions();
  if (options_.gatherProgress) reportProgress(gather, refinement);
  const FieldCorrection near = options_.nearField.depth > 0 && options_.gatherSteps > 0
                                   ? nearField(gather)
                                   : FieldCorrection{};
  RefinedIndirect refined =
      refinedIndirectFields(mesh_, out_.indirect, out_.direct, gather, refinement, near);
  out_.fields = std::move(refined.fields);
  out_.gather = {
      .points = refined.points,
      .pieces = piecePoints_,
      .triangles = refined.triangles,
      .rounds = refined.rounds,
      .nearPoints = refined.nearPoints,
      .nearRounds = refined.nearRounds,
      .converged = refined.converged,
      .seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
      .factors = pieceFactors_ + gather.factors(),
      .clusters = pieceClusters_ + gather.clustersTaken()};
}

std::vector<Rgb> FinalGather::reflectedLight() const {
  std::vector<Rgb> reflected(elements_);
  for (std::size_t i = 0; i < elements_; ++i)
    reflected[i] = reflectanceOf(i) * (out_.direct[i] + out_.indirect[i]);
  return reflected;
}

// The options' gather visibility, else the shooting's when that was given,
// else shadow rays on kGatherSubdivisions^2 sub-patches.
std::shared_ptr<const ElementVisibility> FinalGather::gatherVisibility() const {
  return options_.gatherVisibility ? options_.gatherVisibility
         : options_.visibility     ? visibility_
                                   : chooseVisibility(surfaces_, kGatherSubdivisions);
}

// The pieces: rho (E_dir + E_ind) with E_dir at their centroids and E_ind
// the element's, or (gatherPieceIndirect) gathered from the whole elements
// at coarser points of the element: the reflected light varies within a
// large element too (a ceiling towards a bright wall).
GatherChildren FinalGather::pieces() {
  GatherChildren children;
  children.steps = options_.gatherSteps;
  children.near = options_.gatherNear;
  const auto per = static_cast<std::size_t>(options_.gatherSteps * options_.gatherSteps);
  const Pieces pieces = piecesOf(surfaces_, mesh_, shooters_.all, shooters_.emitters, *visibility_,
                                 direct_, options_.gatherSteps);
  children.reflected.resize(elements_ * per);
  for (std::size_t q = 0; q < elements_ * per; ++q)
    children.reflected[q] = reflectanceOf(q / per) * (pieces.direct[q] + out_.indirect[q / per]);
  gatherPieceIndirect(pieces, children);
  return children;
}

// The pieces' E_ind gathered from the whole elements (not from their
// pieces, which was no more accurate at about the same cost), only where
// the element reflects, and only while that gather costs at most
// kPieceFactorShare of the refinement's factor budget (a scene of many
// elements would need several times the whole budget). Gathered at
// gatherIndirectSteps^2 points per element (coarser than the pieces: E_ind
// is smooth), each piece taking its nearest.
void FinalGather::gatherPieceIndirect(const Pieces& pieces, GatherChildren& children) {
  const auto per = static_cast<std::size_t>(options_.gatherSteps * options_.gatherSteps);
  const int coarseSteps = std::min(options_.gatherIndirectSteps, options_.gatherSteps);
  const auto perCoarse = static_cast<std::size_t>(coarseSteps * coarseSteps);
  std::vector<std::size_t> reflecting;  // elements
  for (std::size_t i = 0; i < elements_; ++i)
    if (maxChannel(reflectanceOf(i)) > 0) reflecting.push_back(i);
  const IndirectGather first(mesh_, reflected_, *gatherVisibility_, {}, options_.gatherClusters);
  const double factors =
      static_cast<double>(reflecting.size() * perCoarse) * static_cast<double>(first.shooters());
  if (!(options_.gatherPieceIndirect && coarseSteps > 0 &&
        factors <= kPieceFactorShare * options_.refinement.maxFactors))
    return;
  const ElementPoints coarse = elementPoints(mesh_, reflecting, coarseSteps);
  const std::vector<Rgb> gathered = first.at(coarse.points, coarse.on);
  piecePoints_ = first.gathered();
  pieceFactors_ = first.factors();
  pieceClusters_ = first.clustersTaken();
  parallelFor(std::size_t(0), reflecting.size(), [&](std::size_t k) {
    const std::size_t i = reflecting[k];
    for (std::size_t q = i * per; q < (i + 1) * per; ++q) {
      std::size_t nearest = k * perCoarse;
      for (std::size_t m = nearest + 1; m < (k + 1) * perCoarse; ++m)
        if (length(coarse.points[m] - pieces.centroids[q]) <
            length(coarse.points[nearest] - pieces.centroids[q]))
          nearest = m;
      children.reflected[q] = reflectanceOf(i) * (pieces.direct[q] + gathered[nearest]);
    }
  });
}

// The options' refinement; minEdge 0: elementSize / 32.
IndirectRefinementOptions FinalGather::refinementOptions() const {
  IndirectRefinementOptions refinement = options_.refinement;
  if (!(refinement.minEdge > 0)) refinement.minEdge = options_.elementSize / 32;
  return refinement;
}

// The gather's points over the refinement's budget of points, to
// options.gatherProgress. With clusters the factor budget is set by the
// vertices' cost: at most 18 points per element (a shorter solve ends
// below 100%).
void FinalGather::reportProgress(IndirectGather& gather,
                                 const IndirectRefinementOptions& refinement) const {
  const double budget = static_cast<double>(
      refinementPointBudget(mesh_, gather.clustered() ? 1 : gather.shooters(), refinement));
  options_.gatherProgress(0);
  gather.setProgress([&options = options_, budget](double points) {
    options.gatherProgress(std::min(1.0, points / std::max(budget, 1.0)));
  });
}

// The near field's second pass (NearField, solver/indirect_gather.h): the
// pieces close to a node, finely, with E_ind from the first pass's fields
// and E_dir at each sub-triangle.
FieldCorrection FinalGather::nearField(const IndirectGather& gather) const {
  return [this, &gather](std::span<const Vec3d> points, std::span<const int> on,
                         std::span<const IndirectField> fields) {
    const FineRadiosity fine = [this, fields](std::span<const Vec3d> at,
                                              std::span<const int> where) {
      return fineRadiosity(at, where, fields);
    };
    return gather.nearCorrection(points, on, fine, options_.nearField);
  };
}

// rho (E_dir + E_ind) at points of the surfaces, E_ind from `fields`.
std::vector<Rgb> FinalGather::fineRadiosity(std::span<const Vec3d> points, std::span<const int> on,
                                            std::span<const IndirectField> fields) const {
  std::vector<Rgb> b = directAt(surfaces_, mesh_, shooters_.all, shooters_.emitters, *visibility_,
                                direct_, points, on);
  parallelFor(std::size_t(0), b.size(), [&](std::size_t i) {
    const auto s = static_cast<std::size_t>(on[i]);
    b[i] = surfaces_[s].reflectance * (b[i] + fields[s].channelsAt(points[i]));
  });
  return b;
}

}  // namespace

void finalGather(std::span<const RadiositySurface> surfaces, const Shooters& shooters,
                 const std::shared_ptr<const ElementVisibility>& visibility,
                 const DirectIrradiance* direct, const RadiosityOptions& options,
                 IndirectSolution& out) {
  FinalGather(surfaces, shooters, visibility, direct, options, out).run();
}

}  // namespace isolux
