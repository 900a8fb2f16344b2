// The cost of a luminaire's shadow (solver/luminaire_light.h): a plate
// hiding half of the opening, the bounded light of the visible half against
// the whole opening's, cells and time, at distances and tolerances. A
// program, not a test; its table is in BENCHMARKS.md ("Luminaires").
//
//   build/release/bench/isolux_bench_luminaire_shadow
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sampling/luminaire.h"
#include "solver/luminaire_light.h"
#include "tests/support/photometry_tables.h"

namespace {

using namespace isolux;
// The tests' tables (tests/support/photometry_tables.h).
using testing::asymmetricTable;
using testing::downlightTable;

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

int main() {
  const LuminousOpening opening{LuminousOpening::Shape::kRectangle, 0.6, 0.3};
  std::printf(
      "| table | distance / size | tolerance | open: cells | ms | half hidden: cells | ms | "
      "E hidden / E open |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"asymmetric", "downlight"}) {
    const CandelaTable table = name[0] == 'a' ? asymmetricTable() : downlightTable();
    const LuminaireEmitter l{std::make_shared<const PhotometricDistribution>(table),
                             luminaireFrame({0, 0, 0}, {0, 0, -1}, 0), opening, 1};
    for (double ratio : {0.3, 1.0, 3.0}) {
      // Below the opening, on its axis, facing it; a plate 0.01 m below the
      // opening hides its half x < 0 (from x, a little less than half).
      const Vec3d x{0, 0, -ratio * opening.length};
      const Vec3d n{0, 0, 1};
      const OccluderSet plate(
          {Occluder{{{-2, -2, -0.01}, {0, -2, -0.01}, {0, 2, -0.01}, {-2, 2, -0.01}}, 0}});
      for (double tolerance : {0.05, 0.01}) {
        LuminaireSettings settings;
        settings.tolerance = tolerance;
        settings.maxCells = 2000000;
        settings.allowPointModel = false;
        auto start = std::chrono::steady_clock::now();
        const LuminaireIrradiance open = luminaireIrradiance(l, x, n, settings);
        const double openMs = millisecondsSince(start);
        start = std::chrono::steady_clock::now();
        const OccludedLuminaireIrradiance hidden =
            occludedLuminaireIrradiance(l, x, n, plate, settings);
        const double hiddenMs = millisecondsSince(start);
        std::printf("| %s | %g | %g | %zu | %.3g | %zu%s | %.3g | %.4f |\n", name, ratio, tolerance,
                    open.cells, openMs, hidden.light.cells,
                    hidden.light.converged ? "" : " (not converged)", hiddenMs,
                    hidden.light.value / open.value);
      }
    }
  }
  return 0;
}
