// Discontinuity meshing against the number of occluders (issue #6, "Speed
// and scale"): a 10 x 10 m floor (the receiver) under 4 square emitters at
// 3 m and N random axis-aligned boxes standing on it. Per N: shaft culling
// of the (floor, emitter) pairs, the discontinuity segments, the
// arrangement of one emitter's and of all four emitters' segments, the
// classification of its faces by backprojection, and the exact occluded
// factor at random floor points. Figures in BENCHMARKS.md.
//
//   build/release/bench/isolux_bench_meshing --table [OUT.csv] [MAX_BOXES]
//     one run per N = 10, 100, 1000 (up to MAX_BOXES), a table on stdout,
//     the CSV for scripts/plot_meshing_scale.sh
//   build/release/bench/isolux_bench_meshing [Google Benchmark flags]
//     the same phases as Google Benchmark cases (N = 10 and 100 only for
//     the arrangement: one N = 1000 arrangement takes minutes)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "bench/box_room.h"
#include "meshing/backprojection.h"
#include "meshing/discontinuities.h"
#include "meshing/discontinuity_mesh.h"
#include "meshing/occluders.h"
#include "meshing/shaft.h"

namespace isolux {
namespace {

std::vector<int> allBut(const OccluderSet& set, int excludedId) {
  std::vector<int> out;
  for (std::size_t k = 0; k < set.occluders().size(); ++k)
    if (set.occluders()[k].id != excludedId) out.push_back(static_cast<int>(k));
  return out;
}

// The floor's candidates for one emitter, shaft-culled.
std::vector<int> pairCandidates(const Room& room, const PolygonEmitter& emitter) {
  const int excluded[] = {kFloorId};
  return room.occluders.candidates(Shaft(room.floor, emitter.vertices), excluded);
}

// The visibility of an emitter from a floor point, past the occluders in
// the shaft of the point and the emitter.
Visibility visibilityAt(const Room& room, int emitter, const Vec3d& p) {
  const PolygonEmitter& e = room.emitters[static_cast<std::size_t>(emitter)];
  const int excluded[] = {kFloorId};
  const std::vector<int> c = room.occluders.candidates(Shaft({&p, 1}, e.vertices), excluded);
  return visibleRegion(e, p, room.receiver.frame.w, room.occluders, c).visibility;
}

// This thread's CPU time, s: every phase but the classification runs on
// one thread, and the machine's 2 cores are shared, so wall time would
// measure the other jobs.
double now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
// The process's CPU time, s, over every thread: the classification runs
// its emitters in parallel (DiscontinuityMesh::classify).
double processNow() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

// The median time of `repeats` runs of f, s.
template <class F>
double medianSeconds(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const double start = now();
    f();
    t.push_back(now() - start);
  }
  return median(t);
}

// ---- The table ----------------------------------------------------------

struct Row {
  int boxes = 0;
  std::size_t occluders = 0;
  double candidatesCulled = 0, candidatesAll = 0;   // per pair (mean over the 4 emitters)
  double tCandidates = 0;                           // s per pair, median
  double tSegmentsCulled = 0, tSegmentsAll = 0;     // s per pair, median
  std::size_t segmentsCulled = 0, segmentsAll = 0;  // over the 4 emitters
  double tMeshOne = 0;                              // s per emitter, median over the 4
  MeshCounts one;                                   // the largest one-emitter mesh
  double tMeshAll = 0;
  MeshCounts all;
  bool valid = true;
  double tClassify = 0;
  bool classifyEstimated = false;
  double pointCandidates = 0, tPointCulled = 0, tPointAll = 0;  // median per (point, emitter)
};

void meshAndClassify(const Room& room, std::span<const DiscontinuitySegment> segments,
                     std::size_t classifyLimit, Row& row);
void pointQueries(const Room& room, std::span<const int> everything, Row& row);

// `fullMesh`: false for the N = 1000 room, where only emitter 0's
// arrangement is built (the four-emitter one has millions of faces: too
// long and too big for the shared machine) and nothing is classified.
Row measure(int boxes, bool bottoms, std::size_t classifyLimit, bool fullMesh) {
  const Room room = makeRoom(boxes, bottoms);
  Row row;
  row.boxes = boxes;
  row.occluders = room.occluders.occluders().size();
  const std::vector<int> everything = allBut(room.occluders, kFloorId);
  std::vector<DiscontinuitySegment> segments;
  std::vector<double> tCandidates, tCulled, tAll, tOne;
  for (std::size_t e = 0; e < room.emitters.size(); ++e) {
    const PolygonEmitter& emitter = room.emitters[e];
    std::vector<int> c;
    tCandidates.push_back(medianSeconds(5, [&] { c = pairCandidates(room, emitter); }));
    row.candidatesCulled += static_cast<double>(c.size()) / 4;
    row.candidatesAll += static_cast<double>(everything.size()) / 4;
    std::vector<DiscontinuitySegment> culled, unculled;
    const int index = static_cast<int>(e);
    tCulled.push_back(medianSeconds(3, [&] {
      culled = discontinuitySegments(room.receiver, emitter, index, room.occluders, c);
    }));
    tAll.push_back(medianSeconds(3, [&] {
      unculled = discontinuitySegments(room.receiver, emitter, index, room.occluders, everything);
    }));
    row.segmentsCulled += culled.size();
    row.segmentsAll += unculled.size();
    segments.insert(segments.end(), culled.begin(), culled.end());
    if (!fullMesh && e > 0) continue;
    const double start = now();
    const DiscontinuityMesh mesh(room.receiver, culled, 1);
    tOne.push_back(now() - start);
    row.valid = row.valid && mesh.valid();
    if (mesh.counts().faces > row.one.faces) row.one = mesh.counts();
    std::fprintf(stderr, "  N=%d emitter %zu: %zu segments, mesh %.3g s, %zu faces\n", boxes, e,
                 culled.size(), tOne.back(), mesh.counts().faces);
  }
  row.tCandidates = median(tCandidates);
  row.tSegmentsCulled = median(tCulled);
  row.tSegmentsAll = median(tAll);
  row.tMeshOne = median(tOne);

  row.tMeshAll = row.tClassify = std::numeric_limits<double>::quiet_NaN();
  if (fullMesh) meshAndClassify(room, segments, classifyLimit, row);
  pointQueries(room, everything, row);
  return row;
}

void meshAndClassify(const Room& room, std::span<const DiscontinuitySegment> segments,
                     std::size_t classifyLimit, Row& row) {
  const int boxes = row.boxes;
  double start = now();
  DiscontinuityMesh mesh(room.receiver, segments, 4);
  row.tMeshAll = now() - start;
  row.all = mesh.counts();
  row.valid = row.valid && mesh.valid();
  std::fprintf(stderr, "  N=%d all emitters: mesh %.3g s, %zu faces\n", boxes, row.tMeshAll,
               row.all.faces);

  // Classification: DiscontinuityMesh::classify, which classifies each
  // emitter's extremal mesh and locates every face in it.
  start = processNow();
  mesh.classify([&](int e, const Vec3d& p) { return visibilityAt(room, e, p); });
  row.tClassify = processNow() - start;
  (void)classifyLimit;
}

void pointQueries(const Room& room, std::span<const int> everything, Row& row) {
  // The exact occluded factor at 1000 random floor points, for one
  // emitter each (in turn), with the shaft-culled candidates; and with
  // every occluder at the first 100.
  Random random(8);
  std::vector<double> counts, culled, unculled;
  const int excluded[] = {kFloorId};
  for (int i = 0; i < 1000; ++i) {
    const Vec3d p{random.uniform(0, kRoom), random.uniform(0, kRoom), 0};
    const PolygonEmitter& e = room.emitters[static_cast<std::size_t>(i % 4)];
    double t0 = now();
    const std::vector<int> c = room.occluders.candidates(Shaft({&p, 1}, e.vertices), excluded);
    const OccludedFactor f = occludedFactor(e, p, {0, 0, 1}, room.occluders, c);
    culled.push_back(now() - t0);
    counts.push_back(static_cast<double>(c.size()));
    if (i < 100) {
      t0 = now();
      const OccludedFactor g = occludedFactor(e, p, {0, 0, 1}, room.occluders, everything);
      unculled.push_back(now() - t0);
      benchmark::DoNotOptimize(g.factor);
    }
    benchmark::DoNotOptimize(f.factor);
  }
  row.pointCandidates = median(counts);
  row.tPointCulled = median(culled);
  row.tPointAll = median(unculled);
}

int table(const std::string& out, int maxBoxes) {
  std::FILE* csv = std::fopen(out.c_str(), "w");
  if (!csv) {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 2;
  }
  std::fprintf(csv,
               "boxes,occluders,candidates_culled,candidates_all,candidates_s,segments_culled_s,"
               "segments_all_s,segments_culled,segments_all,mesh_one_s,one_vertices,one_edges,"
               "one_faces,mesh_all_s,all_vertices,all_edges,all_faces,valid,classify_s,"
               "classify_estimated,point_candidates,point_culled_s,point_all_s\n");
  std::printf("%6s %7s %9s %9s %9s %9s %8s %9s %9s %8s %9s %9s %9s %8s %9s %9s\n", "boxes", "occl",
              "cand/pair", "t_cand", "t_seg", "t_seg_all", "segs", "t_mesh1", "t_mesh4", "V(4)",
              "E(4)", "F(4)", "t_class", "pt_cand", "t_point", "t_pt_all");
  for (int boxes : {10, 100, 1000}) {
    if (boxes > maxBoxes) break;
    const Row r = measure(boxes, false, 2000, boxes < 1000);
    std::fprintf(csv,
                 "%d,%zu,%g,%g,%.6g,%.6g,%.6g,%zu,%zu,%.6g,%zu,%zu,%zu,%.6g,%zu,%zu,%zu,%d,%.6g,%d,"
                 "%g,%.6g,%.6g\n",
                 r.boxes, r.occluders, r.candidatesCulled, r.candidatesAll, r.tCandidates,
                 r.tSegmentsCulled, r.tSegmentsAll, r.segmentsCulled, r.segmentsAll, r.tMeshOne,
                 r.one.vertices, r.one.edges, r.one.faces, r.tMeshAll, r.all.vertices, r.all.edges,
                 r.all.faces, r.valid ? 1 : 0, r.tClassify, r.classifyEstimated ? 1 : 0,
                 r.pointCandidates, r.tPointCulled, r.tPointAll);
    std::fflush(csv);
    std::printf(
        "%6d %7zu %9.1f %9.3g %9.3g %9.3g %8zu %9.3g %9.3g %8zu %9zu %9zu %8.3g%s %8.0f %9.3g "
        "%9.3g%s\n",
        r.boxes, r.occluders, r.candidatesCulled, r.tCandidates, r.tSegmentsCulled, r.tSegmentsAll,
        r.segmentsCulled, r.tMeshOne, r.tMeshAll, r.all.vertices, r.all.edges, r.all.faces,
        r.tClassify, r.classifyEstimated ? "*" : " ", r.pointCandidates, r.tPointCulled,
        r.tPointAll, r.valid ? "" : "  INVALID");
    std::fflush(stdout);
  }
  std::fclose(csv);
  return 0;
}

// ---- Google Benchmark cases ---------------------------------------------

const Room& roomOf(int boxes) {
  static const Room rooms[] = {makeRoom(10, false), makeRoom(100, false), makeRoom(1000, false)};
  return rooms[boxes == 10 ? 0 : (boxes == 100 ? 1 : 2)];
}

void BM_PairCandidates(benchmark::State& state) {
  const Room& room = roomOf(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(pairCandidates(room, room.emitters[0]).data());
}
BENCHMARK(BM_PairCandidates)->ArgName("boxes")->Arg(10)->Arg(100)->Arg(1000);

void BM_Segments(benchmark::State& state) {
  const Room& room = roomOf(static_cast<int>(state.range(0)));
  const std::vector<int> c =
      state.range(1) ? pairCandidates(room, room.emitters[0]) : allBut(room.occluders, kFloorId);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        discontinuitySegments(room.receiver, room.emitters[0], 0, room.occluders, c).data());
}
BENCHMARK(BM_Segments)
    ->ArgNames({"boxes", "culled"})
    ->ArgsProduct({{10, 100, 1000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

void BM_MeshOneEmitter(benchmark::State& state) {
  const Room& room = roomOf(static_cast<int>(state.range(0)));
  const std::vector<DiscontinuitySegment> segments = discontinuitySegments(
      room.receiver, room.emitters[0], 0, room.occluders, pairCandidates(room, room.emitters[0]));
  for (auto _ : state) {
    const DiscontinuityMesh mesh(room.receiver, segments, 1);
    benchmark::DoNotOptimize(mesh.faces().data());
  }
}
BENCHMARK(BM_MeshOneEmitter)->ArgName("boxes")->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_OccludedFactorAtPoint(benchmark::State& state) {
  const Room& room = roomOf(static_cast<int>(state.range(0)));
  Random random(8);
  const int excluded[] = {kFloorId};
  for (auto _ : state) {
    const Vec3d p{random.uniform(0, kRoom), random.uniform(0, kRoom), 0};
    const PolygonEmitter& e = room.emitters[0];
    const std::vector<int> c = room.occluders.candidates(Shaft({&p, 1}, e.vertices), excluded);
    benchmark::DoNotOptimize(occludedFactor(e, p, {0, 0, 1}, room.occluders, c).factor);
  }
}
BENCHMARK(BM_OccludedFactorAtPoint)
    ->ArgName("boxes")
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace isolux

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--table") == 0) {
    const std::string out = argc >= 3 ? argv[2] : "docs/figures/meshing_scale.csv";
    const int maxBoxes = argc >= 4 ? std::atoi(argv[3]) : 1000;
    return isolux::table(out, maxBoxes);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
