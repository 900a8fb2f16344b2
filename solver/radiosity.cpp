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
#include "core/parallel.h"
#include "core/polygon.h"
#include "core/triangulate.h"
#include "solver/indirect_gather.h"
#include "solver/indirect_refinement.h"
#include "solver/ray_visibility.h"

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

// Shadow rays per shooter triangle in the final gather: 4 x 4 sub-patches,
// also on each piece near a point (solver/indirect_gather.h). Office, the
// reflected light alone against the reference (bench/indirect_accuracy.cpp,
// 4 x 4 pieces): 0.77% RMS against 0.89% with 2 x 2 rays, the ceiling
// 0.70% against 0.99% (inside the panels' outlines it sees the far walls'
// top bands through a 5 cm slit), the gather 1.35x as long. Fewer rays
// per piece than per element let thin blockers through: the whole solve
// 1.02% (2 x 2 per piece) and 1.07% (one) against 0.97% RMS, its mean
// error +0.37% against +0.32%.
// The gather builds its own ray scene and occluder set, once per solve.
constexpr int kGatherSubdivisions = 4;

// The pieces' own gather (RadiosityOptions::gatherPieceIndirect) runs while
// it costs at most this share of the refinement's factor budget (office:
// 9,152 points x 2,288 elements, 0.17 of 1.2e8).
constexpr double kPieceFactorShare = 0.3;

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
  // F to every element (G / pi at its centroid), kept from its first shot
  // while RadiosityOptions::factorCacheBytes allows: a shooter shoots again
  // each time it has gathered enough (the office: 9,976 shots from 2,300
  // shooters), and the visibility is the same every time.
  std::vector<double> factors;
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

// The gather's pieces of every element (steps^2 each, in subPatches
// order): their centroids and the direct irradiance there, from `direct`
// when given, else from the emitters' own polygons (shooters [0,
// emitters)) through the visibility.
// E_dir at points of the surfaces: the given direct light, or the emitters'
// shots (the first `emitters` shooters).
std::vector<Rgb> directAt(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                          std::span<const Shooter> shooters, std::size_t emitters,
                          const ElementVisibility& visibility, const DirectIrradiance* direct,
                          std::span<const Vec3d> points, std::span<const int> on) {
  std::vector<Rgb> out(points.size());
  if (direct) {
    parallelFor(std::size_t(0), points.size(), [&](std::size_t q) {
      throwIfCancelled();  // exact direct light: tens of thousands of points
      out[q] = (*direct)(static_cast<std::size_t>(on[q]), points[q]);
    });
    return out;
  }
  for (std::size_t k = 0; k < emitters; ++k) {
    const Shooter& emitter = shooters[k];
    const Rgb exitance = surfaces[static_cast<std::size_t>(emitter.surface)].radiance * kPi;
    const auto shot = visibility.shot(emitter.polygon, emitter.surface, mesh);
    parallelFor(std::size_t(0), points.size(), [&](std::size_t q) {
      const ReceivingPoint receiver{points[q], mesh.normals[static_cast<std::size_t>(on[q])], on[q],
                                    points.subspan(q, 1)};
      const double f = shot->factorAt(receiver) / kPi;
      if (f > 0) out[q] += exitance * f;
    });
  }
  return out;
}

struct Pieces {
  std::vector<Vec3d> centroids;
  std::vector<int> surfaces;
  std::vector<Rgb> direct;  // W/m^2 per channel
};
Pieces piecesOf(std::span<const RadiositySurface> surfaces, const ElementMesh& mesh,
                std::span<const Shooter> shooters, std::size_t emitters,
                const ElementVisibility& visibility, const DirectIrradiance* direct, int steps) {
  const std::size_t n = mesh.elements.size();
  const auto per = static_cast<std::size_t>(steps * steps);
  Pieces out;
  out.centroids.resize(n * per);
  out.surfaces.resize(n * per);
  parallelFor(std::size_t(0), n, [&](std::size_t i) {
    const auto c = mesh.corners(mesh.elements[i]);
    const std::vector<SubPatch> patches = subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, steps);
    for (std::size_t q = 0; q < per; ++q) {
      out.centroids[i * per + q] = (patches[q][0] + patches[q][1] + patches[q][2]) / 3.0;
      out.surfaces[i * per + q] = mesh.elements[i].surface;
    }
  });
  out.direct =
      directAt(surfaces, mesh, shooters, emitters, visibility, direct, out.centroids, out.surfaces);
  return out;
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
  auto blocksOf = [&](std::size_t i) {
    return surfaces[static_cast<std::size_t>(mesh.elements[i].surface)].blocks;
  };

  // The first bounce of a given direct light.
  if (direct) {
    parallelFor(std::size_t(0), n, [&](std::size_t i) {
      out.direct[i] =
          (*direct)(static_cast<std::size_t>(mesh.elements[i].surface), mesh.elements[i].centroid);
    });
    for (std::size_t i = 0; i < n; ++i)
      shooters[firstElementShooter + i].unshot = reflectanceOf(i) * out.direct[i];
  }
  EnergyBalance& balance = out.balance;
  balance.injected = unshotFlux(shooters);

  // Shoot until the unshot flux is small in every channel. The elements are
  // handled in fixed chunks, in parallel: a chunk receives the pass's shots
  // and then sums its own unshot flux and finds its strongest shooter for
  // the next pass; the chunks' sums are then added in chunk order, so
  // results do not depend on the number of threads.
  const long long maxShots =
      options.maxShots > 0 ? options.maxShots : 1000 * static_cast<long long>(shooters.size());
  ISOLUX_CHECK_GE(options.shotsPerPass, 1);
  const auto perPass = static_cast<std::size_t>(options.shotsPerPass);
  constexpr std::size_t kChunk = 64;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  struct ChunkSums {
    std::vector<double> received;  // per shot of the pass: sum_i A_i F_ij over the chunk, m^2
    Rgb absorbed;                  // W
    Rgb unshot;                    // unshot flux left in the chunk, W
    double most = -1;              // the chunk's largest unshot power (luminance), W
    std::size_t best = 0;
  };
  struct Shot {
    std::unique_ptr<ShotVisibility> visibility;  // null when the factors are kept
    Rgb dB;                                      // the unshot radiosity shot, W/m^2
    bool fromEmitter = false;
    std::vector<double>* factors = nullptr;  // the shooter's kept factors, or null
    bool kept = false;                       // factors filled by an earlier shot
  };
  std::size_t cachedBytes = 0;
  std::vector<ChunkSums> sums(chunks);
  // One chunk's share of the pass's shots (none at first), then its sums.
  auto receive = [&](std::size_t c, std::span<const Shot> pass) {
    ChunkSums sum;
    sum.received.assign(pass.size(), 0.0);
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      Shooter& receiver = shooters[firstElementShooter + i];
      for (std::size_t k = 0; k < pass.size(); ++k) {
        // Kept from an earlier shot, or found now (and kept: each chunk
        // fills its own elements).
        double f;
        if (!pass[k].visibility) {
          f = (*pass[k].factors)[i];
        } else {
          f = pass[k].visibility->factor(i) / kPi;
          if (pass[k].factors) (*pass[k].factors)[i] = f;
        }
        if (!(f > 0)) continue;
        const Rgb irradiance = pass[k].dB * f;
        (pass[k].fromEmitter ? out.direct[i] : out.indirect[i]) += irradiance;
        // A surface that blocks nothing takes no flux from the shot.
        if (!blocksOf(i)) continue;
        sum.received[k] += receiver.area * f;
        const Rgb rho = reflectanceOf(i);
        receiver.unshot += rho * irradiance;
        sum.absorbed += (Rgb{1, 1, 1} + rho * -1.0) * irradiance * receiver.area;
      }
      sum.unshot += receiver.unshot * receiver.area;
      const double power = luminance(receiver.unshot) * receiver.area;
      if (power > sum.most) sum.most = power, sum.best = firstElementShooter + i;
    }
    sums[c] = std::move(sum);
  };
  auto shootAndScan = [&](std::span<const Shot> pass) {
    // One task per chunk: a pass is short, so tasks must be ready for the
    // second thread at once.
    parallelFor(
        tbb::blocked_range<std::size_t>(0, chunks, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t c = range.begin(); c < range.end(); ++c)
            receive(c, pass);
        },
        tbb::simple_partitioner());
  };
  shootAndScan({});
  std::vector<std::pair<double, std::size_t>> candidates;  // (unshot power, shooter)
  std::vector<Shot> pass;
  for (;;) {
    // The unshot flux and the candidates: the emitters' own polygons, then
    // each chunk's strongest.
    Rgb unshot;
    candidates.clear();
    for (std::size_t k = 0; k < firstElementShooter; ++k) {
      unshot += shooters[k].unshot * shooters[k].area;
      candidates.push_back({luminance(shooters[k].unshot) * shooters[k].area, k});
    }
    for (const ChunkSums& sum : sums) {
      unshot += sum.unshot;
      candidates.push_back({sum.most, sum.best});
    }
    out.unshotRatio = worstRatio(unshot, balance.injected);
    if (options.progress) options.progress(out.unshotRatio, out.shots);
    if (out.unshotRatio <= options.tolerance) {
      out.converged = true;
      break;
    }
    if (out.shots >= maxShots) break;

    throwIfCancelled();  // Ctrl-C between passes: a long solve stops cleanly
    // The strongest shooter, and with it up to shotsPerPass - 1 more of at
    // least half its power (ties by index: deterministic): one parallel
    // region long enough for both threads.
    const std::size_t take =
        std::min({perPass, candidates.size(), static_cast<std::size_t>(maxShots - out.shots)});
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(take),
                      candidates.end(), [](const auto& a, const auto& b) {
                        return a.first > b.first || (a.first == b.first && a.second < b.second);
                      });
    pass.clear();
    for (std::size_t k = 0; k < take; ++k) {
      if (k > 0 && !(candidates[k].first >= 0.5 * candidates[0].first)) break;
      Shooter& shooter = shooters[candidates[k].second];
      const bool kept = !shooter.factors.empty();
      if (shooter.factors.empty() && cachedBytes + n * sizeof(double) <= options.factorCacheBytes) {
        shooter.factors.assign(n, 0.0);
        cachedBytes += n * sizeof(double);
      }
      pass.push_back({nullptr, shooter.unshot, shooter.element < 0,
                      shooter.factors.empty() ? nullptr : &shooter.factors, kept});
      shooter.unshot = {};
    }
    out.shots += static_cast<long long>(pass.size());
    parallelFor(std::size_t(0), pass.size(), [&](std::size_t k) {
      if (pass[k].kept) return;
      const Shooter& shooter = shooters[candidates[k].second];
      pass[k].visibility = visibility->shot(shooter.polygon, shooter.surface, mesh);
    });
    shootAndScan(pass);
    for (std::size_t k = 0; k < pass.size(); ++k) {
      double received = 0;
      for (const ChunkSums& sum : sums)
        received += sum.received[k];
      balance.escaped += pass[k].dB * (shooters[candidates[k].second].area - received);
    }
    for (const ChunkSums& sum : sums)
      balance.absorbed += sum.absorbed;
  }
  balance.unshot = unshotFlux(shooters);
  for (Shooter& shooter : shooters)  // the kept factors, before the gather's memory
    std::vector<double>().swap(shooter.factors);

  // Radiosity, and the smooth indirect field of every surface.
  out.radiosity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const RadiositySurface& s = surfaces[static_cast<std::size_t>(mesh.elements[i].surface)];
    out.radiosity[i] = s.radiance * kPi + s.reflectance * (out.direct[i] + out.indirect[i]);
  }
  if (options.finalGather) {
    // The fields from the final gather, refined where it finds them not
    // linear (solver/indirect_refinement.h).
    const auto gatherStart = std::chrono::steady_clock::now();
    std::vector<Rgb> reflected(n);
    for (std::size_t i = 0; i < n; ++i)
      reflected[i] = reflectanceOf(i) * (out.direct[i] + out.indirect[i]);
    const std::shared_ptr<const ElementVisibility> gatherVisibility =
        options.gatherVisibility ? options.gatherVisibility
        : options.visibility     ? visibility
                                 : chooseVisibility(surfaces, kGatherSubdivisions);
    // The pieces: rho (E_dir + E_ind) with E_dir at their centroids and
    // E_ind the element's, or (gatherPieceIndirect) gathered from the
    // whole elements at coarser points of the element: the reflected light
    // varies within a 1 m element too (a ceiling towards a bright wall).
    GatherChildren children;
    std::size_t piecePoints = 0;  // gathered for the pieces' E_ind
    std::size_t pieceFactors = 0, pieceClusters = 0;
    if (options.gatherSteps > 0) {
      children.steps = options.gatherSteps;
      children.near = options.gatherNear;
      const auto per = static_cast<std::size_t>(options.gatherSteps * options.gatherSteps);
      const Pieces pieces = piecesOf(surfaces, mesh, shooters, firstElementShooter, *visibility,
                                     direct, options.gatherSteps);
      children.reflected.resize(n * per);
      for (std::size_t q = 0; q < n * per; ++q)
        children.reflected[q] = reflectanceOf(q / per) * (pieces.direct[q] + out.indirect[q / per]);
      // Only where the element reflects, and only while that gather costs
      // at most kPieceFactorShare of the refinement's factor budget (the
      // corridor's 8,872 elements would need 4 times the whole budget).
      // Gathered at gatherIndirectSteps^2 points per element (coarser than
      // the pieces: E_ind is smooth), each piece taking its nearest.
      const int coarseSteps = std::min(options.gatherIndirectSteps, options.gatherSteps);
      const auto perCoarse = static_cast<std::size_t>(coarseSteps * coarseSteps);
      std::vector<std::size_t> reflecting;  // elements
      for (std::size_t i = 0; i < n; ++i)
        if (maxChannel(reflectanceOf(i)) > 0) reflecting.push_back(i);
      // From whole elements: with the pieces too it was 1.14% against
      // 1.08% RMS on the office (walls 0.40% against 0.56%), at about the
      // same cost.
      const IndirectGather first(mesh, reflected, *gatherVisibility, {}, options.gatherClusters);
      const double factors = static_cast<double>(reflecting.size() * perCoarse) *
                             static_cast<double>(first.shooters());
      if (options.gatherPieceIndirect && coarseSteps > 0 &&
          factors <= kPieceFactorShare * options.refinement.maxFactors) {
        std::vector<Vec3d> points(reflecting.size() * perCoarse);
        std::vector<int> on(points.size());
        parallelFor(std::size_t(0), reflecting.size(), [&](std::size_t k) {
          const std::size_t i = reflecting[k];
          const auto c = mesh.corners(mesh.elements[i]);
          const std::vector<SubPatch> coarse =
              subPatches(std::vector<Vec3d>{c[0], c[1], c[2]}, coarseSteps);
          for (std::size_t m = 0; m < perCoarse; ++m) {
            points[k * perCoarse + m] = (coarse[m][0] + coarse[m][1] + coarse[m][2]) / 3.0;
            on[k * perCoarse + m] = mesh.elements[i].surface;
          }
        });
        const std::vector<Rgb> gathered = first.at(points, on);
        piecePoints = first.gathered();
        pieceFactors = first.factors();
        pieceClusters = first.clustersTaken();
        parallelFor(std::size_t(0), reflecting.size(), [&](std::size_t k) {
          const std::size_t i = reflecting[k];
          for (std::size_t q = i * per; q < (i + 1) * per; ++q) {
            std::size_t nearest = k * perCoarse;
            for (std::size_t m = nearest + 1; m < (k + 1) * perCoarse; ++m)
              if (length(points[m] - pieces.centroids[q]) <
                  length(points[nearest] - pieces.centroids[q]))
                nearest = m;
            children.reflected[q] = reflectanceOf(i) * (pieces.direct[q] + gathered[nearest]);
          }
        });
      }
    }
    IndirectGather gather(mesh, reflected, *gatherVisibility, std::move(children),
                          options.gatherClusters);
    IndirectRefinementOptions refinement = options.refinement;
    if (!(refinement.minEdge > 0)) refinement.minEdge = options.elementSize / 32;
    if (options.gatherProgress) {
      // With clusters the factor budget is set by the vertices' cost: at
      // most 18 points per element (a shorter solve ends below 100%).
      const double budget = static_cast<double>(
          refinementPointBudget(mesh, gather.clustered() ? 1 : gather.shooters(), refinement));
      options.gatherProgress(0);
      gather.setProgress([&options, budget](double points) {
        options.gatherProgress(std::min(1.0, points / std::max(budget, 1.0)));
      });
    }
    // The near field's second pass (NearField, solver/indirect_gather.h):
    // the pieces close to a node, finely, with E_ind from the first pass's
    // fields and E_dir at each sub-triangle.
    FieldCorrection nearField;
    if (options.nearField.depth > 0 && options.gatherSteps > 0) {
      nearField = [&](std::span<const Vec3d> points, std::span<const int> on,
                      std::span<const IndirectField> fields) {
        const FineRadiosity fine = [&](std::span<const Vec3d> at, std::span<const int> where) {
          std::vector<Rgb> b = directAt(surfaces, mesh, shooters, firstElementShooter, *visibility,
                                        direct, at, where);
          parallelFor(std::size_t(0), b.size(), [&](std::size_t i) {
            const auto s = static_cast<std::size_t>(where[i]);
            b[i] = surfaces[s].reflectance * (b[i] + fields[s].channelsAt(at[i]));
          });
          return b;
        };
        return gather.nearCorrection(points, on, fine, options.nearField);
      };
    }
    RefinedIndirect refined =
        refinedIndirectFields(mesh, out.indirect, out.direct, gather, refinement, nearField);
    out.fields = std::move(refined.fields);
    out.gather = {
        refined.points,
        piecePoints,
        refined.triangles,
        refined.rounds,
        refined.nearPoints,
        refined.nearRounds,
        refined.converged,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - gatherStart).count(),
        pieceFactors + gather.factors(),
        pieceClusters + gather.clustersTaken()};
  } else {
    for (std::size_t s = 0; s < surfaces.size(); ++s)
      out.fields[s] = IndirectField(mesh, s, out.indirect);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace isolux
