#include "solver/radiosity_dense.h"

#include <tbb/parallel_for.h>

#include <Eigen/Dense>
#include <numbers>

#include "core/error.h"
#include "core/parallel.h"

namespace isolux {

std::vector<double> formFactorMatrix(const ElementMesh& mesh, const ElementVisibility& visibility) {
  const std::size_t n = mesh.elements.size();
  std::vector<double> f(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    const RadiosityElement& e = mesh.elements[j];
    const auto c = mesh.corners(e);
    const PolygonEmitter polygon{{c[0], c[1], c[2]}, e.normal, 1.0};
    const auto shot = visibility.shot(polygon, e.surface, mesh);
    parallelFor(std::size_t(0), n,
                [&](std::size_t i) { f[i * n + j] = shot->factor(i) / std::numbers::pi; });
  }
  return f;
}

std::vector<Rgb> solveIndirectDense(const ElementMesh& mesh,
                                    std::span<const RadiositySurface> surfaces,
                                    std::span<const Rgb> direct,
                                    const ElementVisibility& visibility) {
  const std::size_t n = mesh.elements.size();
  ISOLUX_CHECK(direct.size() == n);
  const std::vector<double> f = formFactorMatrix(mesh, visibility);
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const Matrix> formFactors(f.data(), static_cast<Eigen::Index>(n),
                                             static_cast<Eigen::Index>(n));
  const auto size = static_cast<Eigen::Index>(n);

  std::vector<Rgb> indirect(n);
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd rho(size), source(size);
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      rho(k) = channel(surfaces[static_cast<std::size_t>(mesh.elements[i].surface)].reflectance, c);
      source(k) = rho(k) * channel(direct[i], c);
    }
    const Matrix system = Matrix::Identity(size, size) - rho.asDiagonal() * formFactors;
    const Eigen::VectorXd reflected = system.partialPivLu().solve(source);
    const Eigen::VectorXd e = formFactors * reflected;
    for (std::size_t i = 0; i < n; ++i) {
      const double v = e(static_cast<Eigen::Index>(i));
      if (c == 0) indirect[i].r = v;
      if (c == 1) indirect[i].g = v;
      if (c == 2) indirect[i].b = v;
    }
  }
  return indirect;
}

}  // namespace isolux
