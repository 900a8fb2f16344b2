#include "sampling/irradiance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <type_traits>

#include "core/error.h"
#include "core/parallel.h"
#include "core/polygon.h"
#include "core/target.h"
#include "sampling/irradiance_kernel.h"
#include "sampling/polygon_lanes.h"

namespace isolux {

PolygonEmitter PolygonEmitter::fromVertices(std::vector<Vec3d> vertices, double radiance) {
  const Vec3d n = newellNormal(vertices);
  ISOLUX_CHECK(lengthSquared(n) > 0);
  return {std::move(vertices), normalize(n), radiance};
}

double edgeFactor(const Vec3d& a, const Vec3d& b, const Vec3d& x, const Vec3d& n) {
  using Rel = kernel::RelativeVertex<double>;
  return 0.5 * kernel::edgeTerm(Rel::make(b, x), Rel::make(a, x), n);
}

ISOLUX_HOT double polygonFactor(std::span<const Vec3d> vertices, const Vec3d& frontNormal,
                                const Vec3d& x, const Vec3d& n) {
  return kernel::polygonFactor(vertices, frontNormal, x, n);
}

ISOLUX_HOT double discFactor(const DiscEmitter& disc, const Vec3d& x, const Vec3d& n) {
  return kernel::discFactor(disc, x, n);
}

namespace {

// G for any emitter and scalar type; the emitter's radiance is applied by
// the caller.
template <class T>
T factor(const Emitter& emitter, const Vec3<T>& x, const Vec3d& n) {
  return std::visit(
      [&](const auto& e) -> T {
        using E = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<E, PolygonEmitter>) {
          return kernel::polygonFactor(std::span<const Vec3d>(e.vertices), e.normal, x, n);
        } else {
          return kernel::discFactor(e, x, n);
        }
      },
      emitter);
}

double radianceOf(const Emitter& emitter) {
  return std::visit([](const auto& e) { return e.radiance; }, emitter);
}

}  // namespace

ISOLUX_HOT double irradiance(const Emitter& emitter, const Vec3d& x, const Vec3d& n) {
  return radianceOf(emitter) * factor<double>(emitter, x, n);
}

double irradiance(std::span<const Emitter> emitters, const Vec3d& x, const Vec3d& n) {
  double e = 0;
  for (const Emitter& emitter : emitters)
    e += irradiance(emitter, x, n);
  return e;
}

LineDerivatives irradianceAlongLine(const Emitter& emitter, const Vec3d& origin,
                                    const Vec3d& direction, const Vec3d& n, double t) {
  using J = Jet<double>;
  const Vec3<J> x{J(origin.x + t * direction.x, direction.x, 0),
                  J(origin.y + t * direction.y, direction.y, 0),
                  J(origin.z + t * direction.z, direction.z, 0)};
  const J g = factor<J>(emitter, x, n);
  const double L = radianceOf(emitter);
  return {L * g.v, L * g.d, L * g.dd};
}

double irradiance(const Emitter& emitter, const Vec3d& x, const Vec3d& n,
                  EvaluationCounter& counter) {
  counter.add({1, 0});
  return irradiance(emitter, x, n);
}

LineDerivatives irradianceAlongLine(const Emitter& emitter, const Vec3d& origin,
                                    const Vec3d& direction, const Vec3d& n, double t,
                                    EvaluationCounter& counter) {
  counter.add({0, 1});
  return irradianceAlongLine(emitter, origin, direction, n, t);
}

namespace {

// One chunk of a batch, in the emitter's own loop (the dispatch on the
// emitter type happens once per chunk).
ISOLUX_HOT void evaluateRange(const Emitter& emitter, std::span<const Vec3d> points,
                              std::span<const Vec3d> normals, std::span<double> out,
                              std::size_t begin, std::size_t end) {
  const bool oneNormal = normals.size() == 1;
  const double L = radianceOf(emitter);
  if (const auto* p = std::get_if<PolygonEmitter>(&emitter)) {
    const std::span<const Vec3d> v(p->vertices);
    std::size_t i = begin;
    // Four points at a time where the lane kernel applies (convex, few
    // vertices); its leftover lanes and the tail go through the scalar one.
    if (v.size() <= kernel::kMaxLaneVertices && isConvex(v)) {
      for (; i + kernel::kLanes <= end; i += kernel::kLanes) {
        const Vec3d* q = &points[i];
        const Vec3d* m = oneNormal ? nullptr : &normals[i];
        auto normal = [&](int l) -> const Vec3d& { return m ? m[l] : normals[0]; };
        const kernel::V4Vec x{{q[0].x, q[1].x, q[2].x, q[3].x},
                              {q[0].y, q[1].y, q[2].y, q[3].y},
                              {q[0].z, q[1].z, q[2].z, q[3].z}};
        const kernel::V4Vec n{{normal(0).x, normal(1).x, normal(2).x, normal(3).x},
                              {normal(0).y, normal(1).y, normal(2).y, normal(3).y},
                              {normal(0).z, normal(1).z, normal(2).z, normal(3).z}};
        double g[kernel::kLanes];
        const unsigned done = kernel::polygonFactorLanes(v, p->normal, x, n, g);
        for (int l = 0; l < kernel::kLanes; ++l) {
          const std::size_t k = i + l;
          out[k] = L * ((done >> l) & 1u ? g[l]
                                         : kernel::polygonFactor(v, p->normal, points[k],
                                                                 normals[oneNormal ? 0 : k]));
        }
      }
    }
    for (; i != end; ++i)
      out[i] = L * kernel::polygonFactor(v, p->normal, points[i], normals[oneNormal ? 0 : i]);
  } else {
    const DiscEmitter& d = std::get<DiscEmitter>(emitter);
    for (std::size_t i = begin; i != end; ++i)
      out[i] = L * kernel::discFactor(d, points[i], normals[oneNormal ? 0 : i]);
  }
}

}  // namespace

void irradianceBatch(const Emitter& emitter, std::span<const Vec3d> points,
                     std::span<const Vec3d> normals, std::span<double> out,
                     EvaluationCounter& counter) {
  ISOLUX_CHECK(normals.size() == points.size() || normals.size() == 1);
  ISOLUX_CHECK(out.size() == points.size());
  parallelFor(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
              [&](const tbb::blocked_range<std::size_t>& range) {
                evaluateRange(emitter, points, normals, out, range.begin(), range.end());
              });
  counter.add({points.size(), 0});
}

}  // namespace isolux
