#include "sampling/face_comparison.h"

#include <chrono>
#include <cmath>

#include "sampling/face_reconstruction.h"
#include "sampling/gradient_field.h"

namespace isolux {

namespace {

template <class F>
auto timed(double& seconds, F f) {
  const auto start = std::chrono::steady_clock::now();
  auto result = f();
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

// Rounded up so the baseline never gets fewer evaluations than the
// structured method.
void uniformCellsFor(double evaluations, double w, double h, int degree, int& cu, int& cv) {
  const double aspect = w / h;
  // (d cu + 1)(d cv + 1) >= evaluations with cu / cv ~ aspect.
  double c = std::sqrt(evaluations / aspect) / degree;
  for (;; c += 0.25) {
    cv = std::max(1, static_cast<int>(std::ceil(c - 1.0 / degree)));
    cu = std::max(1, static_cast<int>(std::ceil(aspect * cv)));
    if ((degree * cu + 1.0) * (degree * cv + 1.0) >= evaluations) return;
  }
}

FaceComparison compareOnFace(std::span<const Emitter> emitters, std::span<const Vec3d> polygon,
                             const LineOptions& options, int raster) {
  const FaceRaster exact = exactRaster(emitters, polygon, raster);
  FaceComparison c;
  const FaceReconstruction s =
      timed(c.structured.seconds, [&] { return reconstructFace(emitters, polygon, options); });
  c.structured.evaluations = s.evaluations().total();
  c.structured.cells = s.cells().size();
  c.structured.error = measureFaceError(s, exact);
  c.unimodalU = s.lineU().unimodal;
  c.unimodalV = s.lineV().unimodal;

  const double n = static_cast<double>(c.structured.evaluations);
  const FaceFrame& f = s.frame();
  int cu, cv;
  uniformCellsFor(n, f.width, f.height, 1, cu, cv);
  const FaceReconstruction ul =
      timed(c.uniformLinear.seconds, [&] { return uniformFace(emitters, polygon, cu, cv, 1); });
  c.uniformLinear.evaluations = ul.evaluations().total();
  c.uniformLinear.cells = ul.cells().size();
  c.uniformLinear.error = measureFaceError(ul, exact);

  uniformCellsFor(n, f.width, f.height, 2, cu, cv);
  const FaceReconstruction uq =
      timed(c.uniformQuadratic.seconds, [&] { return uniformFace(emitters, polygon, cu, cv, 2); });
  c.uniformQuadratic.evaluations = uq.evaluations().total();
  c.uniformQuadratic.cells = uq.cells().size();
  c.uniformQuadratic.error = measureFaceError(uq, exact);

  const GradientField g = timed(c.gradient.seconds, [&] {
    return gradientFace(emitters, polygon, std::max(9, static_cast<int>(n)));
  });
  c.gradient.evaluations = g.evaluations().total();
  c.gradient.cells = g.leaves();
  c.gradient.error = measureFaceError(g, exact);
  return c;
}

}  // namespace isolux
