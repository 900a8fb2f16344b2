// The files of a scene solve (docs/outputs.md), written the same way by
// `isolux solve` and the library's Field::write (api/): DIR/field.vtu,
// DIR/discontinuities.vtp where shadows have events, the calculation
// surfaces' DIR/calculation.json, .csv and plans, and DIR/report.json last.
// Each is written atomically; a file an earlier solve left in DIR that
// this one does not write (events, calculation files, plans) is removed,
// as it would not belong to this field.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/field_vtk.h"
#include "io/receivers.h"
#include "io/scene.h"
#include "pipeline/scene_solve.h"
#include "solver/calculation_grid.h"

namespace isolux {

// What a scene solve receives light on: the scene's own receivers
// (receiversOf), then its calculation surfaces (calculationReceivers),
// which block nothing and are reported in calculation.json only.
struct SolveReceivers {
  std::vector<Receiver> receivers;
  std::size_t own = 0;                 // receivers[0, own) are the scene's
  std::vector<CalculationGrid> grids;  // per calculation surface
};
// Throws InputError for a bad receiver or calculation surface, before any
// work.
SolveReceivers solveReceivers(const Scene& scene);

// The field file's surfaces: solution's first `own` receivers (the scene's
// own), pointing into `solution`, which must outlive them.
std::vector<FieldSurface> fieldSurfaces(const SceneSolution& solution, std::size_t own);
// The same of receivers begin to end - 1 (a calculation surface's plan).
std::vector<FieldSurface> fieldSurfaces(const SceneSolution& solution, std::size_t begin,
                                        std::size_t end);

struct SolvePaths {
  explicit SolvePaths(const std::string& dir);
  std::string dir, field, report, discontinuities, isolux, calculationJson, calculationCsv;
};

class SolveFiles {
 public:
  // Creates DIR and the report's temporary (and the calculation files'
  // when `calculation`), so that an unwritable directory fails before any
  // computation.
  SolveFiles(const std::string& dir, bool calculation);

  const SolvePaths& paths() const { return paths_; }

  // field.vtu (from `grid`, else built from the solution), the isolux lines
  // (`isoluxLevels`, else round levels), the events, the calculation
  // surfaces' files and plans. `certify`: the cells carry error bounds (the
  // structured method), so the calculation surfaces get a certified minimum.
  void writeFields(const Scene& scene, const SceneSolution& solution,
                   const SolveReceivers& receivers, bool certify, const FieldGrid* grid = nullptr,
                   std::span<const double> isoluxLevels = {});
  // The time writeFields spent tracing the isolux lines, s.
  double isoluxSeconds() const { return isoluxSeconds_; }
  // report.json, then the calculation files, into place.
  void commit(const std::string& report);

 private:
  SolvePaths paths_;
  AtomicFile report_;
  std::optional<AtomicFile> calculationJson_, calculationCsv_;
  double isoluxSeconds_ = 0;
};

// DIR/isolux.vtp (io/isolux_vtp.h): the lines of `levels` (empty: round
// levels from the field's range) on `field`, what `path`'s field.vtu holds;
// a file an earlier solve left there is removed when there is no line (a
// constant or dark field). Returns the seconds spent tracing.
double writeIsoluxLines(const std::string& path, const FieldFile& field,
                        std::span<const double> levels);

}  // namespace isolux
