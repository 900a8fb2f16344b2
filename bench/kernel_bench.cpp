// Kernel throughput (issue "foundation"): evaluations per second of the exact
// polygon irradiance for a quad emitter, with and without horizon clipping,
// single-threaded and through the TBB batch entry point, against a naive
// unclipped kernel written for the compiler to vectorize (the limit we hold
// ourselves to).
//
//   build/release/bench/isolux_bench_kernel --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true   (one command line)
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/fastmath.h"
#include "core/target.h"
#include "sampling/irradiance.h"
#include "sampling/polygon_lanes.h"

namespace isolux {
namespace {

constexpr std::size_t kPoints = 1 << 16;

// A 1 m x 0.6 m luminaire at 2.5 m facing down, over a floor.
std::vector<Vec3d> quad() {
  return {{-0.5, -0.3, 2.5}, {-0.5, 0.3, 2.5}, {0.5, 0.3, 2.5}, {0.5, -0.3, 2.5}};
}

struct Receivers {
  std::vector<Vec3d> points, normals;
};

// Floor points (the emitter is entirely above every horizon), or points on
// walls whose horizon cuts the emitter (every evaluation clips).
Receivers receivers(bool clipped) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  Receivers r;
  for (std::size_t i = 0; i < kPoints; ++i) {
    if (clipped) {
      // Walls through the lamp's footprint: normal horizontal, tilted so the
      // horizon plane passes through the lamp.
      const double a = 3.14159 * u(rng);
      r.points.push_back({0.3 * u(rng), 0.2 * u(rng), 1.5 + 0.5 * u(rng)});
      r.normals.push_back(normalize(Vec3d{std::cos(a), std::sin(a), 0.3}));
    } else {
      r.points.push_back({3 * u(rng), 3 * u(rng), 0});
      r.normals.push_back({0, 0, 1});
    }
  }
  return r;
}

void clippedFraction(benchmark::State& state, const Receivers& r, const PolygonEmitter& e) {
  std::size_t clipped = 0;
  for (std::size_t i = 0; i < kPoints; ++i) {
    int below = 0;
    for (const Vec3d& v : e.vertices)
      below += dot(r.normals[i], v - r.points[i]) <= 0;
    clipped += below > 0 && below < 4;
  }
  state.counters["clipped"] = static_cast<double>(clipped) / kPoints;
}

void BM_PolygonKernel(benchmark::State& state) {
  const bool clipped = state.range(0) != 0;
  const PolygonEmitter e = PolygonEmitter::fromVertices(quad(), 1.0);
  const Receivers r = receivers(clipped);
  double sink = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPoints; ++i)
      sink += polygonFactor(e.vertices, e.normal, r.points[i], r.normals[i]);
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
  clippedFraction(state, r, e);
}
BENCHMARK(BM_PolygonKernel)->Arg(0)->Arg(1)->ArgName("clipped")->Unit(benchmark::kMillisecond);

void BM_Batch(benchmark::State& state) {
  const bool clipped = state.range(0) != 0;
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(state.range(1)));
  const Emitter e = PolygonEmitter::fromVertices(quad(), 1.0);
  const Receivers r = receivers(clipped);
  std::vector<double> out(kPoints);
  EvaluationCounter counter;
  for (auto _ : state) {
    irradianceBatch(e, r.points, r.normals, out, counter);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}
BENCHMARK(BM_Batch)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->ArgNames({"clipped", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Receiver points and normals as separate coordinate arrays (structure of
// arrays), the layout a vectorizing loop wants.
struct ReceiverArrays {
  std::vector<double> px, py, pz, nx, ny, nz;
  explicit ReceiverArrays(const Receivers& r) {
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      px.push_back(r.points[i].x);
      py.push_back(r.points[i].y);
      pz.push_back(r.points[i].z);
      nx.push_back(r.normals[i].x);
      ny.push_back(r.normals[i].y);
      nz.push_back(r.normals[i].z);
    }
  }
};

// The naive limit: Lambert's formula for an emitter entirely above the
// horizon, no one-sidedness, no clipping, no compensated arithmetic, with
// the same inline angle function, in a structure-of-arrays loop the
// compiler can vectorize, compiled with the same clones as the kernel.
ISOLUX_HOT void naiveKernel(const std::vector<Vec3d>& v, const double* px, const double* py,
                            const double* pz, const double* nx, const double* ny, const double* nz,
                            double* out, std::size_t n) {
  const std::size_t k = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0;
    for (std::size_t e = 0; e < k; ++e) {
      const Vec3d& a = v[(e + 1) % k];
      const Vec3d& b = v[e];
      const double ax = a.x - px[i], ay = a.y - py[i], az = a.z - pz[i];
      const double bx = b.x - px[i], by = b.y - py[i], bz = b.z - pz[i];
      const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
      const double s = std::sqrt(cx * cx + cy * cy + cz * cz);
      const double d = ax * bx + ay * by + az * bz;
      sum += angleOf(s, d) * (nx[i] * cx + ny[i] * cy + nz[i] * cz) / s;
    }
    out[i] = 0.5 * sum;
  }
}

void BM_NaiveUnclipped(benchmark::State& state) {
  const PolygonEmitter e = PolygonEmitter::fromVertices(quad(), 1.0);
  const Receivers r = receivers(false);
  const ReceiverArrays a(r);
  std::vector<double> out(kPoints);
  for (auto _ : state) {
    naiveKernel(e.vertices, a.px.data(), a.py.data(), a.pz.data(), a.nx.data(), a.ny.data(),
                a.nz.data(), out.data(), kPoints);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}
BENCHMARK(BM_NaiveUnclipped)->Unit(benchmark::kMillisecond);

// The same naive limit on four points at a time with the batch's vector
// types (sampling/polygon_lanes.h): what the lane kernel is held against.
ISOLUX_HOT void naiveLanes(const std::vector<Vec3d>& v, const double* px, const double* py,
                           const double* pz, const double* nx, const double* ny, const double* nz,
                           double* out, std::size_t n) {
  using kernel::V4Vec;
  const std::size_t k = v.size();
  for (std::size_t i = 0; i + kernel::kLanes <= n; i += kernel::kLanes) {
    const V4Vec x{{px[i], px[i + 1], px[i + 2], px[i + 3]},
                  {py[i], py[i + 1], py[i + 2], py[i + 3]},
                  {pz[i], pz[i + 1], pz[i + 2], pz[i + 3]}};
    const V4Vec nn{{nx[i], nx[i + 1], nx[i + 2], nx[i + 3]},
                   {ny[i], ny[i + 1], ny[i + 2], ny[i + 3]},
                   {nz[i], nz[i + 1], nz[i + 2], nz[i + 3]}};
    v4d sum = kernel::splat(0.0);
    v4m ignored = {0, 0, 0, 0};
    for (std::size_t e = 0; e < k; ++e) {
      const Vec3d& a = v[(e + 1) % k];
      const Vec3d& b = v[e];
      const V4Vec ra{a.x - x.x, a.y - x.y, a.z - x.z}, rb{b.x - x.x, b.y - x.y, b.z - x.z};
      sum += kernel::lanes::edgeTerms(ra, rb, nn, false, ignored);
    }
    for (int l = 0; l < kernel::kLanes; ++l)
      out[i + l] = 0.5 * sum[l];
  }
}

void BM_NaiveLanes(benchmark::State& state) {
  const PolygonEmitter e = PolygonEmitter::fromVertices(quad(), 1.0);
  const Receivers r = receivers(false);
  const ReceiverArrays a(r);
  std::vector<double> out(kPoints);
  for (auto _ : state) {
    naiveLanes(e.vertices, a.px.data(), a.py.data(), a.pz.data(), a.nx.data(), a.ny.data(),
               a.nz.data(), out.data(), kPoints);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPoints));
}
BENCHMARK(BM_NaiveLanes)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace isolux

BENCHMARK_MAIN();
