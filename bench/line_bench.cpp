// Structured sampling along lines against uniform sampling (issue "line
// sampling"): for each line of a fixed set and each tolerance, the
// evaluations the structured method spends, its true maximum error, and the
// fewest uniform linear and uniform quadratic samples that reach the same
// true error. Then wall times per line (Google Benchmark).
//
//   build/release/bench/isolux_bench_line            (table, then timings)
//   build/release/bench/isolux_bench_line --table-only
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sampling/line_sampling.h"

namespace isolux {
namespace {

std::vector<Vec3d> rectangle(double x0, double x1, double y0, double y1, double z) {
  return {{x0, y0, z}, {x0, y1, z}, {x1, y1, z}, {x1, y0, z}};  // facing down
}

struct BenchLine {
  std::string name;
  std::vector<Emitter> emitters;
  Vec3d from, to, normal;
};

std::vector<BenchLine> lineSet() {
  std::vector<BenchLine> set;
  const Emitter lamp = PolygonEmitter::fromVertices(rectangle(-0.5, 0.5, -0.3, 0.3, 1.0), 1.0);
  set.push_back({"rectangle, floor, centred", {lamp}, {-3, 0.1, 0}, {3, 0.1, 0}, {0, 0, 1}});
  set.push_back({"rectangle, floor, long tail", {lamp}, {-1.5, 0.2, 0}, {6, 0.2, 0}, {0, 0, 1}});
  set.push_back({"rectangle, high, wide",
                 {PolygonEmitter::fromVertices(rectangle(-1, 1, -0.6, 0.6, 2.8), 1.0)},
                 {-5, -0.5, 0},
                 {5, 0.3, 0},
                 {0, 0, 1}});
  // A tilted receiver plane (normal 20 degrees from the vertical).
  const Vec3d tilted = normalize(Vec3d{0.34, 0, 0.94});
  set.push_back({"rectangle, tilted receiver",
                 {lamp},
                 {-3, 0, 3 * 0.34 / 0.94},
                 {3, 0, -3 * 0.34 / 0.94},
                 tilted});
  set.push_back(
      {"triangle, floor",
       {PolygonEmitter::fromVertices({{0.6, 0, 1.2}, {-0.4, -0.5, 1.2}, {-0.4, 0.5, 1.2}}, 1.0)},
       {-3, -0.2, 0},
       {3, 0.4, 0},
       {0, 0, 1}});
  set.push_back({"disc, floor",
                 {DiscEmitter{{0, 0, 1.5}, {0, 0, -1}, 0.4, 1.0}},
                 {-4, 0.3, 0},
                 {4, 0.3, 0},
                 {0, 0, 1}});
  set.push_back({"disc, tilted",
                 {DiscEmitter{{0, 0, 1.5}, normalize(Vec3d{0.3, 0, -1}), 0.4, 1.0}},
                 {-4, 0.3, 0},
                 {4, 0.3, 0},
                 {0, 0, 1}});
  // A wall beside the lamp: vertical receiver, line running down it.
  set.push_back({"rectangle, wall", {lamp}, {1.5, 0, 1.2}, {1.5, 0, -2}, {-1, 0, 0}});
  return set;
}

struct Row {
  std::string line;
  double tolerance;
  std::uint64_t values, derivatives;
  std::size_t segments;
  double error;
  int uniformLinear, uniformQuadratic;
  double linearErrorAtSameCount;  // uniform linear with as many samples as structured used
};

// The fewest uniform samples whose true error is at most `target`
// (doubling, then bisection; the error is not exactly monotone in N, so the
// bisection's answer is checked and walked up if needed).
template <class Method>
int fewestUniform(const BenchLine& l, double target, double floor, Method method, int step) {
  auto errorAt = [&](int n) {
    LineFunction f(l.emitters, l.from, l.to, l.normal);
    return measureLineError(f, method(f, n).poly, floor, 8192).maxRelative;
  };
  int lo = step == 2 ? 3 : 2, hi = lo;
  while (errorAt(hi) > target) {
    lo = hi;
    hi = step == 2 ? 2 * hi + 1 : 2 * hi;
    if (hi > 1 << 20) return -1;
  }
  while (hi - lo > step) {
    int mid = (lo + hi) / 2;
    if (step == 2 && mid % 2 == 0) ++mid;
    if (errorAt(mid) <= target) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

std::vector<Row> evaluationTable() {
  std::vector<Row> rows;
  const double floor = LineOptions{}.floor;
  for (const BenchLine& l : lineSet()) {
    for (double tol : {0.1, 0.05, 0.01, 0.001}) {
      LineFunction f(l.emitters, l.from, l.to, l.normal);
      LineOptions options;
      options.tolerance = tol;
      const LineReconstruction r = reconstructLine(f, options);
      const double error = measureLineError(f, r.poly, floor, 8192).maxRelative;
      Row row{l.name,
              tol,
              r.evaluations.values,
              r.evaluations.derivatives,
              r.poly.segments().size(),
              error,
              0,
              0,
              0.0};
      {
        LineFunction g(l.emitters, l.from, l.to, l.normal);
        const int n = static_cast<int>(r.evaluations.total());
        row.linearErrorAtSameCount =
            measureLineError(g, uniformLinear(g, n).poly, floor, 8192).maxRelative;
      }
      row.uniformLinear = fewestUniform(l, error, floor, uniformLinear, 1);
      row.uniformQuadratic = fewestUniform(l, error, floor, uniformQuadratic, 2);
      if (!r.unimodal) row.line += " [" + r.fallback + "]";
      rows.push_back(row);
    }
  }
  return rows;
}

void printTable(const std::vector<Row>& rows) {
  std::printf(
      "| line | tolerance | structured evaluations | segments | true max error | "
      "uniform linear, same error | ratio | uniform quadratic, same error | ratio | "
      "uniform linear error, same count | Lin/Struct |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  auto count = [](int n) { return n < 0 ? std::string("> 1e6") : std::to_string(n); };
  auto ratio = [](int n, double d) {
    char b[32];
    if (n < 0) return std::string("> 1e4");
    std::snprintf(b, sizeof b, "%.2f", n / d);
    return std::string(b);
  };
  for (const Row& r : rows) {
    const double n = static_cast<double>(r.values + r.derivatives);
    std::printf("| %s | %g%% | %llu | %zu | %.3g%% | %s | %s | %s | %s | %.3g%% | %.2f |\n",
                r.line.c_str(), 100 * r.tolerance,
                static_cast<unsigned long long>(r.values + r.derivatives), r.segments,
                100 * r.error, count(r.uniformLinear).c_str(), ratio(r.uniformLinear, n).c_str(),
                count(r.uniformQuadratic).c_str(), ratio(r.uniformQuadratic, n).c_str(),
                100 * r.linearErrorAtSameCount, r.linearErrorAtSameCount / r.error);
  }
}

void BM_Structured(benchmark::State& state) {
  const std::vector<BenchLine> set = lineSet();
  const BenchLine& l = set[static_cast<std::size_t>(state.range(0))];
  LineOptions options;
  options.tolerance = 0.01;
  for (auto _ : state) {
    LineFunction f(l.emitters, l.from, l.to, l.normal);
    benchmark::DoNotOptimize(reconstructLine(f, options).poly.segments().data());
  }
  state.SetLabel(l.name);
}
BENCHMARK(BM_Structured)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);

// Uniform linear with the sample count that matches the structured error at
// 1% on that line (found once, outside the timing).
void BM_UniformLinearSameError(benchmark::State& state) {
  const std::vector<BenchLine> set = lineSet();
  const BenchLine& l = set[static_cast<std::size_t>(state.range(0))];
  LineOptions options;
  options.tolerance = 0.01;
  LineFunction g(l.emitters, l.from, l.to, l.normal);
  const double error =
      measureLineError(g, reconstructLine(g, options).poly, options.floor, 8192).maxRelative;
  const int n = fewestUniform(l, error, options.floor, uniformLinear, 1);
  for (auto _ : state) {
    LineFunction f(l.emitters, l.from, l.to, l.normal);
    benchmark::DoNotOptimize(uniformLinear(f, n).poly.segments().data());
  }
  state.SetLabel(l.name + ", N = " + std::to_string(n));
}
BENCHMARK(BM_UniformLinearSameError)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace isolux

int main(int argc, char** argv) {
  isolux::printTable(isolux::evaluationTable());
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--table-only") == 0) return 0;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
