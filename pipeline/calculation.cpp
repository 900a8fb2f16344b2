#include "pipeline/calculation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "pipeline/occlusion.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {

// The value of a triangle mesh at a point of its plane: the cell that holds
// it (barycentric coordinates in the cell's plane, all >= -1e-9), else the
// nearest cell's value at the point clamped into it (rounding at the
// boundary).
double meshValue(const TriangleMesh& mesh, const Vec3d& p) {
  double best = std::numeric_limits<double>::infinity(), value = 0;
  for (const TriangleMeshCell& cell : mesh.cells) {
    const Vec3d a = mesh.positions[static_cast<std::size_t>(cell.nodes[0])];
    const Vec3d b = mesh.positions[static_cast<std::size_t>(cell.nodes[1])];
    const Vec3d c = mesh.positions[static_cast<std::size_t>(cell.nodes[2])];
    const Vec3d n = cross(b - a, c - a);
    const double twice = dot(n, n);
    if (!(twice > 0)) continue;
    double l[3] = {dot(cross(c - b, p - b), n) / twice, dot(cross(a - c, p - c), n) / twice, 0};
    l[2] = 1 - l[0] - l[1];
    const double outside = std::max({-l[0], -l[1], -l[2], 0.0});
    if (outside >= best) continue;
    for (double& x : l)
      x = std::max(x, 0.0);
    const double sum = l[0] + l[1] + l[2];
    for (double& x : l)
      x /= sum;
    best = outside;
    value = cellValue(mesh.irradiance, cell, {l[0], l[1], l[2]});
    if (outside <= 1e-9) break;
  }
  return value;
}

}  // namespace

std::vector<double> receiverIlluminance(const SceneSolution& solution, std::size_t k,
                                        std::span<const Vec3d> points) {
  const TriangleMesh* mesh =
      solution.shadows && solution.shadows->meshes[k] ? &*solution.shadows->meshes[k] : nullptr;
  const FaceReconstruction& field = solution.direct[k].field;
  const IndirectField* reflected = solution.reflected[k];
  std::vector<double> out(points.size());
  parallelFor(std::size_t(0), points.size(), [&](std::size_t i) {
    const Vec3d& p = points[i];
    double e = mesh ? meshValue(*mesh, p) : field.at(p);
    if (reflected) e += reflected->at(p);
    out[i] = e;
  });
  return out;
}

std::vector<double> receiverRaster(const SceneSolution& solution, std::size_t k,
                                   const FaceFrame& frame, std::span<const Vec3d> polygon,
                                   int width, int height) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<double> out(n, std::numeric_limits<double>::quiet_NaN());
  const auto st = [&](int x, int y) {
    return std::pair<double, double>{(x + 0.5) / width, 1 - (y + 0.5) / height};
  };
  std::vector<char> inside(n, 0);
  parallelFor(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const auto [s, t] = st(x, y);
      inside[static_cast<std::size_t>(y) * width + x] = insidePolygon(frame, polygon, s, t);
    }
  });
  const TriangleMesh* mesh =
      solution.shadows && solution.shadows->meshes[k] ? &*solution.shadows->meshes[k] : nullptr;
  // A shadowed surface: each triangle over the pixels of its box whose
  // centres it holds (the cell lookup per pixel would cost pixels x
  // triangles); pixels no triangle takes (rounding at the boundary) look
  // theirs up.
  std::vector<char> done(n, 0);
  if (mesh) {
    for (const TriangleMeshCell& cell : mesh->cells) {
      std::array<Vec3d, 3> corner;
      double s0 = 1e300, s1 = -1e300, t0 = 1e300, t1 = -1e300;
      for (std::size_t v = 0; v < 3; ++v) {
        corner[v] = mesh->positions[static_cast<std::size_t>(cell.nodes[v])];
        double s, t;
        frame.local(corner[v], s, t);
        s0 = std::min(s0, s), s1 = std::max(s1, s), t0 = std::min(t0, t), t1 = std::max(t1, t);
      }
      const int x0 = std::max(0, static_cast<int>(std::floor(s0 * width - 0.5)));
      const int x1 = std::min(width - 1, static_cast<int>(std::ceil(s1 * width - 0.5)));
      const int y0 = std::max(0, static_cast<int>(std::floor((1 - t1) * height - 0.5)));
      const int y1 = std::min(height - 1, static_cast<int>(std::ceil((1 - t0) * height - 0.5)));
      const Vec3d normal = cross(corner[1] - corner[0], corner[2] - corner[0]);
      const double twice = dot(normal, normal);
      if (!(twice > 0)) continue;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * width + x;
          if (!inside[i] || done[i]) continue;
          const auto [s, t] = st(x, y);
          const Vec3d p = frame.point(s, t);
          const double l0 = dot(cross(corner[2] - corner[1], p - corner[1]), normal) / twice;
          const double l1 = dot(cross(corner[0] - corner[2], p - corner[2]), normal) / twice;
          const double l2 = 1 - l0 - l1;
          if (l0 < -1e-12 || l1 < -1e-12 || l2 < -1e-12) continue;
          out[i] = cellValue(mesh->irradiance, cell, {l0, l1, l2});
          done[i] = 1;
        }
    }
  }
  parallelFor(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      if (!inside[i]) continue;
      const auto [s, t] = st(x, y);
      const Vec3d p = frame.point(s, t);
      double e = done[i] ? out[i] : mesh ? meshValue(*mesh, p) : solution.direct[k].field.at(p);
      if (const IndirectField* reflected = solution.reflected[k]) e += reflected->at(p);
      out[i] = e;
    }
  });
  return out;
}

std::vector<CalculationGrid> calculationGrids(const Scene& scene) {
  std::vector<CalculationGrid> grids;
  for (const CalculationSurface& s : scene.calculationSurfaces) {
    std::optional<CalculationGrid> grid = calculationGrid(s.polygon, s.spacing);
    if (!grid)
      throw InputError(scene.path, s.place,
                       "its grid would have more than " + std::to_string(kMaxGridCells) +
                           " cells; give a larger spacing");
    if (grid->points.empty())
      throw InputError(scene.path, s.place,
                       "no grid point lies inside the polygon (a sliver narrower than a cell); "
                       "give a smaller spacing");
    grids.push_back(std::move(*grid));
  }
  return grids;
}

std::vector<CalculationResult> calculationResults(const Scene& scene, const SceneSolution& solution,
                                                  std::size_t first,
                                                  std::span<const CalculationGrid> grids,
                                                  bool certify) {
  // The exact light below is the area emitters'; luminaires are
  // refused by `isolux solve` until solveScene lights receivers with them,
  // and must then be added here too, or `upper` could fall below the true
  // minimum.
  ISOLUX_CHECK(scene.luminaires.empty());
  const std::vector<Emitter> emitters = scene.emitters();
  std::optional<DirectLight> light;  // exact light past occluders, for shadowed surfaces
  std::vector<CalculationResult> out;
  for (std::size_t c = 0; c < scene.calculationSurfaces.size(); ++c) {
    const std::size_t k = first + c;
    ISOLUX_CHECK_LT(k, solution.receivers.size());
    CalculationResult r;
    r.name = scene.calculationSurfaces[c].name;
    r.area = polygonArea(scene.calculationSurfaces[c].polygon);
    r.grid = grids[c];
    r.requirements = scene.calculationSurfaces[c].requirements;
    r.values = receiverIlluminance(solution, k, r.grid.points);
    double sum = 0;
    r.minimum = std::numeric_limits<double>::infinity();
    r.maximum = -r.minimum;
    for (double v : r.values) {
      sum += v;
      r.minimum = std::min(r.minimum, v);
      r.maximum = std::max(r.maximum, v);
    }
    r.average = sum / static_cast<double>(r.values.size());
    const IndirectField* reflected = solution.reflected[k];
    const TriangleMesh* mesh =
        solution.shadows && solution.shadows->meshes[k] ? &*solution.shadows->meshes[k] : nullptr;
    if (!certify) {
      out.push_back(std::move(r));
      continue;
    }
    // The exact direct light from the zone's emitters, for the upper
    // bound: past the occluders on a shadowed surface (the kernel on an
    // unshadowed one, where nothing is in any emitter's shaft).
    const std::vector<std::size_t>& own =
        solution.solved[static_cast<std::size_t>(solution.zones.zoneOf[k])].emitters;
    std::vector<Emitter> zoneEmitters;
    for (std::size_t e : own)
      zoneEmitters.push_back(emitters[e]);
    const Vec3d normal = scene.calculationSurfaces[c].normal;
    if (mesh) {
      if (!light) light.emplace(directLightOf(scene));
      const ExactDirect exact = [&](const Vec3d& p) {
        double e = 0;
        for (std::size_t i : own)
          e += std::visit([](const auto& em) { return em.radiance; }, emitters[i]) *
               light->factor(static_cast<int>(i), p, normal).factor;
        return e;
      };
      r.certified = certifiedMinimum(*mesh, reflected, &exact);
    } else {
      const ExactDirect exact = [&](const Vec3d& p) { return irradiance(zoneEmitters, p, normal); };
      MinimumRefinement refinement;
      refinement.emitters = zoneEmitters;
      refinement.tolerance = solution.directTolerance;
      r.certified = certifiedMinimum(solution.direct[k].field, solution.receivers[k].outer,
                                     reflected, &exact, refinement);
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool RequirementsCheck::met() const {
  for (const std::optional<RequirementCheck>* c : {&average, &minimum, &uniformity})
    if (*c && !(*c)->met) return false;
  return true;
}

std::optional<RequirementsCheck> checkRequirements(const CalculationResult& result) {
  if (!result.requirements) return std::nullopt;
  const CalculationRequirements& want = *result.requirements;
  RequirementsCheck out;
  // A NaN statistic (a grid with no light) meets nothing.
  const auto check = [](double required, double achieved) {
    return RequirementCheck{required, achieved, achieved >= required};
  };
  if (want.averageAtLeast) out.average = check(*want.averageAtLeast, result.average);
  if (want.uniformityAtLeast) out.uniformity = check(*want.uniformityAtLeast, result.uniformity());
  if (want.minimumAtLeast) {
    out.minimum = check(*want.minimumAtLeast, result.minimum);
    if (result.certified) {
      using E = RequirementsCheck::Everywhere;
      out.minimumEverywhere = result.certified->lower >= *want.minimumAtLeast  ? E::kMet
                              : result.certified->upper < *want.minimumAtLeast ? E::kNotMet
                                                                               : E::kUndecided;
    }
  }
  return out;
}

}  // namespace isolux
