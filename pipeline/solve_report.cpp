#include "pipeline/solve_report.h"

#include <sys/resource.h>

#include <algorithm>

#include "io/solve_options.h"

namespace isolux {

// The largest resident set size of this process so far, in bytes (Linux
// reports ru_maxrss in KiB).
long long peakMemoryBytes() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<long long>(usage.ru_maxrss) * 1024;
}

namespace {

Json evaluationsJson(const EvaluationCounts& e) {
  return {{"value", e.values}, {"derivative", e.derivatives}};
}

Json rgbJson(const Rgb& c) {
  return Json::array({c.r, c.g, c.b});
}

// The figures of an interreflection pass that ran (docs/outputs.md).
Json interreflectionFigures(const IndirectSolution& s, double elementSize) {
  return {{"ran", true},
          {"reason", "some reflectance is above zero"},
          {"element_size", elementSize},
          {"elements", s.mesh.elements.size()},
          {"shots", s.shots},
          {"converged", s.converged},
          {"unshot_ratio", s.unshotRatio},
          {"visibility", s.visibility},
          {"seconds", s.seconds},
          {"final_gather", s.gather.points == 0 ? Json(nullptr)
                                                : Json{{"points", s.gather.points},
                                                       {"triangles", s.gather.triangles},
                                                       {"rounds", s.gather.rounds},
                                                       {"near_points", s.gather.nearPoints},
                                                       {"near_rounds", s.gather.nearRounds},
                                                       {"converged", s.gather.converged},
                                                       {"factors", s.gather.factors},
                                                       {"clusters", s.gather.clusters},
                                                       {"seconds", s.gather.seconds}}},
          {"balance",
           {{"injected", rgbJson(s.balance.injected)},
            {"absorbed", rgbJson(s.balance.absorbed)},
            {"escaped", rgbJson(s.balance.escaped)},
            {"unshot", rgbJson(s.balance.unshot)},
            {"relative_residual", s.balance.relativeResidual()}}}};
}

}  // namespace

// The interreflection pass's figures (docs/outputs.md); null `s`: turned
// off.
Json interreflectionJson(const IndirectSolution* s, double elementSize) {
  if (!s) return {{"ran", false}, {"reason", "--no-interreflection"}};
  if (s->skipped) return {{"ran", false}, {"reason", "every reflectance is zero"}};
  return interreflectionFigures(*s, elementSize);
}

Json interreflectionJson(const SceneSolution& solution, bool enabled) {
  if (!enabled) return interreflectionJson(nullptr, 0);
  const IndirectSolution* first = nullptr;
  std::size_t ran = 0, elements = 0;
  for (const SolvedZone& z : solution.solved)
    if (z.indirect && !z.indirect->skipped) {
      if (!first) first = &*z.indirect;
      ++ran;
      elements += z.indirect->mesh.elements.size();
    }
  if (!first) return {{"ran", false}, {"reason", "every reflectance is zero"}};
  double elementSize = 0;
  for (const SolvedZone& z : solution.solved)
    if (z.indirect && !z.indirect->skipped) elementSize = std::max(elementSize, z.elementSize);
  Json out = interreflectionFigures(*first, elementSize);
  if (ran == 1) return out;
  // Several zones: their sums.
  IndirectSolution::Gather gather;
  gather.converged = true;
  EnergyBalance balance;
  long long shots = 0;
  bool converged = true;
  double unshot = 0, seconds = 0;
  for (const SolvedZone& z : solution.solved) {
    if (!z.indirect || z.indirect->skipped) continue;
    const IndirectSolution& s = *z.indirect;
    shots += s.shots;
    converged = converged && s.converged;
    unshot = std::max(unshot, s.unshotRatio);
    seconds += s.seconds;
    balance.injected = balance.injected + s.balance.injected;
    balance.absorbed = balance.absorbed + s.balance.absorbed;
    balance.escaped = balance.escaped + s.balance.escaped;
    balance.unshot = balance.unshot + s.balance.unshot;
    gather.points += s.gather.points;
    gather.pieces += s.gather.pieces;
    gather.triangles += s.gather.triangles;
    gather.rounds = std::max(gather.rounds, s.gather.rounds);
    gather.nearPoints += s.gather.nearPoints;
    gather.nearRounds = std::max(gather.nearRounds, s.gather.nearRounds);
    gather.converged = gather.converged && s.gather.converged;
    gather.seconds += s.gather.seconds;
    gather.factors += s.gather.factors;
    gather.clusters += s.gather.clusters;
  }
  out["elements"] = elements;
  out["shots"] = shots;
  out["converged"] = converged;
  out["unshot_ratio"] = unshot;
  out["seconds"] = seconds;
  if (gather.points > 0)
    out["final_gather"] = {{"points", gather.points},          {"triangles", gather.triangles},
                           {"rounds", gather.rounds},          {"near_points", gather.nearPoints},
                           {"near_rounds", gather.nearRounds}, {"converged", gather.converged},
                           {"factors", gather.factors},        {"clusters", gather.clusters},
                           {"seconds", gather.seconds}};
  out["balance"] = {{"injected", rgbJson(balance.injected)},
                    {"absorbed", rgbJson(balance.absorbed)},
                    {"escaped", rgbJson(balance.escaped)},
                    {"unshot", rgbJson(balance.unshot)},
                    {"relative_residual", balance.relativeResidual()}};
  return out;
}

Json zonesJson(const SceneSolution& solution) {
  Json zones = Json::array();
  for (const SolvedZone& z : solution.solved) {
    Json ids = Json::array();
    for (std::size_t k : z.receivers)
      ids.push_back(solution.receivers[k].id);
    const bool reflected = z.indirect && !z.indirect->skipped;
    zones.push_back(
        {{"surfaces", std::move(ids)},
         {"emitters", z.emitters},
         {"visibility", z.visibility},
         {"elements", reflected ? Json(z.indirect->mesh.elements.size()) : Json(nullptr)},
         {"seconds", z.seconds}});
  }
  const SceneZones::Counts& c = solution.zones.counts;
  return {{"count", solution.solved.size()},
          {"closed_shells", c.shells},
          {"facing_pairs", c.facingPairs},
          {"separated_pairs", c.separatedPairs},
          {"joined_for_blocking", c.joinedForBlocking},
          {"zones", std::move(zones)}};
}

// The documented report (docs/outputs.md).
Json reportJson(const Scene& scene, const DirectOptions& options,
                const std::vector<Receiver>& receivers, const std::vector<SurfaceSolution>& solved,
                std::size_t emitters, const Phases& phases, const SolveShadows* shadows) {
  const bool bounded = options.method == DirectOptions::kStructured;
  Json surfaces = Json::array();
  EvaluationCounts total;
  std::size_t cells = 0;
  double maxBound = 0, seconds = 0;
  std::size_t culledPairs = 0, mergedPairs = 0, budgetSkipped = 0;
  for (std::size_t k = 0; k < solved.size(); ++k) {
    const FaceReconstruction& field = solved[k].field;
    double bound = 0;
    for (const FaceCell& c : field.cells())
      bound = std::max(bound, c.bound);
    EvaluationCounts evaluations = field.evaluations();
    evaluations += solved[k].channelEvaluations;
    const EmitterSplit& split = solved[k].split;
    evaluations += split.evaluations;
    std::size_t surfaceCells = field.cells().size();
    Json shadow = nullptr;
    if (shadows && shadows->counts[k].shadowed) {
      const SolveShadows::Counts& c = shadows->counts[k];
      // The shadowed field's values beyond the structured reconstruction's.
      evaluations.values += c.evaluations - field.evaluations().total();
      surfaceCells = c.triangles;
      shadow = {{"discontinuity_segments", c.segments},
                {"mesh_faces", c.faces},
                {"triangles", c.triangles},
                {"unresolved_triangles", c.unresolved}};
    }
    surfaces.push_back(
        {{"id", receivers[k].id},
         {"name", receivers[k].name},
         {"faces", receivers[k].faces.size()},
         {"evaluations", evaluationsJson(evaluations)},
         {"cells", surfaceCells},
         {"max_error_bound", bounded ? Json(bound) : Json(nullptr)},
         {"shadows", shadow},
         {"skipped_emitters", solved[k].culledEmitters},
         {"emitter_groups", bounded ? Json{{"dominant", split.dominant},
                                           {"merged", split.merged.size()},
                                           {"skipped", split.skipped.size()},
                                           {"skipped_bound", split.skippedBound},
                                           {"dominant_tolerance", split.dominantTolerance}}
                                    : Json(nullptr)},
         {"seconds", solved[k].seconds}});
    culledPairs += solved[k].culledEmitters;
    mergedPairs += split.merged.size();
    budgetSkipped += split.skipped.size();
    total += evaluations;
    cells += surfaceCells;
    maxBound = std::max(maxBound, bound);
    seconds += solved[k].seconds;
  }
  Json out;
  out["method"] = solve_options::methodName(options.method);
  out["tolerance"] = bounded ? Json(options.tolerance) : Json(nullptr);
  out["budget"] = bounded ? Json(nullptr) : Json(options.budget);
  out["unit"] = irradianceUnit(scene.units);
  out["scene"] = scene.path;
  out["field"] = "field.vtu";
  out["emitters"] = emitters;
  out["surfaces"] = std::move(surfaces);
  out["totals"] = {{"surfaces", solved.size()},
                   {"evaluations", evaluationsJson(total)},
                   {"cells", cells},
                   {"max_error_bound", bounded ? Json(maxBound) : Json(nullptr)},
                   {"seconds", seconds}};
  out["phases"] = {{"read", phases.read}, {"solve", phases.solve}, {"write", phases.write}};
  // What the solve did not compute, and why (docs/outputs.md).
  std::size_t unshadowed = 0;
  if (shadows)
    for (const SolveShadows::Counts& c : shadows->counts)
      unshadowed += !c.shadowed;
  out["skipped"] = {
      {"emitter_receiver_pairs", culledPairs},
      {"emitter_receiver_pairs_reason",
       "the emitter cannot light the receiver: it lies behind the receiver's plane or the "
       "receiver behind its own (back-face and horizon culling)"},
      {"emitters_below_budget", budgetSkipped},
      {"emitters_below_budget_reason",
       "the emitters' summed upper bound on the receiver is within a tenth of the error budget "
       "at its lowest level: left out of the reconstruction, the bound added to every cell's"},
      {"merged_emitter_receiver_pairs", mergedPairs},
      {"merged_emitter_receiver_pairs_reason",
       "minor emitters: summed into one interpolant per receiver instead of one "
       "reconstruction each (solver/emitter_split.h)"},
      {"receivers_without_shadows", shadows ? Json(unshadowed) : Json(nullptr)},
      {"receivers_without_shadows_reason",
       "no occluder in the shaft of any emitter that can light the receiver: no discontinuity "
       "mesh is built"}};
  out["visibility"] = shadows ? "exact" : "none needed";
  out["discontinuities"] =
      shadows && !shadows->lines.empty() ? Json("discontinuities.vtp") : Json(nullptr);
  out["warnings"] = scene.warnings;
  out["dropped_faces"] = scene.droppedFaces;
  return out;
}

// The element baseline's figures (docs/outputs.md): the structured
// report's keys where they have a meaning, null where not (no tolerance,
// no bounds).
Json elementReportJson(const Scene& scene, const ElementSolveOptions& options,
                       std::span<const Receiver> receivers, const ElementSolve& solved,
                       const Phases& phases, const char* visibility) {
  Json surfaces = Json::array();
  std::uint64_t evaluations = 0, culled = 0;
  std::size_t cells = 0;
  for (std::size_t k = 0; k < receivers.size(); ++k) {
    const std::uint64_t e = solved.direct.evaluations[k];
    surfaces.push_back({{"id", receivers[k].id},
                        {"name", receivers[k].name},
                        {"faces", receivers[k].faces.size()},
                        {"evaluations", {{"value", e}, {"derivative", 0}}},
                        {"cells", solved.triangles[k].cells.size()},
                        {"max_error_bound", nullptr},
                        {"shadows", nullptr},
                        {"skipped_emitters", solved.direct.culledEmitters[k]},
                        {"seconds", nullptr}});
    evaluations += e;
    culled += solved.direct.culledEmitters[k];
    cells += solved.triangles[k].cells.size();
  }
  Json out;
  out["method"] = "elements";
  out["tolerance"] = nullptr;
  out["direct_tolerance"] = nullptr;
  out["budget"] = nullptr;
  out["unit"] = irradianceUnit(scene.units);
  out["scene"] = scene.path;
  out["field"] = "field.vtu";
  out["emitters"] = scene.emitters().size();
  out["surfaces"] = std::move(surfaces);
  out["totals"] = {{"surfaces", receivers.size()},
                   {"evaluations", {{"value", evaluations}, {"derivative", 0}}},
                   {"cells", cells},
                   {"max_error_bound", nullptr},
                   {"seconds", solved.directSeconds}};
  out["phases"] = {{"read", phases.read}, {"solve", phases.solve}, {"write", phases.write}};
  // Over every mesh surface, the emitters' own (which reflect) included.
  std::uint64_t allEvaluations = 0;
  for (std::uint64_t e : solved.direct.evaluations)
    allEvaluations += e;
  out["elements"] = {
      {"element_size", options.elementSize},     {"elements", solved.mesh.elements.size()},
      {"vertices", solved.mesh.vertices.size()}, {"evaluations", allEvaluations},
      {"shadow_rays", solved.direct.shadowRays}, {"backprojections", solved.direct.backprojections},
      {"direct_seconds", solved.directSeconds}};
  out["skipped"] = {
      {"emitter_receiver_pairs", culled},
      {"emitter_receiver_pairs_reason",
       "the emitter cannot light the receiver: it lies behind the receiver's plane or the "
       "receiver behind its own (back-face and horizon culling)"},
      {"receivers_without_shadows", nullptr},
      {"receivers_without_shadows_reason", "no discontinuity meshes in the element baseline"}};
  out["visibility"] = visibility;
  out["discontinuities"] = nullptr;
  out["warnings"] = scene.warnings;
  out["dropped_faces"] = scene.droppedFaces;
  return out;
}

Json sceneReportJson(const Scene& scene, const SceneSolveOptions& options,
                     const SceneSolution& solution, const Phases& phases) {
  const bool structured = options.direct.method == DirectOptions::kStructured;
  Json json =
      reportJson(scene, options.direct, solution.receivers, solution.direct, solution.emitters,
                 phases, solution.shadows ? &*solution.shadows : nullptr);
  json["direct_tolerance"] = structured ? Json(solution.directTolerance) : Json(nullptr);
  json["interreflection"] = interreflectionJson(solution, options.interreflection);
  json["zones"] = zonesJson(solution);
  json["peak_memory_bytes"] = peakMemoryBytes();
  return json;
}

}  // namespace isolux
