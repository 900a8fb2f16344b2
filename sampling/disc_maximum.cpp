#include "sampling/disc_maximum.h"

#include <cmath>
#include <limits>

namespace isolux {

std::optional<Vec3d> discIsoluxTangency(const DiscEmitter& disc, const Plane& receiver) {
  // Sphere centres C(s) = c + s w, radii R(s)^2 = a^2 + s^2. The signed
  // distance of C(s) to the plane is d0 + s mu; tangency when it equals R(s):
  //   (mu^2 - 1) s^2 + 2 d0 mu s + (d0^2 - a^2) = 0.
  const Vec3d& w = disc.normal;
  const Vec3d& n = receiver.normal;
  const double a = disc.radius;
  const double d0 = receiver.signedDistance(disc.center);
  const double mu = dot(n, w);
  auto touch = [&](double s) {
    const Vec3d centre = disc.center + w * s;
    return centre - n * receiver.signedDistance(centre);
  };
  const std::optional<double> s =
      smallestSphereInFront(disc, solveQuadratic(mu * mu - 1, 2 * d0 * mu, d0 * d0 - a * a), touch);
  if (!s) return std::nullopt;
  return touch(*s);
}

std::optional<PlaneMaximum> discMaximumOnPlane(const DiscEmitter& disc, const Plane& receiver,
                                               EvaluationCounter& counter) {
  const std::optional<Vec3d> start = discIsoluxTangency(disc, receiver);
  if (!start) return std::nullopt;
  const Emitter emitter = disc;
  const Vec3d& n = receiver.normal;
  Vec3d u, v;
  orthonormalBasis(n, u, v);
  const Vec3d diag = normalize(u + v);

  Vec3d x = *start;
  double ex = irradiance(emitter, x, n, counter);
  int iterations = 0;
  const double scale = disc.radius + std::abs(receiver.signedDistance(disc.center));
  for (; iterations < 50; ++iterations) {
    // Gradient and Hessian in the (u, v) frame from three directional jets:
    // d2/dt2 along (u + v)/sqrt(2) = (Huu + 2 Huv + Hvv) / 2.
    const LineDerivatives du = irradianceAlongLine(emitter, x, u, n, 0, counter);
    const LineDerivatives dv = irradianceAlongLine(emitter, x, v, n, 0, counter);
    const LineDerivatives dd = irradianceAlongLine(emitter, x, diag, n, 0, counter);
    const double gu = du.first, gv = dv.first;
    const double huu = du.second, hvv = dv.second;
    const double huv = dd.second - 0.5 * (huu + hvv);
    const double det = huu * hvv - huv * huv;
    double su, sv;
    if (huu < 0 && det > 0) {  // negative definite: a Newton step towards the maximum
      su = -(hvv * gu - huv * gv) / det;
      sv = -(huu * gv - huv * gu) / det;
    } else {  // fall back to gradient ascent with a step of the problem's scale
      const double g = std::hypot(gu, gv);
      if (g == 0) break;
      su = 0.1 * scale * gu / g;
      sv = 0.1 * scale * gv / g;
    }
    // Backtrack until E does not decrease.
    double step = 1;
    Vec3d next = x;
    double enext = ex;
    for (int k = 0; k < 30; ++k, step *= 0.5) {
      next = x + u * (su * step) + v * (sv * step);
      enext = irradiance(emitter, next, n, counter);
      if (enext >= ex) break;
    }
    if (!(enext >= ex)) break;
    const double moved = std::hypot(su, sv) * step;
    x = next;
    ex = enext;
    if (moved < 1e-13 * scale) break;
  }
  return PlaneMaximum{x, ex, iterations};
}

}  // namespace isolux
