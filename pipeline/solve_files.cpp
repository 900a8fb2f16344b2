// The files of a scene solve (pipeline/solve_files.h).
#include "pipeline/solve_files.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <system_error>

#include "core/error.h"
#include "io/discontinuities_vtp.h"
#include "io/isolux_vtp.h"
#include "pipeline/calculation.h"
#include "pipeline/calculation_output.h"
#include "pipeline/calculation_plan.h"

namespace isolux {

namespace {

std::string inDirectory(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

void removeIfPresent(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace

SolveReceivers solveReceivers(const Scene& scene) {
  SolveReceivers out;
  out.receivers = receiversOf(scene);
  out.own = out.receivers.size();
  out.grids = calculationGrids(scene);
  for (Receiver& r : calculationReceivers(scene))
    out.receivers.push_back(std::move(r));
  return out;
}

std::vector<FieldSurface> fieldSurfaces(const SceneSolution& solution, std::size_t own) {
  return fieldSurfaces(solution, 0, own);
}

std::vector<FieldSurface> fieldSurfaces(const SceneSolution& solution, std::size_t begin,
                                        std::size_t end) {
  const std::vector<SurfaceSolution>& solved = solution.direct;
  const std::optional<SolveShadows>& shadows = solution.shadows;
  std::vector<FieldSurface> surfaces;
  surfaces.reserve(end - begin);
  for (std::size_t k = begin; k < end; ++k) {
    const Receiver& r = solution.receivers[k];
    const TriangleMesh* triangles = shadows && shadows->meshes[k] ? &*shadows->meshes[k] : nullptr;
    std::function<Rgb(const Vec3d&)> reflected;
    if (const IndirectField* field = solution.reflected[k])
      reflected = [field](const Vec3d& p) { return field->channelsAt(p); };
    surfaces.push_back({r.id, r.name, luminance(r.reflectance), r.outer, solved[k].field,
                        &solved[k].channels, r.reflectance, r.holes, triangles, reflected});
  }
  return surfaces;
}

SolvePaths::SolvePaths(const std::string& directory)
    : dir(directory),
      field(inDirectory(directory, "field.vtu")),
      report(inDirectory(directory, "report.json")),
      discontinuities(inDirectory(directory, "discontinuities.vtp")),
      isolux(inDirectory(directory, "isolux.vtp")),
      calculationJson(inDirectory(directory, "calculation.json")),
      calculationCsv(inDirectory(directory, "calculation.csv")) {}

namespace {

// calculation-K.svg beside calculation-K.png.
std::string svgOf(const std::string& png) {
  return png.substr(0, png.size() - 4) + ".svg";
}

// The report's temporary in DIR, created first.
const std::string& madeDirectory(const std::string& dir) {
  makeOutputDirectory(dir);
  return dir;
}

}  // namespace

double writeIsoluxLines(const std::string& path, const FieldFile& field,
                        std::span<const double> levels) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> chosen = levels.empty()
                                         ? defaultIsoluxLevels(field)
                                         : std::vector<double>(levels.begin(), levels.end());
  const std::vector<Isoline> lines = fieldIsolines(field, chosen);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!lines.empty())
    writeIsoluxVtp(path, lines, field.irradianceUnit);
  else
    removeIfPresent(path);
  return seconds;
}

SolveFiles::SolveFiles(const std::string& dir, bool calculation)
    : paths_(madeDirectory(dir)), report_(paths_.report) {
  if (calculation) {
    calculationJson_.emplace(paths_.calculationJson);
    calculationCsv_.emplace(paths_.calculationCsv);
  }
}

void SolveFiles::writeFields(const Scene& scene, const SceneSolution& solution,
                             const SolveReceivers& receivers, bool certify, const FieldGrid* grid,
                             std::span<const double> isoluxLevels) {
  // The grid once, for the file and for the isolux lines on its cells.
  std::optional<FieldGrid> built;
  if (!grid)
    grid = &built.emplace(fieldSurfaces(solution, receivers.own), irradianceUnit(scene.units));
  grid->write(paths_.field);
  isoluxSeconds_ = writeIsoluxLines(paths_.isolux, grid->contents(), isoluxLevels);
  // The events of the scene's own surfaces (the calculation surfaces are
  // not in the field).
  std::vector<DiscontinuityLine> lines;
  if (solution.shadows)
    for (const DiscontinuityLine& line : solution.shadows->lines)
      if (line.surface < static_cast<int>(scene.surfaces.size())) lines.push_back(line);
  if (!lines.empty())
    writeDiscontinuitiesVtp(paths_.discontinuities, lines);
  else
    removeIfPresent(paths_.discontinuities);

  std::vector<std::string> plans;
  if (!receivers.grids.empty()) {
    ISOLUX_CHECK(calculationJson_ && calculationCsv_);
    const std::vector<CalculationResult> calculation =
        calculationResults(scene, solution, receivers.own, receivers.grids, certify);
    for (std::size_t c = 0; c < calculation.size(); ++c) {
      plans.push_back("calculation-" + std::to_string(c) + ".png");
      const PlanSize size = planSize(calculation[c].grid);
      const std::vector<double> raster =
          receiverRaster(solution, receivers.own + c, calculation[c].grid.frame,
                         scene.calculationSurfaces[c].polygon, size.width, size.height);
      const std::vector<Isoline> isolines =
          planIsolines(solution, receivers.own + c, calculation[c], irradianceUnit(scene.units));
      writeCalculationPlan((std::filesystem::path(paths_.dir) / plans.back()).string(),
                           calculation[c], scene.calculationSurfaces[c].polygon, raster,
                           irradianceUnit(scene.units), isolines);
      writeFileAtomically((std::filesystem::path(paths_.dir) / svgOf(plans.back())).string(),
                          calculationPlanSvg(calculation[c], scene.calculationSurfaces[c].polygon,
                                             raster, irradianceUnit(scene.units), isolines));
    }
    calculationJson_->write(
        calculationJson(calculation, irradianceUnit(scene.units), plans).dump(2) + "\n");
    calculationCsv_->write(calculationCsv(calculation));
  } else {
    removeIfPresent(paths_.calculationJson);
    removeIfPresent(paths_.calculationCsv);
  }
  // Plans of an earlier solve that this one did not write (it may have
  // fewer calculation surfaces, or none).
  std::error_code ignored;
  std::vector<std::filesystem::path> stale;
  for (const auto& entry : std::filesystem::directory_iterator(paths_.dir, ignored)) {
    const std::string name = entry.path().filename().string();
    const bool png = name.size() > 16 && name.compare(name.size() - 4, 4, ".png") == 0;
    const bool svg = name.size() > 16 && name.compare(name.size() - 4, 4, ".svg") == 0;
    if (name.rfind("calculation-", 0) != 0 || !(png || svg)) continue;
    const std::string asPng = name.substr(0, name.size() - 4) + ".png";
    if (std::find(plans.begin(), plans.end(), asPng) == plans.end()) stale.push_back(entry.path());
  }
  for (const std::filesystem::path& path : stale)
    std::filesystem::remove(path, ignored);
}

void SolveFiles::commit(const std::string& report) {
  report_.write(report);
  report_.commit();
  if (calculationJson_) {
    calculationJson_->commit();
    calculationCsv_->commit();
  }
}

}  // namespace isolux
