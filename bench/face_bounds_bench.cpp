// Do the face reconstructions' cell bounds hold, and does the face honour
// its tolerance? On the seed's Table 1 suites (data/reproduce/, 75
// configurations) at tolerances 20% to 1%: per cell, the true error at
// 7 x 7 points against the cell's reported bound (violations, worst ratio);
// per face, the share of a 512 x 512 raster whose relative error
// |P - E| / max(E, 1e-3 E_max) exceeds the tolerance, and the largest.
// Uses only sampling/ (and reads the scenes' JSON itself), so that it also
// builds against an older sampling library for before/after figures.
//
//   build/release/bench/isolux_bench_face_bounds [DATA_DIR]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sampling/face_error.h"
#include "sampling/face_reconstruction.h"
#include "sampling/irradiance.h"

namespace isolux {
namespace {

struct Config {
  std::vector<Emitter> emitters;
  std::vector<Vec3d> receiver;
};

Config readConfig(const std::string& path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  Config c;
  for (const auto& s : j.at("surfaces")) {
    std::vector<Vec3d> v;
    for (const auto& p : s.at("vertices"))
      v.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
    if (s.contains("emission")) {
      c.emitters.push_back(PolygonEmitter::fromVertices(v, s.at("emission").get<double>()));
    } else {
      c.receiver = v;
    }
  }
  return c;
}

struct Totals {
  long cells = 0, violated = 0, pixels = 0, beyond = 0;
  double worstRatio = 0, maxRelative = 0, seconds = 0;
  unsigned long long values = 0, derivatives = 0;
};

void measure(const Config& c, const FaceRaster& raster, double tolerance, Totals& t) {
  LineOptions options;
  options.tolerance = tolerance;
  const auto start = std::chrono::steady_clock::now();
  const FaceReconstruction r = reconstructFace(c.emitters, c.receiver, options);
  t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.values += r.evaluations().values;
  t.derivatives += r.evaluations().derivatives;
  for (const FaceCell& cell : r.cells()) {
    double err = 0;
    for (int b = 0; b <= 6; ++b)
      for (int a = 0; a <= 6; ++a) {
        const double s = r.knotsU()[cell.i] + (r.knotsU()[cell.i + 1] - r.knotsU()[cell.i]) * a / 6;
        const double u = r.knotsV()[cell.j] + (r.knotsV()[cell.j + 1] - r.knotsV()[cell.j]) * b / 6;
        err = std::max(err, std::abs(r(s, u) - irradiance(c.emitters, r.frame().point(s, u),
                                                          r.frame().normal)));
      }
    ++t.cells;
    if (err > cell.bound * (1 + 1e-9) + 1e-12) {
      ++t.violated;
      t.worstRatio = std::max(t.worstRatio, cell.bound > 0 ? err / cell.bound : INFINITY);
    }
  }
  double exactMax = 0;
  for (double e : raster.exact)
    exactMax = std::max(exactMax, e);
  for (std::size_t k = 0; k < raster.exact.size(); ++k) {
    const double p = r.at(raster.frame.point(raster.s[k], raster.t[k]));
    const double rel =
        std::abs(p - raster.exact[k]) / std::max({raster.exact[k], 1e-3 * exactMax, 1e-300});
    ++t.pixels;
    t.beyond += rel > tolerance;
    t.maxRelative = std::max(t.maxRelative, rel);
  }
}

int run(const std::string& dir) {
  std::vector<Config> configs;
  std::vector<FaceRaster> rasters;
  for (int suite = 1; suite <= 5; ++suite)
    for (int k = 1; k <= 15; ++k) {
      char path[512];
      std::snprintf(path, sizeof path, "%s/suite%d/config%02d.json", dir.c_str(), suite, k);
      configs.push_back(readConfig(path));
      rasters.push_back(exactRaster(configs.back().emitters, configs.back().receiver, 512));
    }
  std::printf(
      "| tolerance | faces | cells | cells over their bound | worst error / bound | pixels beyond "
      "tolerance | max relative error | values | derivatives | seconds |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  for (const double tolerance : {0.2, 0.1, 0.05, 0.02, 0.01}) {
    Totals t;
    for (std::size_t k = 0; k < configs.size(); ++k)
      measure(configs[k], rasters[k], tolerance, t);
    std::printf(
        "| %g%% | %zu | %ld | %ld (%.2f%%) | %.3g | %.4f%% | %.3g%% | %llu | %llu | %.3f |\n",
        100 * tolerance, configs.size(), t.cells, t.violated,
        100.0 * static_cast<double>(t.violated) / static_cast<double>(t.cells), t.worstRatio,
        100.0 * static_cast<double>(t.beyond) / static_cast<double>(t.pixels), 100 * t.maxRelative,
        t.values, t.derivatives, t.seconds);
  }
  return 0;
}

}  // namespace
}  // namespace isolux

int main(int argc, char** argv) {
  return isolux::run(argc > 1 ? argv[1] : "data/reproduce");
}
