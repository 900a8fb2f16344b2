// The progressive refinement of solveIndirect (solver/radiosity.h), its
// first two stages: the shooters, then shooting until the unshot flux is
// small. Internal to solver/ (radiosity.cpp and final_gather.cpp); the
// method, the shooting order and the energy balance are described in
// solver/radiosity.h.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/colour.h"
#include "sampling/emitter.h"
#include "solver/radiosity.h"

namespace isolux {

inline Rgb& operator+=(Rgb& a, const Rgb& b) {
  return a = a + b;
}

// A uniform polygon with unshot radiosity: an emitter's own polygon (or a
// triangle of it, when it has holes), which shoots its exitance once, or an
// element.
struct Shooter {
  PolygonEmitter polygon;
  int surface = 0;
  double area = 0;
  Rgb unshot;                   // W/m^2 per channel
  std::ptrdiff_t element = -1;  // its element, or -1 for an emitter's own polygon
  // F to every element (G / pi at its centroid), kept from its first shot
  // while RadiosityOptions::factorCacheBytes allows: a shooter shoots again
  // each time it has gathered enough, and the visibility is the same every
  // time.
  std::vector<double> factors;
};

struct Shooters {
  // The emitters' own polygons (shooters [0, emitters)), then one per
  // element (element i is shooter emitters + i).
  std::vector<Shooter> all;
  std::size_t emitters = 0;
};

// The shooters: without a given direct light the emitters' own polygons,
// each with unshot radiosity M = pi L, then every element with none; with
// `direct`, only the elements, each with the first bounce rho_i E_dir,i of
// the direct light at its centroid, E_dir,i written to elementDirect[i]
// (W/m^2 per channel, one per element).
Shooters buildShooters(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                       const DirectIrradiance* direct, std::span<Rgb> elementDirect);

// Shoots until, in every channel, the unshot flux left is at most
// options.tolerance times the flux put in (or options.maxShots): adds each
// shot's irradiance to out.direct (shot by an emitter) or out.indirect,
// fills out.balance, out.shots, out.unshotRatio and out.converged. The
// shooters' kept factors are released at the end.
void shootUntilConverged(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                         const ElementVisibility& visibility, const RadiosityOptions& options,
                         Shooters& shooters, IndirectSolution& out);

}  // namespace isolux
