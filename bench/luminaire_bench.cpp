// The cost of a luminaire's bounded near field (sampling/luminaire.h) and
// the error of the far-field point model, against the distance from the
// opening and the tolerance: cells, time, the bound, and the point model's
// difference from the bounded value. A program, not a test; its table is in
// BENCHMARKS.md ("Luminaires: the near field and the point model").
//
//   build/release/bench/isolux_bench_luminaire
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "sampling/luminaire.h"
#include "tests/support/photometry_tables.h"

namespace {

using namespace isolux;
// The tests' tables (tests/support/photometry_tables.h).
using testing::asymmetricTable;
using testing::downlightTable;

}  // namespace

int main() {
  const LuminousOpening opening{LuminousOpening::Shape::kRectangle, 0.6, 0.3};
  std::printf(
      "| table | distance / size | tolerance | cells | ms | bound / E | point model / E - 1 |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const char* name : {"asymmetric", "downlight"}) {
    const CandelaTable table = name[0] == 'a' ? asymmetricTable() : downlightTable();
    const LuminaireEmitter l{std::make_shared<const PhotometricDistribution>(table),
                             luminaireFrame({0, 0, 0}, {0, 0, -1}, 0), opening, 1};
    for (double ratio : {0.1, 0.3, 1.0, 3.0, 10.0}) {
      // Below the opening, 20 degrees off its axis, facing it.
      const Vec3d direction = photometricDirection(PhotometricType::kC, 30, 20);
      const Vec3d x = ratio * opening.length * direction;
      const Vec3d n = -1.0 * direction;
      for (double tolerance : {0.05, 0.01, 0.003}) {
        LuminaireSettings settings;
        settings.tolerance = tolerance;
        settings.maxCells = 2000000;
        settings.allowPointModel = false;
        const auto start = std::chrono::steady_clock::now();
        const LuminaireIrradiance e = luminaireIrradiance(l, x, n, settings);
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        const double point = pointModelIrradiance(l, x, n);
        std::printf("| %s | %g | %g | %zu%s | %.3g | %.2g | %+.2g |\n", name, ratio, tolerance,
                    e.cells, e.converged ? "" : " (not converged)", ms,
                    (e.upper - e.lower) / e.value, point / e.value - 1);
      }
    }
  }
  return 0;
}
