// Run time against error on the seed's five suites (data/reproduce/): for
// each suite and tolerance from 20% down to 0.1%, the structured method and
// its equal-cost baselines on every configuration; mean reconstruction time,
// mean evaluations, mean maximum and RMS relative error per method. Writes a
// CSV (docs/figures/error_vs_time.csv); scripts/plot_error_vs_time.sh turns
// it into docs/figures/error_vs_time.png.
//
//   build/release/bench/isolux_bench_error_vs_time [DATA_DIR] [OUT.csv]
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "io/scene.h"
#include "sampling/face_comparison.h"

namespace isolux {
namespace {

struct Mean {
  double seconds = 0, evaluations = 0, maxRelative = 0, rmsRelative = 0;
  void add(const MethodResult& r, double weight) {
    seconds += weight * r.seconds;
    evaluations += weight * static_cast<double>(r.evaluations);
    maxRelative += weight * r.error.maxRelative;
    rmsRelative += weight * r.error.rmsRelative;
  }
};

int run(const std::string& dir, const std::string& out) {
  std::FILE* csv = std::fopen(out.c_str(), "w");
  if (!csv) {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 2;
  }
  std::fprintf(csv, "suite,tolerance,method,seconds,evaluations,max_relative,rms_relative\n");
  const double tolerances[] = {0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001};
  const char* names[] = {"structured", "uniform_bilinear", "uniform_biquadratic", "gradient"};
  for (int suite = 1; suite <= 5; ++suite) {
    std::vector<Scene> scenes;
    for (int k = 1; k <= 15; ++k) {
      char path[512];
      std::snprintf(path, sizeof path, "%s/suite%d/config%02d.json", dir.c_str(), suite, k);
      scenes.push_back(readScene(path));
    }
    for (double tol : tolerances) {
      LineOptions options;
      options.tolerance = tol;
      Mean means[4];
      for (const Scene& scene : scenes) {
        const std::vector<Emitter> emitters = scene.emitters();
        const Surface* receiver = nullptr;
        for (const Surface& s : scene.surfaces)
          if (!s.isEmitter()) receiver = &s;
        // Times of microseconds are noisy: the fastest of three runs.
        FaceComparison c = compareOnFace(emitters, receiver->vertices, options, 256);
        for (int repeat = 0; repeat < 2; ++repeat) {
          const FaceComparison again = compareOnFace(emitters, receiver->vertices, options, 256);
          c.structured.seconds = std::min(c.structured.seconds, again.structured.seconds);
          c.uniformLinear.seconds = std::min(c.uniformLinear.seconds, again.uniformLinear.seconds);
          c.uniformQuadratic.seconds =
              std::min(c.uniformQuadratic.seconds, again.uniformQuadratic.seconds);
          c.gradient.seconds = std::min(c.gradient.seconds, again.gradient.seconds);
        }
        const MethodResult* results[] = {&c.structured, &c.uniformLinear, &c.uniformQuadratic,
                                         &c.gradient};
        for (int m = 0; m < 4; ++m)
          means[m].add(*results[m], 1.0 / static_cast<double>(scenes.size()));
      }
      for (int m = 0; m < 4; ++m)
        std::fprintf(csv, "%d,%g,%s,%.6g,%.6g,%.6g,%.6g\n", suite, tol, names[m], means[m].seconds,
                     means[m].evaluations, means[m].maxRelative, means[m].rmsRelative);
      std::fflush(csv);
      std::printf("suite %d tolerance %g: structured %.3g s max %.3g | bilinear %.3g s max %.3g\n",
                  suite, tol, means[0].seconds, means[0].maxRelative, means[1].seconds,
                  means[1].maxRelative);
    }
  }
  std::fclose(csv);
  return 0;
}

}  // namespace
}  // namespace isolux

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "data/reproduce";
  const std::string out = argc > 2 ? argv[2] : "docs/figures/error_vs_time.csv";
  return isolux::run(dir, out);
}
