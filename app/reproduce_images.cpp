// Images of one reproduced configuration (app/reproduce_images.h).
#include "app/reproduce_images.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "io/colour_map.h"
#include "io/image.h"
#include "sampling/face_comparison.h"
#include "sampling/face_error.h"
#include "sampling/face_reconstruction.h"

namespace isolux {

namespace {

// The error floor, as a fraction of E_max: sampling/face_error.h's default,
// so that the error images show what table1 measures.
constexpr double kErrorFloor = 1e-3;
constexpr double kSaturation = 0.1;  // the seed's 10% metric
constexpr Rgb8 kGridLine = {24, 24, 24};
constexpr Rgb8 kNode = {255, 255, 255};
constexpr float kOutside = std::numeric_limits<float>::quiet_NaN();

// One raster's pixels, top row first; NaN outside the receiver.
struct Plane {
  int n = 0;
  std::vector<float> values;
  explicit Plane(int size) : n(size), values(static_cast<std::size_t>(size) * size, kOutside) {}
};

// sRGB byte to linear light, for the RGB OpenEXR of the samples image.
float srgbToLinear(std::uint8_t byte) {
  const double c = byte / 255.0;
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

class ImageWriter {
 public:
  ImageWriter(std::string prefix, int n) : prefix_(std::move(prefix)), n_(n) {}

  // NAME.exr with one channel `channel`, and NAME.png coloured by `colour`.
  template <class Colour>
  void scalar(const std::string& name, const char* channel, const Plane& plane, Colour colour) {
    const std::vector<ImageChannel> channels = {{channel, plane.values}};
    add(name + ".exr");
    writeExr(paths_.back(), n_, n_, channels);
    rgb(name, colourize(plane, colour), false);
  }

  std::vector<std::uint8_t> colourize(const Plane& plane, auto colour) const {
    std::vector<std::uint8_t> bytes;
    bytes.reserve(plane.values.size() * 3);
    for (float v : plane.values) {
      const Rgb8 c = std::isnan(v) ? kOutsideGrey : colour(static_cast<double>(v));
      bytes.insert(bytes.end(), c.begin(), c.end());
    }
    return bytes;
  }

  // NAME.png, and with withExr NAME.exr holding the same colours as linear R, G, B.
  void rgb(const std::string& name, const std::vector<std::uint8_t>& bytes, bool withExr) {
    if (withExr) {
      std::vector<ImageChannel> channels = {{"R", {}}, {"G", {}}, {"B", {}}};
      for (std::size_t k = 0; k < bytes.size(); ++k)
        channels[k % 3].values.push_back(srgbToLinear(bytes[k]));
      add(name + ".exr");
      writeExr(paths_.back(), n_, n_, channels);
    }
    add(name + ".png");
    writePng(paths_.back(), n_, n_, bytes);
  }

  std::vector<std::string>& paths() { return paths_; }

 private:
  void add(const std::string& suffix) { paths_.push_back(prefix_ + suffix); }
  std::string prefix_;
  int n_;
  std::vector<std::string> paths_;
};

// Pixel column of s and row of t (t = 1 at the top), clamped to the raster.
int column(double s, int n) {
  return std::clamp(static_cast<int>(std::floor(s * n)), 0, n - 1);
}
int row(double t, int n) {
  return n - 1 - std::clamp(static_cast<int>(std::floor(t * n)), 0, n - 1);
}

void paint(std::vector<std::uint8_t>& bytes, int n, int x, int y, const Rgb8& c) {
  if (x < 0 || y < 0 || x >= n || y >= n) return;
  std::copy(c.begin(), c.end(), bytes.begin() + (static_cast<std::ptrdiff_t>(y) * n + x) * 3);
}

// The knot grid as one-pixel dark lines and the nodes as light dots with a
// dark rim, over the structured reconstruction's false colour.
void drawSamples(std::vector<std::uint8_t>& bytes, int n, const FaceReconstruction& r) {
  for (double u : r.knotsU())
    for (int y = 0; y < n; ++y)
      paint(bytes, n, column(u, n), y, kGridLine);
  for (double v : r.knotsV())
    for (int x = 0; x < n; ++x)
      paint(bytes, n, x, row(v, n), kGridLine);
  const int radius = std::max(1, n / 256);
  for (double t : r.nodesV())
    for (double s : r.nodesU()) {
      const int cx = column(s, n), cy = row(t, n);
      for (int dy = -radius - 1; dy <= radius + 1; ++dy)
        for (int dx = -radius - 1; dx <= radius + 1; ++dx) {
          const int d2 = dx * dx + dy * dy;
          if (d2 <= radius * radius)
            paint(bytes, n, cx + dx, cy + dy, kNode);
          else if (d2 <= (radius + 1) * (radius + 1))
            paint(bytes, n, cx + dx, cy + dy, kGridLine);
        }
    }
}

}  // namespace

std::vector<int> imageConfigurations(int count) {
  std::vector<int> configs = {1, (count + 1) / 2, count};
  configs.erase(std::unique(configs.begin(), configs.end()), configs.end());
  return configs;
}

std::vector<std::string> writeConfigurationImages(const std::string& directory, int suite,
                                                  int config, std::span<const Emitter> emitters,
                                                  std::span<const Vec3d> receiver,
                                                  const LineOptions& options, int raster) {
  // The exact irradiance and both reconstructions at equal cost.
  const FaceRaster exact = exactRaster(emitters, receiver, raster);
  const FaceReconstruction structured = reconstructFace(emitters, receiver, options);
  const FaceFrame& frame = structured.frame();
  int cu, cv;
  uniformCellsFor(static_cast<double>(structured.evaluations().total()), frame.width, frame.height,
                  1, cu, cv);
  const FaceReconstruction linear = uniformFace(emitters, receiver, cu, cv, 1);

  // Every image's values on the raster, top row first.
  double exactMax = 0;
  for (double e : exact.exact)
    exactMax = std::max(exactMax, e);
  const double floor = std::max(kErrorFloor * exactMax, 1e-300);
  Plane e(raster), ps(raster), pl(raster), es(raster), el(raster);
  for (std::size_t k = 0; k < exact.exact.size(); ++k) {
    const int i = static_cast<int>(std::lround(exact.s[k] * raster - 0.5));
    const int j = static_cast<int>(std::lround(exact.t[k] * raster - 0.5));
    const std::size_t p = static_cast<std::size_t>(raster - 1 - j) * raster + i;
    const double value = exact.exact[k];
    const double s = structured(exact.s[k], exact.t[k]), l = linear(exact.s[k], exact.t[k]);
    const double scale = std::max(value, floor);
    e.values[p] = static_cast<float>(value);
    ps.values[p] = static_cast<float>(s);
    pl.values[p] = static_cast<float>(l);
    es.values[p] = static_cast<float>((s - value) / scale);
    el.values[p] = static_cast<float>((l - value) / scale);
  }

  // The files.
  char prefix[64];
  std::snprintf(prefix, sizeof prefix, "suite%d_config%02d_", suite, config);
  ImageWriter out((std::filesystem::path(directory) / prefix).string(), raster);
  const double peak = exactMax > 0 ? exactMax : 1;
  const auto field = [peak](double v) { return falseColour(v / peak); };
  const auto error = [](double v) { return divergingColour(v, kSaturation); };
  out.scalar("exact", "E", e, field);
  out.scalar("structured", "E", ps, field);
  out.scalar("linear", "E", pl, field);
  out.scalar("error_structured", "error", es, error);
  out.scalar("error_linear", "error", el, error);
  std::vector<std::uint8_t> samples = out.colourize(ps, field);
  drawSamples(samples, raster, structured);
  out.rgb("samples", samples, true);
  return std::move(out.paths());
}

}  // namespace isolux
