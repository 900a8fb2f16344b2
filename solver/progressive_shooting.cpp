#include "solver/progressive_shooting.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "core/triangulate.h"

namespace isolux {

namespace {

constexpr double kPi = std::numbers::pi;

// The elements are handled in chunks of this many, one task each.
constexpr std::size_t kChunk = 64;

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

// What one chunk of elements received in a pass, and what it holds after.
struct ChunkSums {
  std::vector<double> received;  // per shot of the pass: sum_i A_i F_ij over the chunk, m^2
  Rgb absorbed;                  // W
  Rgb unshot;                    // unshot flux left in the chunk, W
  double most = -1;              // the chunk's largest unshot power (luminance), W
  std::size_t best = 0;          // its shooter
};

// One shot of a pass.
struct Shot {
  std::size_t shooter = 0;
  std::unique_ptr<ShotVisibility> visibility;  // null when the factors are kept
  Rgb dB;                                      // the unshot radiosity shot, W/m^2
  bool fromEmitter = false;
  std::vector<double>* factors = nullptr;  // the shooter's kept factors, or null
  bool kept = false;                       // factors filled by an earlier shot
};

// Progressive refinement, pass by pass: converged? (the unshot flux against
// the injected), choose the pass's shooters, find their visibility, shoot
// (every chunk of elements receives, then scans itself for the next pass),
// then account for the flux that escaped. The chunks' sums are added in
// chunk order, so results do not depend on the number of threads.
class ProgressiveShooting {
 public:
  ProgressiveShooting(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                      const ElementVisibility& visibility, const RadiosityOptions& options,
                      Shooters& shooters, IndirectSolution& out)
      : surfaces_(surfaces),
        mesh_(mesh),
        visibility_(visibility),
        options_(options),
        shooters_(shooters.all),
        firstElement_(shooters.emitters),
        out_(out),
        elements_(mesh.elements.size()),
        chunks_((elements_ + kChunk - 1) / kChunk),
        maxShots_(options.maxShots > 0 ? options.maxShots
                                       : 1000 * static_cast<long long>(shooters_.size())),
        sums_(chunks_) {}

  void run();

 private:
  bool converged();
  void choosePass();
  void findVisibility();
  void shoot();
  void receive(std::size_t chunk);
  void accountEscaped();

  const Rgb& reflectanceOf(std::size_t i) const {
    return surfaces_[static_cast<std::size_t>(mesh_.elements[i].surface)].reflectance;
  }
  bool blocksOf(std::size_t i) const {
    return surfaces_[static_cast<std::size_t>(mesh_.elements[i].surface)].blocks;
  }

  std::span<const RadiositySurface> surfaces_;
  const ElementMesh& mesh_;
  const ElementVisibility& visibility_;
  const RadiosityOptions& options_;
  std::vector<Shooter>& shooters_;
  const std::size_t firstElement_;  // element i is shooters_[firstElement_ + i]
  IndirectSolution& out_;
  const std::size_t elements_, chunks_;
  const long long maxShots_;
  std::size_t cachedBytes_ = 0;                             // the shooters' kept factors
  std::vector<ChunkSums> sums_;                             // per chunk, from the last pass
  std::vector<std::pair<double, std::size_t>> candidates_;  // (unshot power, shooter)
  std::vector<Shot> pass_;
};

void ProgressiveShooting::run() {
  ISOLUX_CHECK_GE(options_.shotsPerPass, 1);
  out_.balance.injected = unshotFlux(shooters_);
  shoot();  // no shots yet: the chunks' first sums
  while (!converged() && out_.shots < maxShots_) {
    throwIfCancelled();  // Ctrl-C between passes: a long solve stops cleanly
    choosePass();
    out_.shots += static_cast<long long>(pass_.size());
    findVisibility();
    shoot();
    accountEscaped();
  }
  out_.balance.unshot = unshotFlux(shooters_);
  for (Shooter& shooter : shooters_)  // the kept factors, before the gather's memory
    std::vector<double>().swap(shooter.factors);
}

// The unshot flux against the tolerance (reported to options.progress), and
// the candidates for the next pass: the emitters' own polygons, then each
// chunk's strongest.
bool ProgressiveShooting::converged() {
  Rgb unshot;
  candidates_.clear();
  for (std::size_t k = 0; k < firstElement_; ++k) {
    unshot += shooters_[k].unshot * shooters_[k].area;
    candidates_.push_back({luminance(shooters_[k].unshot) * shooters_[k].area, k});
  }
  for (const ChunkSums& sum : sums_) {
    unshot += sum.unshot;
    candidates_.push_back({sum.most, sum.best});
  }
  out_.unshotRatio = worstRatio(unshot, out_.balance.injected);
  if (options_.progress) options_.progress(out_.unshotRatio, out_.shots);
  out_.converged = out_.unshotRatio <= options_.tolerance;
  return out_.converged;
}

// The strongest shooter, and with it up to shotsPerPass - 1 more of at
// least half its power (ties by index: deterministic): one parallel region
// long enough for both threads. Each keeps its factors while the cache
// allows; its unshot radiosity goes into the shot.
void ProgressiveShooting::choosePass() {
  const std::size_t take =
      std::min({static_cast<std::size_t>(options_.shotsPerPass), candidates_.size(),
                static_cast<std::size_t>(maxShots_ - out_.shots)});
  std::partial_sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(take),
                    candidates_.end(), [](const auto& a, const auto& b) {
                      return a.first > b.first || (a.first == b.first && a.second < b.second);
                    });
  pass_.clear();
  for (std::size_t k = 0; k < take; ++k) {
    if (k > 0 && !(candidates_[k].first >= 0.5 * candidates_[0].first)) break;
    Shooter& shooter = shooters_[candidates_[k].second];
    const bool kept = !shooter.factors.empty();
    const std::size_t rowBytes = elements_ * sizeof(double);
    if (shooter.factors.empty() && cachedBytes_ + rowBytes <= options_.factorCacheBytes) {
      shooter.factors.assign(elements_, 0.0);
      cachedBytes_ += rowBytes;
    }
    pass_.push_back({.shooter = candidates_[k].second,
                     .visibility = nullptr,
                     .dB = shooter.unshot,
                     .fromEmitter = shooter.element < 0,
                     .factors = shooter.factors.empty() ? nullptr : &shooter.factors,
                     .kept = kept});
    shooter.unshot = {};
  }
}

// The visibility of every shot whose factors are not kept, in parallel.
void ProgressiveShooting::findVisibility() {
  parallelFor(std::size_t(0), pass_.size(), [&](std::size_t k) {
    if (pass_[k].kept) return;
    const Shooter& shooter = shooters_[pass_[k].shooter];
    pass_[k].visibility = visibility_.shot(shooter.polygon, shooter.surface, mesh_);
  });
}

// The pass's shots received by every chunk, one task per chunk: a pass is
// short, so tasks must be ready for the second thread at once.
void ProgressiveShooting::shoot() {
  parallelFor(
      tbb::blocked_range<std::size_t>(0, chunks_, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t c = range.begin(); c < range.end(); ++c)
          receive(c);
      },
      tbb::simple_partitioner());
}

// One chunk's share of the pass's shots, then its sums.
void ProgressiveShooting::receive(std::size_t chunk) {
  ChunkSums sum;
  sum.received.assign(pass_.size(), 0.0);
  const std::size_t end = std::min(elements_, (chunk + 1) * kChunk);
  for (std::size_t i = chunk * kChunk; i < end; ++i) {
    Shooter& receiver = shooters_[firstElement_ + i];
    for (std::size_t k = 0; k < pass_.size(); ++k) {
      const Shot& shot = pass_[k];
      // Kept from an earlier shot, or found now (and kept: each chunk fills
      // its own elements).
      double f;
      if (!shot.visibility) {
        f = (*shot.factors)[i];
      } else {
        f = shot.visibility->factor(i) / kPi;
        if (shot.factors) (*shot.factors)[i] = f;
      }
      if (!(f > 0)) continue;
      const Rgb irradiance = shot.dB * f;
      (shot.fromEmitter ? out_.direct[i] : out_.indirect[i]) += irradiance;
      // A surface that blocks nothing takes no flux from the shot.
      if (!blocksOf(i)) continue;
      sum.received[k] += receiver.area * f;
      const Rgb rho = reflectanceOf(i);
      receiver.unshot += rho * irradiance;
      sum.absorbed += (Rgb{1, 1, 1} + rho * -1.0) * irradiance * receiver.area;
    }
    sum.unshot += receiver.unshot * receiver.area;
    const double power = luminance(receiver.unshot) * receiver.area;
    if (power > sum.most) sum.most = power, sum.best = firstElement_ + i;
  }
  sums_[chunk] = std::move(sum);
}

// The flux of each shot that no element received escaped; the chunks'
// absorbed flux is added to the balance.
void ProgressiveShooting::accountEscaped() {
  EnergyBalance& balance = out_.balance;
  for (std::size_t k = 0; k < pass_.size(); ++k) {
    double received = 0;
    for (const ChunkSums& sum : sums_)
      received += sum.received[k];
    balance.escaped += pass_[k].dB * (shooters_[pass_[k].shooter].area - received);
  }
  for (const ChunkSums& sum : sums_)
    balance.absorbed += sum.absorbed;
}

}  // namespace

Shooters buildShooters(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                       const DirectIrradiance* direct, std::span<Rgb> elementDirect) {
  Shooters shooters;
  if (!direct) addEmitterShooters(surfaces, mesh, shooters.all);
  shooters.emitters = shooters.all.size();
  const std::size_t n = mesh.elements.size();
  for (std::size_t i = 0; i < n; ++i) {
    const RadiosityElement& e = mesh.elements[i];
    const auto c = mesh.corners(e);
    Shooter shooter;
    shooter.polygon = PolygonEmitter{{c[0], c[1], c[2]}, e.normal, 1.0};
    shooter.surface = e.surface;
    shooter.area = e.area;
    shooter.element = static_cast<std::ptrdiff_t>(i);
    shooters.all.push_back(std::move(shooter));
  }
  if (direct) {  // the first bounce of the given direct light
    parallelFor(std::size_t(0), n, [&](std::size_t i) {
      elementDirect[i] =
          (*direct)(static_cast<std::size_t>(mesh.elements[i].surface), mesh.elements[i].centroid);
    });
    for (std::size_t i = 0; i < n; ++i)
      shooters.all[shooters.emitters + i].unshot =
          surfaces[static_cast<std::size_t>(mesh.elements[i].surface)].reflectance *
          elementDirect[i];
  }
  return shooters;
}

void shootUntilConverged(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                         const ElementVisibility& visibility, const RadiosityOptions& options,
                         Shooters& shooters, IndirectSolution& out) {
  ProgressiveShooting(surfaces, mesh, visibility, options, shooters, out).run();
}

}  // namespace isolux
