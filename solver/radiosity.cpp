#include "solver/radiosity.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/polygon.h"
#include "core/triangulate.h"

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

namespace {

constexpr double kPi = std::numbers::pi;

Rgb& operator+=(Rgb& a, const Rgb& b) {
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
};

// The emitters' own polygons, each with unshot radiosity M = pi L.
void addEmitterShooters(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                        std::vector<Shooter>& shooters) {
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const RadiositySurface& surface = surfaces[s];
    if (!surface.isEmitter()) continue;
    const Rgb exitance = surface.radiance * kPi;
    const Vec3d normal = mesh.normals[s];
    auto add = [&](std::vector<Vec3d> vertices) {
      Shooter shooter;
      shooter.area = polygonArea(vertices);
      shooter.polygon = PolygonEmitter{std::move(vertices), normal, 1.0};
      shooter.surface = static_cast<int>(s);
      shooter.unshot = exitance;
      shooters.push_back(std::move(shooter));
    };
    if (surface.holes.empty()) {
      add(surface.outer);
      continue;
    }
    std::vector<Vec3d> corners = surface.outer;
    for (const auto& hole : surface.holes)
      corners.insert(corners.end(), hole.begin(), hole.end());
    for (const Triangle& t : triangulatePolygon(surface.outer, surface.holes))
      add({corners[static_cast<std::size_t>(t[0])], corners[static_cast<std::size_t>(t[1])],
           corners[static_cast<std::size_t>(t[2])]});
  }
}

// The channels' unshot flux, sum of unshot radiosity times area.
Rgb unshotFlux(std::span<const Shooter> shooters) {
  Rgb sum;
  for (const Shooter& s : shooters)
    sum += s.unshot * s.area;
  return sum;
}

double worstRatio(const Rgb& unshot, const Rgb& injected) {
  double worst = 0;
  for (int c = 0; c < 3; ++c)
    if (injected[c] > 0) worst = std::max(worst, unshot[c] / injected[c]);
  return worst;
}

}  // namespace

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

  // The shooters: the emitters' own polygons (without a given direct
  // light), then one per element.
  std::vector<Shooter> shooters;
  if (!direct) addEmitterShooters(surfaces, mesh, shooters);
  const std::size_t firstElementShooter = shooters.size();
  for (std::size_t i = 0; i < n; ++i) {
    const RadiosityElement& e = mesh.elements[i];
    const auto c = mesh.corners(e);
    Shooter shooter;
    shooter.polygon = PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1.0};
    shooter.surface = e.surface;
    shooter.area = e.area;
    shooter.element = static_cast<std::ptrdiff_t>(i);
    shooters.push_back(std::move(shooter));
  }
  auto reflectanceOf = [&](std::size_t i) {
    return surfaces[static_cast<std::size_t>(mesh.elements[i].surface)].reflectance;
  };

  // The first bounce of a given direct light.
  if (direct) {
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
      out.direct[i] =
          (*direct)(static_cast<std::size_t>(mesh.elements[i].surface), mesh.elements[i].centroid);
    });
    for (std::size_t i = 0; i < n; ++i)
      shooters[firstElementShooter + i].unshot = reflectanceOf(i) * out.direct[i];
  }
  EnergyBalance& balance = out.balance;
  balance.injected = unshotFlux(shooters);

  // Shoot until the unshot flux is small in every channel. The elements are
  // handled in fixed chunks, in parallel: a chunk receives the shot and
  // then sums its own unshot flux and finds its strongest shooter for the
  // next round; the chunks' sums are then added in chunk order, so results
  // do not depend on the number of threads.
  const long long maxShots =
      options.maxShots > 0 ? options.maxShots : 1000 * static_cast<long long>(shooters.size());
  constexpr std::size_t kChunk = 64;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  struct ChunkSums {
    double received = 0;  // sum_i A_i F_ij over the chunk, m^2
    Rgb absorbed;         // W
    Rgb unshot;           // unshot flux left in the chunk, W
    double most = -1;     // the chunk's largest unshot power (luminance), W
    std::size_t best = 0;
  };
  std::vector<ChunkSums> sums(chunks);
  // One chunk's share of a shot (none when `shot` is null), then its sums.
  auto receive = [&](std::size_t c, const ShotVisibility* shot, const Rgb& dB, bool fromEmitter) {
    ChunkSums sum;
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      Shooter& receiver = shooters[firstElementShooter + i];
      const double f = shot ? shot->factor(i) / kPi : 0.0;
      if (f > 0) {
        sum.received += receiver.area * f;
        const Rgb irradiance = dB * f;
        (fromEmitter ? out.direct[i] : out.indirect[i]) += irradiance;
        const Rgb rho = reflectanceOf(i);
        receiver.unshot += rho * irradiance;
        sum.absorbed += (Rgb{1, 1, 1} + rho * -1.0) * irradiance * receiver.area;
      }
      sum.unshot += receiver.unshot * receiver.area;
      const double power = luminance(receiver.unshot) * receiver.area;
      if (power > sum.most) sum.most = power, sum.best = firstElementShooter + i;
    }
    sums[c] = sum;
  };
  auto shootAndScan = [&](const ShotVisibility* shot, const Rgb& dB, bool fromEmitter) {
    // One task per chunk: a shot is short (n kernel calls), so tasks must be
    // ready for the second thread at once.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t c = range.begin(); c < range.end(); ++c)
            receive(c, shot, dB, fromEmitter);
        },
        tbb::simple_partitioner());
  };
  shootAndScan(nullptr, {}, false);
  for (;;) {
    // The unshot flux and the strongest shooter: the emitters' own
    // polygons, then the chunks.
    Rgb unshot;
    std::size_t j = 0;
    double most = -1;
    for (std::size_t k = 0; k < firstElementShooter; ++k) {
      unshot += shooters[k].unshot * shooters[k].area;
      const double power = luminance(shooters[k].unshot) * shooters[k].area;
      if (power > most) most = power, j = k;
    }
    for (const ChunkSums& sum : sums) {
      unshot += sum.unshot;
      if (sum.most > most) most = sum.most, j = sum.best;
    }
    out.unshotRatio = worstRatio(unshot, balance.injected);
    if (out.unshotRatio <= options.tolerance) {
      out.converged = true;
      break;
    }
    if (out.shots >= maxShots) break;

    throwIfCancelled();  // Ctrl-C between shots: a long solve stops cleanly
    Shooter& shooter = shooters[j];
    const Rgb shot = shooter.unshot;
    shooter.unshot = {};
    ++out.shots;
    const std::unique_ptr<ShotVisibility> shotVisibility =
        visibility->shot(shooter.polygon, shooter.surface, mesh);
    shootAndScan(shotVisibility.get(), shot, shooter.element < 0);
    double received = 0;
    for (const ChunkSums& sum : sums) {
      received += sum.received;
      balance.absorbed += sum.absorbed;
    }
    balance.escaped += shot * (shooter.area - received);
  }
  balance.unshot = unshotFlux(shooters);

  // Radiosity, and the smooth indirect field of every surface.
  out.radiosity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RadiositySurface& s = surfaces[static_cast<std::size_t>(mesh.elements[i].surface)];
    out.radiosity[i] = s.radiance * kPi + s.reflectance * (out.direct[i] + out.indirect[i]);
  }
  for (std::size_t s = 0; s < surfaces.size(); ++s)
    out.fields[s] = IndirectField(mesh, s, out.indirect);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace isolux
