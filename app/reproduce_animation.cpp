// The animation of `isolux reproduce --animation` (app/reproduce_animation.h).
#include "app/reproduce_animation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/colour_map.h"
#include "io/field_vtk.h"
#include "io/image.h"
#include "sampling/face_comparison.h"
#include "sampling/face_error.h"
#include "sampling/face_reconstruction.h"

namespace isolux {

namespace {

// The relative-error floor, as a fraction of E_max: sampling/face_error.h's
// default, as in table1.
constexpr double kErrorFloor = 1e-3;
constexpr int kStripFrames = 8;
constexpr double kSourceRadiance = 100;                   // W/(m^2 sr)
constexpr double kSourceHalfX = 0.5, kSourceHalfY = 0.3;  // m
constexpr double kSourceY = 0.2, kSourceHeight = 1.2;     // m
constexpr double kStartX = -2.5, kEndX = 2.5;             // m
constexpr double kFloorHalfX = 2.0, kFloorHalfY = 1.5;    // m
constexpr double kFloorReflectance = 0.5;                 // as in the suites' scenes
constexpr int kFloorSurfaceId = 1;                        // the scenes' receiver index

// One frame's reconstructions at equal cost, and their values on the raster.
struct FrameFields {
  FaceRaster exact;
  FaceReconstruction structured, linear;
  std::vector<double> structuredValues, linearValues;
  long long structuredEvaluations = 0, linearEvaluations = 0;
};

FrameFields reconstructFrame(int frame, int frames, const LineOptions& options, int raster) {
  const std::vector<Vec3d> floor = animationFloor();
  const std::vector<Emitter> emitters = {animationSource(frame, frames)};
  FaceRaster exact = exactRaster(emitters, floor, raster);
  FaceReconstruction structured = reconstructFace(emitters, floor, options);
  const FaceFrame& f = structured.frame();
  int cu, cv;
  uniformCellsFor(static_cast<double>(structured.evaluations().total()), f.width, f.height, 1, cu,
                  cv);
  FaceReconstruction linear = uniformFace(emitters, floor, cu, cv, 1);
  FrameFields fields{std::move(exact), std::move(structured), std::move(linear), {}, {}, 0, 0};
  fields.structuredEvaluations = static_cast<long long>(fields.structured.evaluations().total());
  fields.linearEvaluations = static_cast<long long>(fields.linear.evaluations().total());
  const std::size_t n = fields.exact.exact.size();
  fields.structuredValues.resize(n);
  fields.linearValues.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    fields.structuredValues[k] = fields.structured(fields.exact.s[k], fields.exact.t[k]);
    fields.linearValues[k] = fields.linear(fields.exact.s[k], fields.exact.t[k]);
  }
  return fields;
}

double largest(const std::vector<double>& values) {
  double m = 0;
  for (double v : values)
    m = std::max(m, v);
  return m;
}

// docs/cli.md: mean over pixels of |(P_k - P_{k-1}) - (E_k - E_{k-1})| /
// max(E_k, floor E_max), E_max the largest exact pixel of the sequence.
double temporalError(const std::vector<double>& p, const std::vector<double>& pPrevious,
                     const std::vector<double>& e, const std::vector<double>& ePrevious,
                     double sequenceMax) {
  if (e.empty()) return 0;
  const double floor = std::max(kErrorFloor * sequenceMax, 1e-300);
  double sum = 0;
  for (std::size_t k = 0; k < e.size(); ++k)
    sum += std::abs((p[k] - pPrevious[k]) - (e[k] - ePrevious[k])) / std::max(e[k], floor);
  return sum / static_cast<double>(e.size());
}

// The strip: panels of raster x raster pixels, column c for the c-th strip
// frame, rows exact, structured, uniform bilinear; top row of a panel t = 1.
class Strip {
 public:
  Strip(int columns, int raster)
      : columns_(columns),
        raster_(raster),
        bytes_(static_cast<std::size_t>(columns) * raster * 3 * raster * 3) {
    for (std::size_t k = 0; k < bytes_.size(); k += 3)
      std::copy(kOutsideGrey.begin(), kOutsideGrey.end(), bytes_.begin() + k);
  }
  void paint(int column, int row, const FaceRaster& raster, const std::vector<double>& values,
             double peak) {
    const int width = columns_ * raster_;
    for (std::size_t k = 0; k < values.size(); ++k) {
      const int i = static_cast<int>(std::lround(raster.s[k] * raster_ - 0.5));
      const int j = static_cast<int>(std::lround(raster.t[k] * raster_ - 0.5));
      const int x = column * raster_ + std::clamp(i, 0, raster_ - 1);
      const int y = row * raster_ + raster_ - 1 - std::clamp(j, 0, raster_ - 1);
      const Rgb8 c = falseColour(values[k] / peak);
      std::copy(c.begin(), c.end(),
                bytes_.begin() + (static_cast<std::ptrdiff_t>(y) * width + x) * 3);
    }
  }
  void write(const std::string& path) const {
    writePng(path, columns_ * raster_, 3 * raster_, bytes_);
  }

 private:
  int columns_, raster_;
  std::vector<std::uint8_t> bytes_;
};

std::string framePath(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%03d.vtu", frame);
  return name;
}

nlohmann::json metrics(const FaceError& e, std::optional<double> temporal) {
  nlohmann::json m = {{"max_relative", e.maxRelative},
                      {"peak_position_error", e.peakPositionError},
                      {"temporal_error", nullptr}};
  if (temporal) m["temporal_error"] = *temporal;
  return m;
}

nlohmann::json means(const AnimationMeans& m) {
  return {{"max_relative", m.maxRelative},
          {"peak_position_error", m.peakPositionError},
          {"temporal_error", m.temporalError}};
}

}  // namespace

std::vector<Vec3d> animationFloor() {
  // Counter-clockwise seen from above: it faces +z.
  return {{-kFloorHalfX, -kFloorHalfY, 0},
          {kFloorHalfX, -kFloorHalfY, 0},
          {kFloorHalfX, kFloorHalfY, 0},
          {-kFloorHalfX, kFloorHalfY, 0}};
}

Vec3d animationSourceCentre(int frame, int frames) {
  ISOLUX_CHECK(frames >= 2 && frame >= 0 && frame < frames);
  const double a = static_cast<double>(frame) / (frames - 1);
  return {kStartX + (kEndX - kStartX) * a, kSourceY, kSourceHeight};
}

Emitter animationSource(int frame, int frames) {
  const Vec3d c = animationSourceCentre(frame, frames);
  // Counter-clockwise seen from below (as make_reproduce_scenes.py's
  // source()): it faces -z.
  return PolygonEmitter::fromVertices(
      {c + Vec3d{-kSourceHalfX, -kSourceHalfY, 0}, c + Vec3d{-kSourceHalfX, kSourceHalfY, 0},
       c + Vec3d{kSourceHalfX, kSourceHalfY, 0}, c + Vec3d{kSourceHalfX, -kSourceHalfY, 0}},
      kSourceRadiance);
}

std::vector<int> stripFrames(int frames) {
  if (frames <= kStripFrames) {
    std::vector<int> all(static_cast<std::size_t>(frames));
    for (int k = 0; k < frames; ++k)
      all[static_cast<std::size_t>(k)] = k;
    return all;
  }
  std::vector<int> chosen;
  for (int c = 0; c < kStripFrames; ++c)
    chosen.push_back(
        static_cast<int>(std::lround(static_cast<double>(c) * (frames - 1) / (kStripFrames - 1))));
  return chosen;
}

AnimationSummary writeAnimation(const std::string& directory, const LineOptions& options,
                                int raster, int frames) {
  ISOLUX_CHECK(frames >= 2);
  const std::filesystem::path dir(directory);
  AnimationSummary summary;

  // E_max of the whole sequence first: it scales the temporal error and
  // the strip's colours. Recomputing the exact rasters below keeps memory
  // at two frames' worth instead of the whole sequence.
  double sequenceMax = 0;
  for (int k = 0; k < frames; ++k) {
    const std::vector<Emitter> emitters = {animationSource(k, frames)};
    sequenceMax =
        std::max(sequenceMax, largest(exactRaster(emitters, animationFloor(), raster).exact));
  }
  const double peak = sequenceMax > 0 ? sequenceMax : 1;

  // Every frame: metrics, its .vtu, its strip panels.
  const std::vector<int> shown = stripFrames(frames);
  Strip strip(static_cast<int>(shown.size()), raster);
  const std::vector<Vec3d> floor = animationFloor();
  nlohmann::json frameList = nlohmann::json::array();
  std::optional<FrameFields> previous;
  for (int k = 0; k < frames; ++k) {
    FrameFields f = reconstructFrame(k, frames, options, raster);
    const FaceError structuredError = measureFaceError(f.structured, f.exact, kErrorFloor);
    const FaceError linearError = measureFaceError(f.linear, f.exact, kErrorFloor);
    std::optional<double> structuredTemporal, linearTemporal;
    if (previous) {
      structuredTemporal = temporalError(f.structuredValues, previous->structuredValues,
                                         f.exact.exact, previous->exact.exact, sequenceMax);
      linearTemporal = temporalError(f.linearValues, previous->linearValues, f.exact.exact,
                                     previous->exact.exact, sequenceMax);
      summary.structured.temporalError += *structuredTemporal;
      summary.linear.temporalError += *linearTemporal;
    }
    summary.structured.maxRelative += structuredError.maxRelative;
    summary.structured.peakPositionError += structuredError.peakPositionError;
    summary.linear.maxRelative += linearError.maxRelative;
    summary.linear.peakPositionError += linearError.peakPositionError;

    const Vec3d centre = animationSourceCentre(k, frames);
    frameList.push_back(
        {{"frame", k},
         {"source_centre", {centre.x, centre.y, centre.z}},
         {"exact_max", largest(f.exact.exact)},
         {"evaluations",
          {{"structured", f.structuredEvaluations}, {"uniform_linear", f.linearEvaluations}}},
         {"cells",
          {{"structured", f.structured.cells().size()},
           {"uniform_linear", f.linear.cells().size()}}},
         {"structured", metrics(structuredError, structuredTemporal)},
         {"uniform_linear", metrics(linearError, linearTemporal)}});

    const std::vector<FieldSurface> surfaces = {
        FieldSurface{kFloorSurfaceId, "floor", kFloorReflectance, floor, f.structured}};
    summary.paths.push_back((dir / framePath(k)).string());
    writeFieldVtu(summary.paths.back(), surfaces);

    const auto column = std::ranges::find(shown, k);
    if (column != shown.end()) {
      const int c = static_cast<int>(column - shown.begin());
      strip.paint(c, 0, f.exact, f.exact.exact, peak);
      strip.paint(c, 1, f.exact, f.structuredValues, peak);
      strip.paint(c, 2, f.exact, f.linearValues, peak);
    }
    previous = std::move(f);
  }
  for (AnimationMeans* m : {&summary.structured, &summary.linear}) {
    m->maxRelative /= frames;
    m->peakPositionError /= frames;
    m->temporalError /= frames - 1;
  }

  // The ParaView time series: timestep = frame index.
  std::string pvd =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (int k = 0; k < frames; ++k)
    pvd += "  <DataSet timestep=\"" + std::to_string(k) + "\" file=\"" + framePath(k) + "\"/>\n";
  pvd += "</Collection>\n</VTKFile>\n";
  summary.paths.push_back((dir / "structured.pvd").string());
  writeFileAtomically(summary.paths.back(), pvd);

  summary.paths.push_back((dir / "strip.png").string());
  strip.write(summary.paths.back());

  nlohmann::json out = {
      {"frames", frameList},
      {"frame_count", frames},
      {"tolerance", options.tolerance},
      {"raster", raster},
      {"error_floor", kErrorFloor},
      {"unit", "W/m^2"},
      {"sequence_exact_max", sequenceMax},
      {"strip_frames", shown},
      {"mean",
       {{"structured", means(summary.structured)}, {"uniform_linear", means(summary.linear)}}}};
  summary.paths.push_back((dir / "animation.json").string());
  writeFileAtomically(summary.paths.back(), out.dump(2) + "\n");
  return summary;
}

}  // namespace isolux
