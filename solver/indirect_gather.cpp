#include "solver/indirect_gather.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <memory>
#include <numbers>

#include "core/cancellation.h"
#include "core/error.h"

namespace isolux {

IndirectGather::IndirectGather(const ElementMesh& mesh, std::span<const Rgb> reflected,
                               const ElementVisibility& visibility)
    : mesh_(mesh), reflected_(reflected), visibility_(visibility) {
  ISOLUX_CHECK_EQ(reflected.size(), mesh.elements.size());
  for (std::size_t j = 0; j < mesh.elements.size(); ++j)
    if (maxChannel(reflected[j]) > 0) shooters_.push_back(j);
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
  std::vector<std::unique_ptr<ShotVisibility>> batch;
  for (std::size_t first = 0; first < shooters_.size(); first += kBatch) {
    throwIfCancelled();
    const std::size_t size = std::min(kBatch, shooters_.size() - first);
    batch.clear();
    batch.resize(size);
    tbb::parallel_for(std::size_t(0), size, [&](std::size_t k) {
      const RadiosityElement& e = mesh_.elements[shooters_[first + k]];
      const auto c = mesh_.corners(e);
      batch[k] = visibility_.shot(PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1.0}, e.surface,
                                  mesh_, receivers);
    });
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
                const double f = batch[k]->factorAt(receiver) / std::numbers::pi;
                if (f > 0) out[v] = out[v] + reflected_[shooters_[first + k]] * f;
              }
            }
          }
        },
        tbb::simple_partitioner());
  }
  return out;
}

}  // namespace isolux
