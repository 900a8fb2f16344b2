#include "solver/radiosity.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "solver/final_gather.h"
#include "solver/progressive_shooting.h"

namespace isolux {

double EnergyBalance::relativeResidual() const {
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    const double in = injected[c];
    if (!(in > 0)) continue;
    const double out = absorbed[c] + escaped[c] + unshot[c];
    worst = std::max(worst, std::abs(in - out) / in);
  }
  return worst;
}

// The stages: the element mesh and the shooters (buildShooters), the
// progressive refinement (shootUntilConverged, solver/progressive_shooting.h),
// then the fields of reflected light, from the final gather (finalGather,
// solver/final_gather.h) or the elements' values.
IndirectSolution solveIndirect(std::span<const RadiositySurface> surfaces,
                               const RadiosityOptions& options, const DirectIrradiance* direct) {
  const auto start = std::chrono::steady_clock::now();
  IndirectSolution out;
  out.fields.resize(surfaces.size());
  ISOLUX_CHECK(options.tolerance > 0 && options.tolerance < 1);

  // No reflectance anywhere: there is no reflected light to solve for.
  const bool reflects = std::any_of(surfaces.begin(), surfaces.end(),
                                    [](const auto& s) { return maxChannel(s.reflectance) > 0; });
  if (!reflects) {
    out.skipped = true;
    out.converged = true;
    out.visibility = "none";
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

  out.mesh = buildElementMesh(surfaces, options.elementSize);
  const ElementMesh& mesh = out.mesh;
  const std::size_t n = mesh.elements.size();
  const std::shared_ptr<const ElementVisibility> visibility =
      options.visibility ? options.visibility : chooseVisibility(surfaces);
  out.visibility = std::string(visibility->name());
  out.direct.assign(n, Rgb{});
  out.indirect.assign(n, Rgb{});

  Shooters shooters = buildShooters(surfaces, mesh, direct, out.direct);
  shootUntilConverged(surfaces, mesh, *visibility, options, shooters, out);

  out.radiosity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RadiositySurface& s = surfaces[static_cast<std::size_t>(mesh.elements[i].surface)];
    out.radiosity[i] =
        s.radiance * std::numbers::pi + s.reflectance * (out.direct[i] + out.indirect[i]);
  }
  if (options.finalGather) {
    finalGather(surfaces, shooters, visibility, direct, options, out);
  } else {
    for (std::size_t s = 0; s < surfaces.size(); ++s)
      out.fields[s] = IndirectField(mesh, s, out.indirect);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace isolux
