// Many emitters: the same scene's direct light (no shadows: the structured
// reconstruction of solver/direct.h) with every emitter separate, with all
// emitters merged into one reconstruction, and with dominant-plus-merged
// (solver/emitter_split.h, the default), compared on time, evaluations and
// error against the exact kernel on a raster of every receiver (issue #7,
// "Show the gain").
//
//   isolux_bench_emitter_split SCENE.json|--grid N [--tolerance T] [--raster N]
//       [--repeat R] [--max-dominant K] [--merged-share S]   (EmitterSplitOptions)
//       [--detail 1]   (each receiver's error too)
//       [--verify R]   (DirectOptions::verifyRounds; 0: the seed's tensor product alone)
//
// --grid N: a 12 m x 12 m room, 3 m high, with N x N downlights (0.3 m
// squares, 1000 W/(m^2 sr)) evenly over its ceiling; receivers the floor,
// the four walls and a 1 m table top at 0.75 m in a corner.
//
// One line per grouping: median wall time of R solves (2 threads unless
// limited), kernel evaluations, cells, and over every raster pixel of every
// receiver the maximum and RMS relative error (floor 1e-3 of each face's
// largest exact value) and the share of pixels beyond the tolerance; then
// the receivers' dominant/merged/skipped counts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/receivers.h"
#include "io/scene.h"
#include "sampling/face_error.h"
#include "solver/direct.h"

using namespace isolux;

namespace {

struct Totals {
  double seconds = 0;
  unsigned long long evaluations = 0, cells = 0;
  double maxRelative = 0, sumSquares = 0, over = 0, pixels = 0;
  std::size_t dominant = 0, merged = 0, skipped = 0;
  std::size_t worst = 0;  // the receiver with the largest relative error
};

// The --grid room (see the header).
void gridRoom(int n, std::vector<Emitter>& emitters, std::vector<SurfaceInput>& receivers) {
  const double w = 12, h = 3, half = 0.15;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = w * (i + 0.5) / n, y = w * (j + 0.5) / n;
      PolygonEmitter e;
      // Facing down: clockwise seen from above.
      e.vertices = {{x - half, y - half, h},
                    {x - half, y + half, h},
                    {x + half, y + half, h},
                    {x + half, y - half, h}};
      e.normal = {0, 0, -1};
      e.radiance = 1000;
      emitters.push_back(e);
    }
  receivers.push_back({"floor", {{0, 0, 0}, {w, 0, 0}, {w, w, 0}, {0, w, 0}}, 0});
  receivers.push_back({"south", {{0, 0, 0}, {0, 0, h}, {w, 0, h}, {w, 0, 0}}, 0});
  receivers.push_back({"east", {{w, 0, 0}, {w, 0, h}, {w, w, h}, {w, w, 0}}, 0});
  receivers.push_back({"north", {{w, w, 0}, {w, w, h}, {0, w, h}, {0, w, 0}}, 0});
  receivers.push_back({"west", {{0, w, 0}, {0, w, h}, {0, 0, h}, {0, 0, 0}}, 0});
  receivers.push_back(
      {"table", {{0.5, 0.5, 0.75}, {1.5, 0.5, 0.75}, {1.5, 1.5, 0.75}, {0.5, 1.5, 0.75}}, 0});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.json [--tolerance T] [--raster N] [--repeat R]\n",
                 argv[0]);
    return 2;
  }
  double tolerance = 0.05;
  int raster = 48, repeat = 3;
  EmitterSplitOptions split;
  bool detail = false;
  int verifyRounds = DirectOptions{}.verifyRounds;
  for (int i = std::string(argv[1]) == "--grid" ? 3 : 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--tolerance") tolerance = std::stod(value);
    if (flag == "--raster") raster = std::stoi(value);
    if (flag == "--repeat") repeat = std::stoi(value);
    if (flag == "--detail") detail = value == "1";
    if (flag == "--verify") verifyRounds = std::stoi(value);
    if (flag == "--max-dominant") split.maxDominant = std::stoi(value);
    if (flag == "--merged-share") split.mergedShare = std::stod(value);
  }
  std::vector<Emitter> emitters;
  std::vector<Rgb> radiances;
  std::vector<SurfaceInput> inputs;
  if (std::string(argv[1]) == "--grid") {
    gridRoom(std::stoi(argv[2]), emitters, inputs);
    radiances.assign(emitters.size(), grey(1000));
  } else {
    const Scene scene = readScene(argv[1]);
    emitters = scene.emitters();
    radiances = scene.emitterRadiances();
    for (const Receiver& r : receiversOf(scene))
      inputs.push_back({r.name, r.outer, 0});
  }

  // The exact rasters, once: each receiver's lighting emitters.
  std::vector<FaceRaster> rasters;
  for (const SurfaceInput& r : inputs) {
    std::vector<Emitter> lighting;
    for (const Emitter& e : emitters)
      if (canLight(e, r.vertices)) lighting.push_back(e);
    rasters.push_back(exactRaster(lighting, r.vertices, raster));
  }

  std::printf("%s%s: %zu emitters, %zu receivers, tolerance %g, raster %d x %d\n", argv[1],
              argc > 2 && std::string(argv[1]) == "--grid" ? argv[2] : "", emitters.size(),
              inputs.size(), tolerance, raster, raster);
  std::printf("%-22s %9s %12s %9s %9s %9s %9s %6s %6s %6s\n", "grouping", "median_s", "evaluations",
              "cells", "max_rel", "rms_rel", "over_tol", "dom", "merged", "skip");
  const struct {
    const char* name;
    EmitterSplitOptions::Grouping grouping;
  } groupings[] = {{"separate", EmitterSplitOptions::kSeparate},
                   {"merged", EmitterSplitOptions::kMerged},
                   {"dominant+merged", EmitterSplitOptions::kDominantPlusMerged}};
  for (const auto& g : groupings) {
    DirectOptions options;
    options.tolerance = tolerance;
    options.split = split;
    options.verifyRounds = verifyRounds;
    options.split.grouping = g.grouping;
    std::vector<double> times;
    std::vector<SurfaceSolution> solved;
    for (int k = 0; k < repeat; ++k) {
      const auto start = std::chrono::steady_clock::now();
      solved = solveDirect(emitters, radiances, inputs, options);
      times.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    Totals t;
    t.seconds = times[times.size() / 2];
    for (std::size_t i = 0; i < solved.size(); ++i) {
      const SurfaceSolution& s = solved[i];
      t.evaluations += s.field.evaluations().total() + s.split.evaluations.total();
      t.cells += s.field.cells().size();
      t.dominant += s.split.dominant.size();
      t.merged += s.split.merged.size();
      t.skipped += s.split.skipped.size();
      const FaceRaster& r = rasters[i];
      if (r.exact.empty()) continue;
      const double peak = *std::max_element(r.exact.begin(), r.exact.end());
      if (peak <= 0) continue;
      if (detail) {
        const FaceError e = measureFaceError(s.field, r);
        std::printf("  %-20s max %7.3f%% rms %7.3f%%\n", inputs[i].name.c_str(),
                    100 * e.maxRelative, 100 * e.rmsRelative);
      }
      for (std::size_t p = 0; p < r.exact.size(); ++p) {
        const double rel = std::abs(s.field.at(r.frame.point(r.s[p], r.t[p])) - r.exact[p]) /
                           std::max(r.exact[p], 1e-3 * peak);
        if (rel > t.maxRelative) t.worst = i;
        t.maxRelative = std::max(t.maxRelative, rel);
        t.sumSquares += rel * rel;
        t.over += rel > tolerance ? 1 : 0;
        t.pixels += 1;
      }
    }
    std::printf("%-22s %9.4f %12llu %9llu %8.3f%% %8.3f%% %8.3f%% %6zu %6zu %6zu\n", g.name,
                t.seconds, t.evaluations, t.cells, 100 * t.maxRelative,
                100 * std::sqrt(t.sumSquares / std::max(1.0, t.pixels)),
                100 * t.over / std::max(1.0, t.pixels), t.dominant, t.merged, t.skipped);
    const SurfaceSolution& w = solved[t.worst];
    std::printf("  largest error on '%s' (%zu dominant, %zu merged, %zu skipped)\n",
                inputs[t.worst].name.c_str(), w.split.dominant.size(), w.split.merged.size(),
                w.split.skipped.size());
  }
  return 0;
}
