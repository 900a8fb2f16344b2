#include "pipeline/render_view.h"

#include "core/parallel.h"
#include "io/receivers.h"
#include "solver/monte_carlo.h"

#include "core/colour.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "sampling/irradiance.h"

namespace isolux {

namespace {

constexpr int kTileRows = 8;

float encodeSrgb(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return static_cast<float>(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055);
}

}  // namespace

RayScene ViewGeometry::rays() const {
  std::vector<RayPolygon> views;
  views.reserve(polygons.size());
  for (const auto& p : polygons)
    views.push_back({p});
  return RayScene(views);
}

ViewGeometry viewGeometry(const Scene& scene) {
  // Each non-emitting face belongs to one receiver (io/receivers.h, as
  // `isolux solve` made them); the rays hit the original faces.
  ViewGeometry g;
  g.fieldSurface.assign(scene.surfaces.size(), -1);
  g.fieldName.assign(scene.surfaces.size(), "");
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const Surface& s = scene.surfaces[i];
    g.polygons.push_back(s.disc ? discPolygon(s.disc->center, s.disc->normal, s.disc->radius)
                                : s.vertices);
  }
  for (const Receiver& r : receiversOf(scene)) {
    for (std::size_t face : r.faces) {
      g.fieldSurface[face] = r.id;
      g.fieldName[face] = r.name;
    }
  }
  return g;
}

void checkFieldMatches(const Scene& scene, const ViewGeometry& geometry, const FieldFile& field,
                       const std::string& fieldPath) {
  for (std::size_t i = 0; i < geometry.polygons.size(); ++i) {
    const int id = geometry.fieldSurface[i];
    if (id < 0) continue;
    const auto it = std::find(field.surfaceIds.begin(), field.surfaceIds.end(), id);
    const std::string& name = geometry.fieldName[i];
    if (it == field.surfaceIds.end() ||
        field.surfaceNames[static_cast<std::size_t>(it - field.surfaceIds.begin())] != name) {
      throw InputError(fieldPath, "",
                       "holds no field for " + surfacePlace(scene.surfaces[i], i) + " of " +
                           scene.path + ": was it solved from another scene?");
    }
  }
}

RenderedView renderView(const Scene& scene, const ViewGeometry& geometry, const RayScene& rays,
                        const Camera& camera, const FieldFile* field, const FieldLookup* lookup,
                        bool exact, const DirectLight* light) {
  ISOLUX_CHECK(exact || (field && lookup));
  const PinholeCamera pinhole(camera);
  // Geometric emitters (radiance 1) and their colours: E_c = sum L_c G.
  std::vector<Emitter> emitters = scene.emitters();
  const std::vector<Rgb> radiances = scene.emitterRadiances();
  for (Emitter& e : emitters)
    std::visit([](auto& em) { em.radiance = 1; }, e);
  RenderedView view;
  view.width = camera.width;
  view.height = camera.height;
  const std::size_t pixels = static_cast<std::size_t>(camera.width) * camera.height;
  for (auto* channel : {&view.red, &view.green, &view.blue, &view.irradiance})
    channel->assign(pixels, 0.0f);
  view.surfaceId.assign(pixels, -1.0f);
  view.receiver.assign(pixels, 0);
  const bool rgb = field && !field->radiosityRgb.empty();

  // Tiles of rows: rays for the tile, Embree's hits, then shading.
  const int tiles = (camera.height + kTileRows - 1) / kTileRows;
  parallelFor(0, tiles, [&](int tile) {
    const int row0 = tile * kTileRows, rows = std::min(kTileRows, camera.height - row0);
    std::vector<Ray> batch;
    batch.reserve(static_cast<std::size_t>(rows) * camera.width);
    for (int j = row0; j < row0 + rows; ++j)
      for (int i = 0; i < camera.width; ++i)
        batch.push_back({pinhole.origin(), pinhole.pixelDirection(i, j)});
    std::vector<RayHit> hits(batch.size());
    rays.intersect(batch, hits, {}, true);
    for (std::size_t k = 0; k < hits.size(); ++k) {
      const RayHit& hit = hits[k];
      if (!hit.hit()) continue;
      const std::size_t p = static_cast<std::size_t>(row0) * camera.width + k;
      view.surfaceId[p] = static_cast<float>(hit.polygon);
      // One-sided surfaces: the back of a receiver or emitter is black.
      if (dot(hit.normal, batch[k].direction) >= 0) continue;
      const Surface& surface = scene.surfaces[static_cast<std::size_t>(hit.polygon)];
      if (surface.isEmitter()) {
        view.red[p] = static_cast<float>(surface.emission.r);
        view.green[p] = static_cast<float>(surface.emission.g);
        view.blue[p] = static_cast<float>(surface.emission.b);
        continue;
      }
      view.receiver[p] = 1;
      double e = 0, b[3];
      if (exact) {
        Rgb total;
        for (std::size_t k2 = 0; k2 < emitters.size(); ++k2)
          total =
              total + radiances[k2] *
                          (light ? light->factor(static_cast<int>(k2), hit.point, hit.normal).factor
                                 : irradiance(emitters[k2], hit.point, hit.normal));
        e = luminance(total);
        for (int c = 0; c < 3; ++c)
          b[c] = surface.reflectance[c] * total[c];
      } else {
        const FieldSample sample =
            lookup->sample(geometry.fieldSurface[static_cast<std::size_t>(hit.polygon)], hit.point);
        e = sample(field->irradiance);
        if (rgb) {
          for (int c = 0; c < 3; ++c) {
            b[c] = 0;
            for (int n = 0; n < sample.count; ++n)
              b[c] += sample.weights[n] * field->radiosityRgb[sample.nodes[n]][c];
          }
        } else {
          b[0] = b[1] = b[2] = sample(field->radiosity);
        }
      }
      view.irradiance[p] = static_cast<float>(e);
      view.red[p] = static_cast<float>(b[0] / std::numbers::pi);
      view.green[p] = static_cast<float>(b[1] / std::numbers::pi);
      view.blue[p] = static_cast<float>(b[2] / std::numbers::pi);
    }
  });
  return view;
}

double toneMap(const RenderedView& view, double exposure, std::vector<std::uint8_t>& rgb8) {
  const std::size_t pixels = view.red.size();
  if (!(exposure > 0)) {
    double brightest = 0;
    for (std::size_t p = 0; p < pixels; ++p)
      if (view.receiver[p])
        brightest =
            std::max({brightest, static_cast<double>(view.red[p]),
                      static_cast<double>(view.green[p]), static_cast<double>(view.blue[p])});
    exposure = brightest > 0 ? 1 / brightest : 1;
  }
  rgb8.resize(3 * pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    const float c[3] = {view.red[p], view.green[p], view.blue[p]};
    for (int k = 0; k < 3; ++k)
      rgb8[3 * p + k] = static_cast<std::uint8_t>(std::lround(255 * encodeSrgb(exposure * c[k])));
  }
  return exposure;
}

}  // namespace isolux
