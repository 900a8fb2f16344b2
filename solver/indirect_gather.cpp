#include "solver/indirect_gather.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <numbers>
#include <utility>

#include "core/cancellation.h"
#include "core/error.h"
#include "solver/ray_visibility.h"

namespace isolux {

IndirectGather::IndirectGather(const ElementMesh& mesh, std::span<const Rgb> reflected,
                               const ElementVisibility& visibility, GatherChildren children)
    : mesh_(mesh), reflected_(reflected), visibility_(visibility), children_(std::move(children)) {
  ISOLUX_CHECK_EQ(reflected.size(), mesh.elements.size());
  const std::size_t n = mesh.elements.size();
  if (children_.steps > 0) {
    const auto per = static_cast<std::size_t>(children_.steps * children_.steps);
    ISOLUX_CHECK_EQ(children_.reflected.size(), per * n);
    means_.resize(n);
    reach_.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      Rgb sum;
      for (std::size_t c = 0; c < per; ++c)
        sum = sum + children_.reflected[j * per + c];
      means_[j] = sum * (1.0 / static_cast<double>(per));
      const auto corners = mesh.corners(mesh.elements[j]);
      double longest = 0;
      for (int e = 0; e < 3; ++e)
        longest = std::max(longest, length(corners[static_cast<std::size_t>((e + 1) % 3)] -
                                           corners[static_cast<std::size_t>(e)]));
      reach_[j] = children_.near * longest * children_.near * longest;
    }
    reflected_ = means_;
  }
  for (std::size_t j = 0; j < n; ++j)
    if (maxChannel(reflected_[j]) > 0) shooters_.push_back(j);
}

std::vector<Rgb> IndirectGather::at(std::span<const Vec3d> points,
                                    std::span<const int> surfaces) const {
  ISOLUX_CHECK_EQ(points.size(), surfaces.size());
  const std::size_t count = points.size();
  std::vector<Rgb> out(count);
  gathered_ += count;
  if (count == 0) return out;

  // Shots in batches (their set-up in parallel), each batch received by
  // chunks of points in parallel; a point adds the batch's shots in order.
  constexpr std::size_t kBatch = 16, kChunk = 16;
  const std::size_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<char> receivers(mesh_.surfaceCount(), 0);
  for (int s : surfaces)
    receivers[static_cast<std::size_t>(s)] = 1;
  // Every shooter's shot, prepared for every surface, once for all calls
  // (the refinement asks six times: 0.65 s of set-up each on the office).
  std::call_once(prepared_, [&] {
    shots_.resize(shooters_.size());
    tbb::parallel_for(std::size_t(0), shooters_.size(), [&](std::size_t k) {
      const RadiosityElement& e = mesh_.elements[shooters_[k]];
      const auto c = mesh_.corners(e);
      shots_[k] =
          visibility_.shot(PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1.0}, e.surface, mesh_);
    });
  });
  std::vector<std::unique_ptr<ShotVisibility>> subBatch;
  const std::size_t per =
      children_.steps > 0 ? static_cast<std::size_t>(children_.steps * children_.steps) : 0;
  for (std::size_t first = 0; first < shooters_.size(); first += kBatch) {
    throwIfCancelled();
    const std::size_t size = std::min(kBatch, shooters_.size() - first);
    const std::span<const std::unique_ptr<ShotVisibility>> batch(shots_.data() + first, size);
    // The pieces of the elements near some point of this call, each
    // sharing its element's culling where the strategy can.
    subBatch.clear();
    subBatch.resize(size * per);
    if (per > 0) {
      tbb::parallel_for(std::size_t(0), size, [&](std::size_t k) {
        const std::size_t j = shooters_[first + k];
        const Vec3d& centre = mesh_.elements[j].centroid;
        if (std::none_of(points.begin(), points.end(),
                         [&](const Vec3d& p) { return lengthSquared(p - centre) < reach_[j]; }))
          return;
        const RadiosityElement& e = mesh_.elements[j];
        const auto c = mesh_.corners(e);
        const std::vector<SubPatch> pieces =
            subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, children_.steps);
        for (std::size_t q = 0; q < per; ++q) {
          const PolygonEmitter piece{{pieces[q][0], pieces[q][1], pieces[q][2]}, e.normal, 1.0};
          std::unique_ptr<ShotVisibility> shot = batch[k]->part(piece);
          subBatch[k * per + q] =
              shot ? std::move(shot) : visibility_.shot(piece, e.surface, mesh_, receivers);
        }
      });
    }
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t c = range.begin(); c < range.end(); ++c) {
            const std::size_t end = std::min(count, (c + 1) * kChunk);
            for (std::size_t v = c * kChunk; v < end; ++v) {
              const int surface = surfaces[v];
              const ReceivingPoint receiver{points[v],
                                            mesh_.normals[static_cast<std::size_t>(surface)],
                                            surface, points.subspan(v, 1)};
              for (std::size_t k = 0; k < size; ++k) {
                const std::size_t j = shooters_[first + k];
                if (per > 0 && lengthSquared(points[v] - mesh_.elements[j].centroid) < reach_[j]) {
                  for (std::size_t q = 0; q < per; ++q) {
                    const double f = subBatch[k * per + q]->factorAt(receiver) / std::numbers::pi;
                    if (f > 0) out[v] = out[v] + children_.reflected[j * per + q] * f;
                  }
                  continue;
                }
                const double f = batch[k]->factorAt(receiver) / std::numbers::pi;
                if (f > 0) out[v] = out[v] + reflected_[j] * f;
              }
            }
          }
        },
        tbb::simple_partitioner());
  }
  return out;
}

}  // namespace isolux
