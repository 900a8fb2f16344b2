// The seed's Table 1 on our suites (data/reproduce/, written by
// scripts/make_reproduce_scenes.py): per configuration the percentage of
// pixels off by more than 10% for uniform bilinear and structured at equal
// cost, then per suite the average, standard deviation and Lin/Struct
// ratio, plus max and RMS relative errors and the other baselines.
//
//   build/release/bench/isolux_bench_table1 [DATA_DIR] [--tolerance 0.05]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/scene.h"
#include "sampling/face_comparison.h"

namespace isolux {
namespace {

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v)
    s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v)
    s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

int run(const std::string& dir, double tolerance) {
  LineOptions options;
  options.tolerance = tolerance;
  std::printf("tolerance %g, raster 512 x 512\n\n", tolerance);
  std::printf(
      "| suite | config | evals | Linear >10%% | Struct >10%% | Lin max | Struct max | "
      "Lin RMS | Struct RMS | Quad max | Gradient max "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int suite = 1; suite <= 5; ++suite) {
    std::vector<double> lin, str, linMax, strMax, linRms, strRms;
    for (int k = 1; k <= 15; ++k) {
      char path[512];
      std::snprintf(path, sizeof path, "%s/suite%d/config%02d.json", dir.c_str(), suite, k);
      const Scene scene = readScene(path);
      const std::vector<Emitter> emitters = scene.emitters();
      const Surface* receiver = nullptr;
      for (const Surface& s : scene.surfaces)
        if (!s.isEmitter()) receiver = &s;
      const FaceComparison c = compareOnFace(emitters, receiver->vertices, options, 512);
      lin.push_back(c.uniformLinear.error.percentOver10);
      str.push_back(c.structured.error.percentOver10);
      linMax.push_back(c.uniformLinear.error.maxRelative);
      strMax.push_back(c.structured.error.maxRelative);
      linRms.push_back(c.uniformLinear.error.rmsRelative);
      strRms.push_back(c.structured.error.rmsRelative);
      std::printf("| %d | %d | %llu | %.2f | %.2f | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g |\n",
                  suite, k, static_cast<unsigned long long>(c.structured.evaluations),
                  c.uniformLinear.error.percentOver10, c.structured.error.percentOver10,
                  c.uniformLinear.error.maxRelative, c.structured.error.maxRelative,
                  c.uniformLinear.error.rmsRelative, c.structured.error.rmsRelative,
                  c.uniformQuadratic.error.maxRelative, c.gradient.error.maxRelative);
    }
    const Stats l = stats(lin), s = stats(str), lm = stats(linMax), sm = stats(strMax),
                lr = stats(linRms), sr = stats(strRms);
    std::printf(
        "| %d | avg | | %.2f (sd %.2f) | %.2f (sd %.2f) | %.3g | %.3g | %.3g | %.3g | | |\n", suite,
        l.mean, l.sd, s.mean, s.sd, lm.mean, sm.mean, lr.mean, sr.mean);
    std::printf("| %d | Lin/Struct | | %.2f | | %.2f | | %.2f | | | |\n", suite,
                s.mean > 0 ? l.mean / s.mean : INFINITY, lm.mean / sm.mean, lr.mean / sr.mean);
  }
  return 0;
}

}  // namespace
}  // namespace isolux

int main(int argc, char** argv) {
  std::string dir = "data/reproduce";
  double tolerance = 0.05;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--tolerance" && i + 1 < argc) {
      tolerance = std::atof(argv[++i]);
    } else {
      dir = a;
    }
  }
  return isolux::run(dir, tolerance);
}
